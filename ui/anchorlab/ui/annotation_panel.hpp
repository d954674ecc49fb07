#pragma once

#include <QString>
#include <QStringList>
#include <QWidget>

#include <anchorlab/ui/snapshot_types.hpp>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QSpinBox;
class QTableWidget;

namespace anchorlab::ui {

class AnchorThumbnails;

/// The annotation panel (the paper's Fig. 3): the label store in use, the segment selected in
/// the frozen frame, its best N anchors (thumbnail of the latest percept, id, class, colour
/// word, the five similarities, the matcher's score), the time window k, the choices (a
/// candidate, or a new object), undo / redo, the session's counts and the uncertain-decision
/// queue, and the segment's class ("this is a mug") for training the classifier. It only shows
/// and asks; the main window sends the requests to the controller.
///
/// Children are named ("candidate_table", "new_object_button", "count_box", "window_slider",
/// "undo_button", "redo_button", "next_uncertain_button", "stop_uncertain_box",
/// "counts_label", "annotation_message", "class_box", "set_class_button") so tests find them.
class AnnotationPanel : public QWidget {
  Q_OBJECT

 public:
  /// The slider's last position means "every anchor", however long ago it was seen.
  static constexpr double kMaxWindowS = 60.0;

  explicit AnnotationPanel(QWidget* parent = nullptr);

  /// Candidates asked for, from the count box (default 3).
  int candidateCount() const;
  void setCandidateCount(int count);
  /// The time window k in seconds, or −1 for every anchor (the slider at its end).
  double windowS() const;
  void setWindowS(double k_s);

  /// The store decisions go to, and who makes them; an empty path: none open yet.
  void setStore(const QString& path, const QString& annotator);
  /// Whether the source is frozen on frame `frame` (1-based, for the text); `newest` (1-based)
  /// above `frame` says the frame shown is an earlier one.
  void setFrozen(bool frozen, std::size_t frame, std::size_t newest = 0);
  /// The classes offered for a segment (the classifier's, and those given so far); a new one
  /// can be typed.
  void setKnownClasses(const QStringList& labels);
  /// The class typed or picked, trimmed.
  QString className() const;
  void setClassName(const QString& label);
  /// Puts the keyboard focus in the class box (the L key).
  void focusClass();
  /// The segment being annotated (empty: none), and its candidates once they arrive.
  void setSegment(const QString& percept_id);
  QString segment() const { return segment_; }
  /// Shows `candidates` of the selected segment, with the anchors' class and colour word from
  /// `snapshot` and their thumbnails.
  void showCandidates(const CandidateList& candidates, const pipeline::Snapshot& snapshot,
                      const AnchorThumbnails& thumbnails);
  const CandidateList& candidates() const { return candidates_; }
  /// The session's decisions and labels, and what undo / redo can do.
  void setCounts(const AnnotationCounts& counts, bool can_undo, bool can_redo);
  QString countsText() const;
  /// One line for the person: what to do next, what was done, or (in red) what went wrong.
  void showMessage(const QString& message, bool error = false);
  QString message() const;

 signals:
  void candidateChosen(QString anchor_id);
  void newObjectChosen();
  /// "Set class": the selected segment is a `label`.
  void classChosen(QString label);
  /// The count or the window changed: the shown candidates are stale.
  void candidateQueryChanged();
  void undoRequested();
  void redoRequested();
  void nextUncertainRequested();
  void stopAtUncertainChanged(bool on, double margin);
  void openStoreRequested();

 private:
  void updateWindowLabel();

  QLabel* store_label_;
  QLabel* segment_label_;
  QLabel* message_label_;
  QLabel* counts_label_;
  QLabel* window_label_;
  QSpinBox* count_box_;
  QSlider* window_slider_;
  QTableWidget* table_;
  QPushButton* new_object_;
  QPushButton* undo_;
  QPushButton* redo_;
  QPushButton* next_uncertain_;
  QCheckBox* stop_uncertain_;
  QDoubleSpinBox* margin_box_;
  QComboBox* class_box_;
  QPushButton* set_class_;
  QString segment_;
  CandidateList candidates_;
  bool frozen_ = false;
  bool past_frame_ = false;
};

}  // namespace anchorlab::ui
