#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include <QObject>
#include <QString>
#include <QStringList>
#include <QThread>

#include <anchorlab/anchoring/anchoring_system.hpp>
#include <anchorlab/anchoring/matcher.hpp>
#include <anchorlab/learning/label_store.hpp>
#include <anchorlab/pipeline/percept_source.hpp>
#include <anchorlab/pipeline/reasoner.hpp>
#include <anchorlab/pipeline/remote_anchoring.hpp>
#include <anchorlab/ui/snapshot_types.hpp>

namespace anchorlab::ui {

class WorkerBase;

/// Plays a percept source (a percept file, a simulated scenario) through an anchoring system on a
/// worker thread and reports one immutable snapshot per frame (DESIGN.md §2 "Threading").
///
/// The controller lives on the thread that creates it (the GUI thread); its slots only post
/// requests to the worker, so none of them blocks. The worker owns the source, the anchoring
/// system and the replay runner, and paces frames by stream time / speed.
///
/// Every signal is emitted on the controller's thread, after crossing a queued connection from
/// the worker, so receivers (and QSignalSpy) never race the worker. Reports that a restart made
/// stale (snapshots of the previous run still in the queue) are dropped.
class ReplayController : public QObject {
  Q_OBJECT

 public:
  /// `source` and `matcher` must not be null (AnchoringSystem's constructor throws otherwise,
  /// before the worker thread starts). `speed` is a factor on stream time: 1 plays in real time, 2
  /// twice as fast; 0 (or less) processes frames as fast as possible. Starts paused at frame 0.
  ReplayController(std::unique_ptr<pipeline::PerceptSource> source,
                   anchoring::AnchoringSystem::Params params,
                   std::shared_ptr<const anchoring::Matcher> matcher, double speed,
                   QObject* parent = nullptr);
  /// Monitor mode: shows the snapshots of an anchoring system in another process (`remote`, not
  /// null) and annotates against it; labels are stored in this process. Pause freezes the
  /// remote system and play resumes it; restart, sources, matchers and queries are refused
  /// (annotationFailed / queryAnswered say so). Starts playing.
  explicit ReplayController(std::unique_ptr<pipeline::RemoteAnchoring> remote,
                            QObject* parent = nullptr);
  /// Stops the worker thread (waits at most for the frame in progress) and frees the worker.
  ~ReplayController() override;

  /// Makes the reasoner of a run; null for anchoring alone.
  using ReasonerFactory = std::function<std::shared_ptr<pipeline::Reasoner>()>;
  /// Couples a reasoner from `factory` to the anchors, made afresh for every run and restart
  /// on the worker thread before its first frame. A factory that throws (a model that does
  /// not load) fails the run with its message.
  void setReasonerFactory(ReasonerFactory factory);

  /// Asks the reasoner `goal` (e.g. "under(block-1, C)") now and after every frame, answering
  /// through queryAnswered; an empty goal stops asking.
  void setQuery(const QString& goal);

  /// Plays `source` (not null) from its first frame instead of the current one, with new
  /// anchors, like restart(); reports of the old source still queued are dropped.
  void setSource(std::unique_ptr<anchorlab::pipeline::PerceptSource> source);

  /// Swaps the matcher (not null): the next frame, and every run after a restart, use it;
  /// matcherChanged reports it.
  void setMatcher(std::shared_ptr<const anchoring::Matcher> matcher);
  /// Classifies the percepts from the next frame on with `classifier` (not null);
  /// classifierChanged, or annotationFailed when the input's percepts come classified.
  void setClassifier(std::shared_ptr<const classification::Classifier> classifier);

  /// Annotation (DESIGN.md §2; the paper's Fig. 3) works on the newest frame processed and on
  /// the frames before it that the annotation session keeps (AnnotationSession::kPastFrames).
  /// Opens the label store at `path` (created when absent) for the decisions of `annotator` in
  /// `session`; labelStoreOpened or annotationFailed (a corrupt file, a newer schema) answer.
  void openLabelStore(const QString& path, const QString& annotator, const QString& session);
  /// The best `count` anchors for `percept_id` of `frame` (the newest frame or a kept one), as
  /// the system was before it; with `window_k_s` ≥ 0 only anchors last seen within [t − k, t].
  /// candidatesReady answers (annotationFailed when the frame is no longer kept).
  void requestCandidates(std::size_t frame, const QString& percept_id, int count,
                         double window_k_s);
  /// `percept_id` is `chosen_anchor` (labels: that pair 1, the other `shown` 0), or a new
  /// object when `chosen_anchor` is empty (all 0); stored in one transaction. The newest frame
  /// is re-decided (frameAnnotated brings its new snapshot); for an earlier frame only the
  /// labels are stored (pastFrameLabelled).
  void annotate(std::size_t frame, const QString& percept_id, const CandidateList& shown,
                const QString& chosen_anchor, double k_s);
  /// Stores a segment's class label ("this is a mug"); classLabelled or annotationFailed
  /// answer. Undo and redo take it like a decision.
  void labelClass(const learning::ClassLabel& label);
  /// Undo / redo of the newest decision: its labels, and its anchoring action when it is of
  /// the newest frame (then frameAnnotated brings the frame again).
  void undoAnnotation();
  void redoAnnotation();
  /// While playing, stop at each frame with a pair whose matcher score is within `margin` of
  /// the decision boundary (stoppedAtUncertain), so a person labels the uncertain ones.
  void setStopAtUncertain(bool on, double margin);
  /// Exports the open label store as CSV to `path`, imports a CSV file into it, or merges
  /// another store into it (all or nothing); labelStoreMessage says what was done or why not.
  void exportLabels(const QString& csv_path);
  void importLabels(const QString& csv_path);
  void mergeLabels(const QString& other_store);

  ReplayController(const ReplayController&) = delete;
  ReplayController& operator=(const ReplayController&) = delete;

  /// Whether the worker is playing, as it last reported (play() takes effect asynchronously).
  bool isPlaying() const { return playing_; }
  /// The speed factor last requested (0 = as fast as possible).
  double speed() const { return speed_; }
  /// Frames in the source (0 when unknown).
  std::size_t frameCount() const { return frame_count_; }
  /// PerceptSource::name() of the source in use.
  const std::string& sourceName() const { return source_name_; }
  /// Matcher::description() of the matcher in use.
  const std::string& matcherDescription() const { return matcher_description_; }
  /// Whether this is monitor mode (the system runs in another process).
  bool isRemote() const { return remote_; }

 public slots:
  /// Plays from the current frame until the end or pause(). Does nothing at the end.
  void play();
  /// Stops after the frame in progress; the next play() or step() continues from there.
  void pause();
  /// Processes exactly one frame while paused; ignored while playing or at the end.
  void step();
  /// Starts over at frame 0 with a new anchoring system; keeps playing if it was playing.
  void restart();
  /// Changes the speed factor (see the constructor); takes effect from the next frame.
  void setSpeed(double speed);

 signals:
  /// setSource() replaced the source; `name` is the new one's.
  void sourceChanged(QString name);
  /// One frame was processed. Snapshots arrive in frame order.
  void snapshotReady(std::shared_ptr<const anchorlab::pipeline::Snapshot> snapshot);
  /// The last frame of the source was processed.
  void finished();
  /// Playing started or stopped (including at the end and after a failure).
  void playingChanged(bool playing);
  /// Processing a frame threw; playing stopped. `message` is the exception's what().
  void failed(QString message);
  /// The classifier in use changed (setClassifier).
  void classifierChanged(QString description);
  /// The matcher in use changed (setMatcher).
  void matcherChanged(QString description);
  /// The label store is open for annotation.
  void labelStoreOpened(QString path);
  /// An annotation request failed (store, percept, write); `message` is one line.
  void annotationFailed(QString message);
  /// What exportLabels, importLabels or mergeLabels did, or (`error`) why not.
  void labelStoreMessage(QString message, bool error);
  /// The answer to requestCandidates.
  void candidatesReady(QString percept_id, anchorlab::ui::CandidateList candidates);
  /// The newest frame after an annotation, undo or redo.
  void frameAnnotated(std::shared_ptr<const anchorlab::pipeline::Snapshot> snapshot);
  /// A decision about `frame`, before the newest, was stored with that frame's similarities;
  /// the anchors of the frames since were not re-decided. `correction` ("cup-3 is cup-1") is
  /// what applies from the next frame, or empty.
  void pastFrameLabelled(qulonglong frame, QString percept_id, QString correction);
  /// A class label was stored.
  void classLabelled(QString percept_id, QString label);
  /// The session's decisions and labels, and whether undo / redo can do anything.
  void annotationCountsChanged(anchorlab::ui::AnnotationCounts counts, bool can_undo,
                               bool can_redo);
  /// Playing stopped at `frame`, where `percept_id`'s pair scored near the boundary.
  void stoppedAtUncertain(qulonglong frame, QString percept_id);
  /// The answers of the standing query, each "0.910  under(block-1,cup-2)", most probable
  /// first; or `error` (the goal does not parse, no reasoner).
  void queryAnswered(QString goal, QStringList answers, QString error);
  /// Monitor mode: what the remote source waits for, or "receiving".
  void sourceStatus(QString status);

 private:
  void onWorkerPlayingChanged(bool playing);
  /// Moves `worker` to the worker thread, connects its reports and starts the thread.
  void startWorker(WorkerBase* worker);

  QThread thread_;
  /// Lives on thread_; deleted there when the thread finishes.
  WorkerBase* worker_ = nullptr;
  /// Bumped by restart(); reports tagged with an older generation are stale.
  quint64 generation_ = 0;
  bool playing_ = false;
  bool remote_ = false;
  double speed_ = 1.0;
  std::size_t frame_count_ = 0;
  std::string matcher_description_;
  std::string source_name_;
};

}  // namespace anchorlab::ui
