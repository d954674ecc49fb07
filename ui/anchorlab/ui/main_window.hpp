#pragma once

#include <QMainWindow>
#include <QString>
#include <QTimer>

#include <anchorlab/ui/snapshot_types.hpp>

class QAction;
class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QSortFilterProxyModel;
class QTableView;

namespace anchorlab::ui {

class AnchorTableModel;
class ElidedLabel;
class EventLogModel;
class ReplayController;

/// The main window: replay controls, the anchors of the newest snapshot and the event log.
/// It only wires widgets to the controller and the models and delegates everything else.
///
/// Does not own `controller` (pass the window, or an object outliving it, as the controller's
/// parent); the controller must outlive the window or be destroyed together with it.
///
/// The actions are children named "play_action", "step_action", "restart_action" and the speed
/// combo box "speed_box", so tests and scripts can find them with findChild().
///
/// Rendering is batched: the newest snapshot is applied to the anchor table and status bar at
/// most every kRenderIntervalMs, while every snapshot's events go to the event log on arrival.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  /// Time between two renders of the newest snapshot, milliseconds.
  static constexpr int kRenderIntervalMs = 30;

  /// `controller` must not be null.
  explicit MainWindow(ReplayController* controller, QWidget* parent = nullptr);
  ~MainWindow() override;

  /// The model behind the anchor table (unsorted; the view sorts through a proxy).
  AnchorTableModel* anchorTableModel() const { return anchor_model_; }
  /// The model behind the event log.
  EventLogModel* eventLogModel() const { return event_model_; }
  /// Full text of the status bar's matcher label, "Matcher: <description>" (the label shows it
  /// elided when the window is narrow).
  QString matcherLabelText() const;
  /// Text of the status bar's frame label, "Frame i / N" (i frames of N processed).
  QString frameLabelText() const;
  /// Text of the status bar's time label, "t = 1.234 s".
  QString timeLabelText() const;
  /// The last failure reported by the controller, empty if none.
  QString errorText() const { return error_text_; }
  /// The query box ("query_box") asks the reasoner its goal after every frame; these are the
  /// answers last shown, each "0.910  under(block-1,cup-2)", or the error.
  QStringList queryAnswers() const;
  QString queryError() const;

  /// The newest snapshot received (applied or about to be), or null before the first.
  const SnapshotPtr& latestSnapshot() const { return latest_; }

 private:
  void createActions();
  void createCentralWidgets();
  void createStatusBar();
  void connectController();

  void onSnapshot(const SnapshotPtr& snapshot);
  void render();
  void onPlayingChanged(bool playing);
  void onFinished();
  void onFailed(const QString& message);
  void onRestart();
  void togglePlay();
  void showAbout();
  void onQueryAnswered(const QString& goal, const QStringList& answers, const QString& error);

  ReplayController* controller_;
  AnchorTableModel* anchor_model_ = nullptr;
  EventLogModel* event_model_ = nullptr;
  QSortFilterProxyModel* anchor_proxy_ = nullptr;
  QTableView* anchor_view_ = nullptr;
  QTableView* event_view_ = nullptr;
  QLineEdit* query_box_ = nullptr;
  QListWidget* query_answers_ = nullptr;
  QLabel* query_error_ = nullptr;
  QLabel* error_label_ = nullptr;
  ElidedLabel* matcher_label_ = nullptr;
  QLabel* frame_label_ = nullptr;
  QLabel* time_label_ = nullptr;
  QAction* play_action_ = nullptr;
  QAction* step_action_ = nullptr;
  QAction* restart_action_ = nullptr;
  QComboBox* speed_box_ = nullptr;

  QTimer render_timer_;
  SnapshotPtr latest_;
  bool rendered_latest_ = true;
  bool follow_log_ = true;
  QString error_text_;
};

}  // namespace anchorlab::ui
