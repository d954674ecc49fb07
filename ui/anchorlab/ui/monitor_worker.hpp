#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <QTimer>

#include <anchorlab/pipeline/remote_anchoring.hpp>
#include <anchorlab/ui/worker_base.hpp>

namespace anchorlab::ui {

/// The worker of monitor mode (`anchorlab --monitor`): it shows the snapshots of an anchoring
/// system that runs elsewhere (`anchorlab ros`) and annotates against it. Pause freezes the
/// remote system, so its newest frame stays the one to annotate; play resumes it. A decision
/// is sent to the remote system, which re-decides its frame and sends the labels back; they are
/// stored here, in this process's label store. Undo and redo work the same way.
///
/// Restart, a new source, another matcher and queries belong to the remote system: they are
/// refused with a message. Internal to anchorlab_ui.
class MonitorWorker : public WorkerBase {
  Q_OBJECT

 public:
  /// How long a request waits for the remote system's reply.
  static constexpr double kReplyTimeoutS = 10.0;
  /// Freeze and resume wait less: the window must not hang on a node that went away.
  static constexpr double kFreezeTimeoutS = 3.0;

  explicit MonitorWorker(std::unique_ptr<pipeline::RemoteAnchoring> remote);
  ~MonitorWorker() override;

  void play() override;
  void pause() override;
  void step() override;
  void restart(quint64 generation) override;
  void replaceSource(std::shared_ptr<std::unique_ptr<pipeline::PerceptSource>> source,
                     quint64 generation) override;
  void setReasonerFactory(ReasonerFactory factory) override;
  void setQuery(const QString& goal) override;
  void setSpeed(double speed) override;
  void setMatcher(std::shared_ptr<const anchoring::Matcher> matcher) override;
  void setClassifier(std::shared_ptr<const classification::Classifier> classifier) override;

  void openLabelStore(const QString& path,
                      const pipeline::AnnotationSession::Params& params) override;
  void requestCandidates(std::size_t frame, const QString& percept_id, int count,
                         double window_k_s) override;
  void annotate(std::size_t frame, const QString& percept_id, const CandidateList& shown,
                const std::optional<std::string>& chosen, double k_s) override;
  /// Class labels are the window's own: stored here, never sent to the node.
  void labelClass(const learning::ClassLabel& label) override;
  void undoAnnotation() override;
  void redoAnnotation() override;

 protected:
  learning::LabelStore* labelStore() override;

 private:
  /// Takes the snapshots that came, and says when the remote status changes.
  void poll();
  /// Sends `request`; the reply, or null with annotationFailed.
  std::optional<pipeline::AnnotationReply> ask(pipeline::AnnotationRequest request,
                                               double timeout_s = kReplyTimeoutS);
  /// The re-decided snapshot with the images and particles of the snapshot it replaces.
  SnapshotPtr withViewOf(const SnapshotPtr& redecided) const;
  /// Mirrors what a decide, undo or redo did on the node: the labels stored or removed here,
  /// the re-decided frame shown, the counts.
  void mirror(const pipeline::AnnotationReply& reply);
  /// Undo or redo (`op`) on the node, mirrored.
  void changeOnNode(const char* op);
  bool hasStore();

  std::unique_ptr<pipeline::RemoteAnchoring> remote_;
  QTimer poll_timer_{this};
  std::optional<learning::LabelStore> store_;
  pipeline::AnnotationSession::Params params_;
  /// Ids in the local store of the remote session's decisions, newest last (undo removes the
  /// last one); the remote session keeps the same order.
  std::vector<std::int64_t> decision_ids_;
  /// Class labels given here (id in the local store), and undone; `newest_is_class_` orders
  /// them with the node's decisions, so undo and redo take the newest of either.
  std::vector<learning::ClassLabel> class_labels_;
  std::vector<learning::ClassLabel> undone_class_labels_;
  std::vector<bool> newest_is_class_;
  std::vector<bool> undone_is_class_;
  /// The counts the node reported last, with this window's class labels.
  AnnotationCounts counts_;
  bool node_can_undo_ = false;
  bool node_can_redo_ = false;
  void reportCounts();
  SnapshotPtr newest_;
  QString status_;
  quint64 generation_ = 0;
  bool playing_ = true;
};

}  // namespace anchorlab::ui
