#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QObject>
#include <QString>
#include <QStringList>

#include <anchorlab/learning/label_store.hpp>
#include <anchorlab/pipeline/annotation_session.hpp>
#include <anchorlab/pipeline/percept_source.hpp>
#include <anchorlab/pipeline/reasoner.hpp>
#include <anchorlab/ui/snapshot_types.hpp>

namespace anchorlab::ui {

/// The half of ReplayController that lives on the worker thread: ReplayWorker runs the anchoring
/// system itself, MonitorWorker shows one that runs in another process. ReplayController's
/// documentation says what each request does; they report through these signals, which the
/// controller receives queued. Internal to anchorlab_ui.
class WorkerBase : public QObject {
  Q_OBJECT

 public:
  using ReasonerFactory = std::function<std::shared_ptr<pipeline::Reasoner>()>;

  virtual void play() = 0;
  virtual void pause() = 0;
  virtual void step() = 0;
  virtual void restart(quint64 generation) = 0;
  virtual void replaceSource(std::shared_ptr<std::unique_ptr<pipeline::PerceptSource>> source,
                             quint64 generation) = 0;
  virtual void setReasonerFactory(ReasonerFactory factory) = 0;
  virtual void setQuery(const QString& goal) = 0;
  virtual void setSpeed(double speed) = 0;
  virtual void setMatcher(std::shared_ptr<const anchoring::Matcher> matcher) = 0;
  /// Classifies from the next frame on with `classifier`; classifierChanged or
  /// annotationFailed (a source whose percepts are not classified here) answer.
  virtual void setClassifier(std::shared_ptr<const classification::Classifier> classifier) = 0;

  virtual void openLabelStore(const QString& path,
                              const pipeline::AnnotationSession::Params& params) = 0;
  virtual void requestCandidates(std::size_t frame, const QString& percept_id, int count,
                                 double window_k_s) = 0;
  virtual void annotate(std::size_t frame, const QString& percept_id, const CandidateList& shown,
                        const std::optional<std::string>& chosen, double k_s) = 0;
  /// Stores `label` (a segment's class) in the open label store; classLabelled or
  /// annotationFailed answer.
  virtual void labelClass(const learning::ClassLabel& label) = 0;
  virtual void undoAnnotation() = 0;
  virtual void redoAnnotation() = 0;
  /// While playing, stop at each frame with a pair whose score is within `margin` of the
  /// decision boundary.
  void setStopAtUncertain(bool on, double margin);
  /// Runs `task` on the open label store; its result (or the error) comes as
  /// labelStoreMessage.
  void withLabelStore(const std::function<std::string(learning::LabelStore&)>& task);

 signals:
  void snapshotMade(quint64 generation, std::shared_ptr<const anchorlab::pipeline::Snapshot> s);
  void finishedRun(quint64 generation);
  void failedWith(quint64 generation, QString message);
  void queryAnswered(QString goal, QStringList answers, QString error);
  void playingChanged(bool playing);
  void matcherChanged(QString description);
  void classifierChanged(QString description);
  void labelStoreOpened(QString path);
  void annotationFailed(QString message);
  void candidatesReady(QString percept_id, anchorlab::ui::CandidateList candidates);
  void frameAnnotated(quint64 generation, std::shared_ptr<const anchorlab::pipeline::Snapshot> s);
  /// A decision about a frame before the newest was stored; the anchors were not re-decided.
  /// `correction` ("cup-3 is cup-1") is what the next frame changes, or empty.
  void pastFrameLabelled(qulonglong frame, QString percept_id, QString correction);
  /// A class label was stored.
  void classLabelled(QString percept_id, QString label);
  void annotationCountsChanged(anchorlab::ui::AnnotationCounts counts, bool can_undo,
                               bool can_redo);
  void stoppedAtUncertain(quint64 generation, qulonglong frame, QString percept_id);
  void labelStoreMessage(QString message, bool error);
  /// What a remote source waits for ("waiting for /anchorlab/snapshot"), or "receiving".
  void statusChanged(QString status);

 protected:
  /// The label store annotation writes to; null before one is open.
  virtual learning::LabelStore* labelStore() = 0;
  /// With stop-at-uncertain on: the percept of `events` whose pair scored closest to the
  /// decision boundary, within the margin; empty if none (or the stop is off).
  QString uncertainPercept(const std::vector<anchoring::AnchoringEvent>& events) const;

 private:
  bool stop_at_uncertain_ = false;
  double uncertain_margin_ = 0.25;
};

}  // namespace anchorlab::ui
