#pragma once

#include <memory>
#include <optional>

#include <QElapsedTimer>
#include <QMainWindow>
#include <QPointer>
#include <QSet>
#include <QString>
#include <QStringList>
#include <QTimer>

#include <anchorlab/learning/matcher_trainer.hpp>
#include <anchorlab/pipeline/run_stats_log.hpp>
#include <anchorlab/ui/anchor_thumbnails.hpp>
#include <anchorlab/ui/pipeline_status.hpp>
#include <anchorlab/ui/snapshot_history.hpp>
#include <anchorlab/ui/snapshot_types.hpp>
#include <anchorlab/ui/source_request.hpp>

class QAction;
class QComboBox;
class QDockWidget;
class QLabel;
class QMenu;
class QSortFilterProxyModel;
class QTableView;

namespace anchorlab::ui {

class AnchorTableModel;
class AnnotationPanel;
class CameraView;
class ElidedLabel;
class EventLogModel;
class MapView;
class QueryPanel;
class ReplayController;
class SceneView;
class TimelineWidget;
class TrainingDialog;

/// The monitoring window (DESIGN.md §2): the camera view in the middle; the top-down map, the
/// 3-D view, the anchor table, the event log and the reasoner's query box in docks; the
/// timeline under them; replay controls, view options and the pipeline's pace in the bars. It
/// wires widgets to the controller and delegates everything else.
///
/// The views show one snapshot: the newest while the window follows the run, or one from the
/// bounded history after the user stepped back or jumped to an event (the run pauses then;
/// play or "Live" follows it again).
///
/// Does not own `controller` (pass the window, or an object outliving it, as the controller's
/// parent); the controller must outlive the window or be destroyed together with it.
///
/// Actions, docks and widgets carry object names ("play_action", "step_back_action",
/// "map_dock", "speed_box", …) so tests and scripts find them with findChild().
///
/// Rendering is batched: the views take the newest snapshot at most every kRenderIntervalMs,
/// while every snapshot's events go to the log and timeline on arrival.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  /// Time between two renders of the newest snapshot, milliseconds.
  static constexpr int kRenderIntervalMs = 30;

  /// `controller` must not be null.
  explicit MainWindow(ReplayController* controller, QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Enables File ▸ Open: `scenario_names` are the shipped scenarios listed in the menu;
  /// `factory` makes the source of a choice.
  void setSourceFactory(SourceFactory factory, const QStringList& scenario_names);
  /// Plays `request` instead of the current source. A source that cannot be made leaves the
  /// current one playing and shows the one-line reason; returns whether it opened.
  bool openSource(const SourceRequest& request);
  /// The last source opened from the menu (settings), if any.
  static bool lastSource(SourceRequest& request);

  /// Restores the dock layout, window geometry and view options saved at the last close.
  void restoreSettings();
  /// Saves them (also done on close).
  void saveSettings() const;

  /// Once a snapshot at stream time ≥ `after_s` has been shown (or the input ended before),
  /// saves the whole window to `path` (PNG) and emits screenshotTaken.
  void scheduleScreenshot(const QString& path, double after_s);
  /// Appends the run's figures to `path` once a minute (pipeline::RunStatsLog, with the
  /// history's size); throws InputError when the file cannot be opened.
  void writeStatsTo(const QString& path);
  /// Saves the anchors of the shown snapshot to `path` (resources/schemas/anchors.schema.json);
  /// false (with the reason in errorText()) when there is none or the file cannot be written.
  bool exportAnchors(const QString& path);

  /// Annotation (the paper's Fig. 3; see README "Annotation"): decisions of `annotator` go to
  /// the label store at `path`, created when absent. The answer comes asynchronously: the
  /// panel shows the store, or the one-line reason it did not open.
  void openLabelStore(const QString& path, const QString& annotator);
  /// Whether the source is frozen for annotation.
  bool isFrozen() const;
  /// Selects `percept_id` of the frozen frame for annotation and asks for its candidates, as a
  /// click on its segment does.
  void selectSegment(const QString& percept_id);
  /// The person's answer for the selected segment: the `index`-th candidate shown (0-based), or
  /// a new object.
  void chooseCandidate(int index);
  void chooseNewObject();
  /// "Set class": the selected segment of the frame shown is the panel's class.
  void chooseClass(const QString& label);
  /// While frozen, a frame was shown: the annotation panel follows it (the newest, or an
  /// earlier one from the timeline).
  void onFrozenFrameShown();
  void onPastFrameLabelled(qulonglong frame, const QString& percept_id,
                           const QString& correction);
  void onClassLabelled(const QString& percept_id, const QString& label);
  AnnotationPanel* annotationPanel() const { return annotation_panel_; }

  /// The parameters Tools ▸ Train matcher uses for the four kinds (the configuration's
  /// training.* keys).
  void setTrainingParams(const learning::TrainingParams& params) { training_params_ = params; }
  /// Opens the training dialog (Tools ▸ Train matcher…, Ctrl+T), pre-filled with the label
  /// store being annotated; its "Use this model" swaps the running matcher at the next frame.
  /// The window owns the dialog; one at a time.
  TrainingDialog* showTrainingDialog();

  AnchorTableModel* anchorTableModel() const { return anchor_model_; }
  EventLogModel* eventLogModel() const { return event_model_; }
  CameraView* cameraView() const { return camera_view_; }
  MapView* mapView() const { return map_view_; }
  SceneView* sceneView() const { return scene_view_; }
  TimelineWidget* timeline() const { return timeline_; }
  const SnapshotHistory& history() const { return history_; }

  /// Full text of the status bar's matcher label, "Matcher: <description>".
  QString matcherLabelText() const;
  /// Text of the status bar's frame label, "Frame i / N" (the shown frame is the i-th of N).
  QString frameLabelText() const;
  /// Text of the status bar's time label, "t = 1.234 s".
  QString timeLabelText() const;
  /// Text of the status bar's pace label, "render 4.1 · … ms · 14.8 fps".
  QString paceLabelText() const;
  /// The last failure reported by the controller or a source that did not open, empty if none.
  QString errorText() const { return error_text_; }
  /// The query box's answers last shown, each "0.910  under(block-1,cup-2)", and its error.
  QStringList queryAnswers() const;
  QString queryError() const;

  /// The newest snapshot received, or null before the first.
  const SnapshotPtr& latestSnapshot() const { return latest_; }
  /// The snapshot the views show (the newest, or one from the history), null before the first.
  const SnapshotPtr& shownSnapshot() const { return shown_; }
  /// Whether the views follow the newest snapshot.
  bool followsLive() const { return following_; }
  /// The anchor highlighted in every view, empty if none.
  QString selectedAnchor() const { return selected_anchor_; }

 public slots:
  /// Pauses and shows `frame` from the history (the nearest kept frame before it if it is no
  /// longer kept).
  void showFrame(std::size_t frame);
  /// Seeks ahead to `frame`, not processed yet: plays as fast as possible up to it, then
  /// pauses there (Play goes on at the chosen speed).
  void seekAhead(std::size_t frame);
  /// One frame back in the history.
  void stepBack();
  /// Follows the newest snapshot again.
  void showLive();
  /// Asks the reasoner `goal` after every frame, through the query box (empty: stop).
  void askQuery(const QString& goal);
  /// Highlights `anchor_id` in every view and selects its table row (empty: none).
  void selectAnchor(const QString& anchor_id);

 signals:
  /// scheduleScreenshot() saved the window (`ok`) or failed.
  void screenshotTaken(QString path, bool ok);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void createActions();
  void createViewMenu();
  void createViews();
  void createStatusBar();
  void connectController();
  QDockWidget* addDock(const QString& title, const QString& name, QWidget* content,
                       Qt::DockWidgetArea area);

  void onSnapshot(const SnapshotPtr& snapshot);
  void render();
  void showInViews(const SnapshotPtr& snapshot);
  void onPlayingChanged(bool playing);
  void onFinished();
  void onFailed(const QString& message);
  void onRestart();
  void onStep();
  void togglePlay();
  void toggleFreeze();
  void resetViews();
  void clearViews();
  void showError(const QString& message);
  void saveViewImage(QWidget* view, const QString& what);
  void chooseExportFile();
  void showShortcuts();
  void showAbout();
  void takeScheduledScreenshot();
  void createAnnotation();
  void requestCandidates();
  void onCandidates(const QString& percept_id, const CandidateList& candidates);
  void onFrameAnnotated(const SnapshotPtr& snapshot);
  void onStoppedAtUncertain(qulonglong frame, const QString& percept_id);
  void selectNextUncertain();
  void chooseStoreFile();

  ReplayController* controller_;
  AnchorTableModel* anchor_model_ = nullptr;
  EventLogModel* event_model_ = nullptr;
  QSortFilterProxyModel* anchor_proxy_ = nullptr;
  QTableView* anchor_view_ = nullptr;
  QTableView* event_view_ = nullptr;
  CameraView* camera_view_ = nullptr;
  MapView* map_view_ = nullptr;
  SceneView* scene_view_ = nullptr;
  TimelineWidget* timeline_ = nullptr;
  QueryPanel* query_panel_ = nullptr;
  QLabel* error_label_ = nullptr;
  ElidedLabel* matcher_label_ = nullptr;
  QLabel* pace_label_ = nullptr;
  QLabel* frame_label_ = nullptr;
  QLabel* time_label_ = nullptr;
  QAction* play_action_ = nullptr;
  QAction* step_action_ = nullptr;
  QAction* step_back_action_ = nullptr;
  QAction* live_action_ = nullptr;
  QAction* restart_action_ = nullptr;
  QAction* freeze_action_ = nullptr;
  QAction* reset_view_action_ = nullptr;
  QAction* depth_action_ = nullptr;
  QAction* particles_action_ = nullptr;
  QAction* trails_action_ = nullptr;
  QAction* cloud_action_ = nullptr;
  QMenu* open_menu_ = nullptr;
  QComboBox* speed_box_ = nullptr;
  /// The frame a seek ahead plays to, while it does.
  std::optional<std::size_t> seek_target_;
  AnnotationPanel* annotation_panel_ = nullptr;
  AnchorThumbnails thumbnails_;
  /// The percept an annotation was sent for (its event goes to the log when it comes back).
  QString annotating_percept_;
  QString annotator_;
  QString label_store_path_;
  /// The frame the annotation panel is on while frozen.
  std::optional<std::size_t> annotation_frame_;
  /// Classes given as class labels in this window, offered with the anchors' classes.
  QStringList given_classes_;
  learning::TrainingParams training_params_;
  QPointer<TrainingDialog> training_dialog_;
  /// Segments already annotated in the frame `annotated_frame_`, which the queue skips.
  QSet<QString> annotated_segments_;
  std::size_t annotated_frame_ = 0;

  SourceFactory source_factory_;
  SnapshotHistory history_;
  PipelineStatus pace_;
  QElapsedTimer wall_clock_;
  QTimer render_timer_;
  SnapshotPtr latest_;
  SnapshotPtr shown_;
  bool following_ = true;
  bool rendered_latest_ = true;
  bool follow_log_ = true;
  bool finished_ = false;
  QString selected_anchor_;
  QString error_text_;
  QString screenshot_path_;
  std::unique_ptr<pipeline::RunStatsLog> stats_;
  double screenshot_after_s_ = 0.0;
};

}  // namespace anchorlab::ui
