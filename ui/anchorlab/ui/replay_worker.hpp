#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>

#include <anchorlab/anchoring/anchoring_system.hpp>
#include <anchorlab/pipeline/annotation_session.hpp>
#include <anchorlab/pipeline/percept_source.hpp>
#include <anchorlab/pipeline/reasoner.hpp>
#include <anchorlab/pipeline/replay_runner.hpp>
#include <anchorlab/ui/snapshot_types.hpp>
#include <anchorlab/ui/worker_base.hpp>

namespace anchorlab::ui {

/// The worker that runs the anchoring system: it owns the source, the anchoring system, the
/// replay runner, the reasoner and the annotation session. Only ever touched from the worker
/// thread (after construction), so it needs no locks. Internal to anchorlab_ui.
class ReplayWorker : public WorkerBase {
  Q_OBJECT

 public:
  ReplayWorker(std::unique_ptr<pipeline::PerceptSource> source,
               anchoring::AnchoringSystem::Params params,
               std::shared_ptr<const anchoring::Matcher> matcher, double speed);
  ~ReplayWorker() override;

  void play() override;
  void pause() override;
  void step() override;
  void restart(quint64 generation) override;
  void replaceSource(std::shared_ptr<std::unique_ptr<pipeline::PerceptSource>> source,
                     quint64 generation) override;
  void setReasonerFactory(ReasonerFactory factory) override;
  void setQuery(const QString& goal) override;
  void setSpeed(double speed) override;
  /// The matcher of the next frame, and of every run after a restart.
  void setMatcher(std::shared_ptr<const anchoring::Matcher> matcher) override;
  void setClassifier(std::shared_ptr<const classification::Classifier> classifier) override;

  /// Annotation (ReplayController's documentation says what each does).
  void openLabelStore(const QString& path,
                      const pipeline::AnnotationSession::Params& params) override;
  void requestCandidates(std::size_t frame, const QString& percept_id, int count,
                         double window_k_s) override;
  void annotate(std::size_t frame, const QString& percept_id, const CandidateList& shown,
                const std::optional<std::string>& chosen, double k_s) override;
  void labelClass(const learning::ClassLabel& label) override;
  void undoAnnotation() override;
  void redoAnnotation() override;

 protected:
  learning::LabelStore* labelStore() override;

 private:
  void resetSystem();
  void setPlaying(bool playing);
  void restartClock(double origin_stream_s);
  int delayToNextMs() const;
  void playNext();
  bool processOne();
  void answerQuery();
  void reportCounts();
  /// Undo or redo (`change`), reporting the re-decided frame and the counts.
  void changeAnnotation(pipeline::AnnotationSession::Change (pipeline::AnnotationSession::*change)(
      anchoring::AnchoringSystem&));
  /// False (with annotationFailed) when there is no store or `frame` is not the newest.
  bool canAnnotate(std::size_t frame);

  std::unique_ptr<pipeline::PerceptSource> source_;
  anchoring::AnchoringSystem::Params params_;
  std::shared_ptr<const anchoring::Matcher> matcher_;
  std::unique_ptr<anchoring::AnchoringSystem> system_;
  std::unique_ptr<pipeline::ReplayRunner> runner_;
  std::unique_ptr<pipeline::AnnotationSession> annotation_;
  QTimer timer_{this};
  QElapsedTimer clock_;
  double clock_origin_s_ = 0.0;
  double last_time_s_ = 0.0;
  double speed_ = 1.0;
  bool playing_ = false;
  quint64 generation_ = 0;
  ReasonerFactory reasoner_factory_;
  QString query_;
  bool reasoner_pending_ = false;
};

}  // namespace anchorlab::ui
