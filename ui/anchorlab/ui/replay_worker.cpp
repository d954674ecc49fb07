#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <utility>

#include <anchorlab/ui/replay_worker.hpp>

namespace anchorlab::ui {

ReplayWorker::ReplayWorker(std::unique_ptr<pipeline::PerceptSource> source,
                           anchoring::AnchoringSystem::Params params,
                           std::shared_ptr<const anchoring::Matcher> matcher, double speed)
    : source_(std::move(source)),
      params_(std::move(params)),
      matcher_(std::move(matcher)),
      speed_(speed) {
  // The window's views show the frame's images, cloud and outlines.
  source_->setFrameViews(true);
  resetSystem();
  timer_.setSingleShot(true);
  // Coarse timers may fire up to 5 % late, which would drift noticeably against stream time.
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &ReplayWorker::playNext);
}

ReplayWorker::~ReplayWorker() = default;

void ReplayWorker::play() {
  if (playing_ || runner_->finished()) {
    return;
  }
  setPlaying(true);
  // The first frame is due now; later ones keep their stream-time distance from it.
  restartClock(runner_->nextTime());
  timer_.start(0);
}

void ReplayWorker::pause() {
  timer_.stop();
  setPlaying(false);
}

void ReplayWorker::step() {
  if (!playing_ && !runner_->finished()) {
    processOne();
  }
}

void ReplayWorker::restart(quint64 generation) {
  generation_ = generation;
  timer_.stop();
  resetSystem();
  if (playing_) {
    restartClock(runner_->nextTime());
    timer_.start(0);
  }
}

void ReplayWorker::replaceSource(std::shared_ptr<std::unique_ptr<pipeline::PerceptSource>> source,
                                 quint64 generation) {
  source_ = std::move(*source);
  source_->setFrameViews(true);
  restart(generation);
}

void ReplayWorker::setReasonerFactory(ReasonerFactory factory) {
  // Each run (and each restart) gets a fresh reasoner, made on this thread before its first
  // frame: the embedded Prolog keeps a filter's particles per thread.
  reasoner_factory_ = std::move(factory);
  reasoner_pending_ = true;
}

void ReplayWorker::setQuery(const QString& goal) {
  query_ = goal.trimmed();
  answerQuery();
}

void ReplayWorker::setSpeed(double speed) {
  speed_ = speed;
  if (playing_) {
    // Measure the wait for the next frame from now, at the new speed, from the last frame.
    restartClock(last_time_s_);
    timer_.start(delayToNextMs());
  }
}

void ReplayWorker::setMatcher(std::shared_ptr<const anchoring::Matcher> matcher) {
  matcher_ = std::move(matcher);
  system_->setMatcher(matcher_);
  emit matcherChanged(QString::fromStdString(matcher_->description()));
}

void ReplayWorker::setClassifier(std::shared_ptr<const classification::Classifier> classifier) {
  const QString description = QString::fromStdString(classifier->describe());
  if (source_->setClassifier(std::move(classifier))) {
    emit classifierChanged(description);
  } else {
    emit annotationFailed(tr("This input's percepts come classified (recorded percepts or the "
                             "simulator's truth): a classifier changes nothing; use PCL "
                             "perception (--perception pcl) to classify them"));
  }
}

void ReplayWorker::resetSystem() {
  // The runner refers to the system, so it goes first and comes back last.
  runner_.reset();
  system_ = std::make_unique<anchoring::AnchoringSystem>(params_, matcher_);
  source_->rewind();
  runner_ = std::make_unique<pipeline::ReplayRunner>(*source_, *system_);
  last_time_s_ = runner_->nextTime();
  reasoner_pending_ = true;
  if (annotation_) {
    annotation_->clearFrame();
  }
}

void ReplayWorker::setPlaying(bool playing) {
  if (playing_ != playing) {
    playing_ = playing;
    emit playingChanged(playing_);
  }
}

void ReplayWorker::restartClock(double origin_stream_s) {
  clock_origin_s_ = origin_stream_s;
  clock_.start();
}

int ReplayWorker::delayToNextMs() const {
  // Stream time since the clock origin / speed.
  if (speed_ <= 0.0) {
    return 0;
  }
  const double due_ms = (runner_->nextTime() - clock_origin_s_) / speed_ * 1000.0;
  const double wait_ms = due_ms - static_cast<double>(clock_.elapsed());
  // QTimer takes an int; a very slow speed may ask for longer than that.
  const double capped = std::clamp(wait_ms, 0.0, double{std::numeric_limits<int>::max()});
  return static_cast<int>(std::lround(capped));
}

void ReplayWorker::playNext() {
  if (!playing_ || !processOne()) {
    return;
  }
  // Returning to the event loop between frames, even at 0 ms, lets pause and restart in.
  timer_.start(delayToNextMs());
}

bool ReplayWorker::processOne() {
  QString uncertain;
  std::size_t frame = 0;
  try {
    if (reasoner_pending_ && reasoner_factory_) {
      runner_->setReasoner(reasoner_factory_());
    }
    reasoner_pending_ = false;
    if (annotation_) {
      for (const std::string& correction : annotation_->applyCorrections(*system_)) {
        emit labelStoreMessage(QString::fromStdString(correction), false);
      }
      annotation_->beforeFrame(*system_);
    }
    auto snapshot = runner_->step();
    last_time_s_ = snapshot->time_s;
    frame = snapshot->frame;
    if (annotation_) {
      annotation_->afterFrame(runner_->lastFrame().percepts, runner_->lastDecision(), snapshot);
    }
    uncertain = uncertainPercept(runner_->lastDecision().events);
    emit snapshotMade(generation_, std::move(snapshot));
    answerQuery();
  } catch (const std::exception& error) {
    timer_.stop();
    setPlaying(false);
    emit failedWith(generation_, QString::fromStdString(error.what()));
    return false;
  }
  if (runner_->finished()) {
    timer_.stop();
    setPlaying(false);
    emit finishedRun(generation_);
    return false;
  }
  if (!uncertain.isEmpty()) {
    // The queue of uncertain decisions: stop here so the person can label this one.
    timer_.stop();
    setPlaying(false);
    emit stoppedAtUncertain(generation_, frame, uncertain);
    return false;
  }
  return true;
}

void ReplayWorker::answerQuery() {
  // Asked here on the worker thread, where the reasoner's particles live.
  if (query_.isEmpty()) {
    return;
  }
  QStringList answers;
  QString error;
  if (!runner_->reasoner()) {
    error = tr("no reasoner: anchoring alone");
  } else {
    try {
      for (const pipeline::ReasonerAnswer& answer :
           runner_->reasoner()->query(query_.toStdString())) {
        answers << QStringLiteral("%1  %2").arg(QString::number(answer.probability, 'f', 3),
                                                QString::fromStdString(answer.instance));
      }
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
  }
  emit queryAnswered(query_, answers, error);
}

void ReplayWorker::openLabelStore(const QString& path,
                                  const pipeline::AnnotationSession::Params& params) {
  try {
    annotation_ = std::make_unique<pipeline::AnnotationSession>(
        learning::LabelStore::open(path.toStdString()), params);
  } catch (const std::exception& e) {
    // The store in use, if any, stays.
    emit annotationFailed(QString::fromUtf8(e.what()));
    return;
  }
  emit labelStoreOpened(path);
  reportCounts();
}

bool ReplayWorker::canAnnotate(std::size_t frame) {
  if (!annotation_) {
    emit annotationFailed(tr("Open a label store first (Annotate ▸ Label store…)"));
    return false;
  }
  if (!annotation_->hasFrame()) {
    emit annotationFailed(
        tr("Step one frame first: the frame to annotate is the next one "
           "processed"));
    return false;
  }
  if (!annotation_->canAnnotate(frame)) {
    emit annotationFailed(tr("Frame %1 is no longer kept for annotation (the newest is %2)")
                              .arg(frame + 1)
                              .arg(annotation_->frame() + 1));
    return false;
  }
  return true;
}

void ReplayWorker::requestCandidates(std::size_t frame, const QString& percept_id, int count,
                                     double window_k_s) {
  if (!canAnnotate(frame)) {
    return;
  }
  try {
    const std::optional<double> window =
        window_k_s >= 0.0 ? std::optional<double>(window_k_s) : std::nullopt;
    emit candidatesReady(percept_id, annotation_->candidatesAt(
                                         frame, percept_id.toStdString(),
                                         static_cast<std::size_t>(std::max(1, count)), window));
  } catch (const std::exception& e) {
    emit annotationFailed(QString::fromUtf8(e.what()));
  }
}

void ReplayWorker::annotate(std::size_t frame, const QString& percept_id,
                            const CandidateList& shown, const std::optional<std::string>& chosen,
                            double k_s) {
  if (!canAnnotate(frame)) {
    return;
  }
  try {
    SnapshotPtr snapshot =
        annotation_->decideAt(*system_, frame, percept_id.toStdString(), shown, chosen, k_s);
    if (snapshot) {
      emit frameAnnotated(generation_, std::move(snapshot));
    } else {
      emit pastFrameLabelled(frame, percept_id,
                             QString::fromStdString(annotation_->pendingCorrection()));
    }
  } catch (const std::exception& e) {
    emit annotationFailed(QString::fromUtf8(e.what()));
  }
  reportCounts();
}

void ReplayWorker::labelClass(const learning::ClassLabel& label) {
  if (!annotation_) {
    emit annotationFailed(tr("Open a label store first (Annotate ▸ Label store…)"));
    return;
  }
  try {
    annotation_->labelClass(label);
    emit classLabelled(QString::fromStdString(label.percept_id),
                       QString::fromStdString(label.label));
  } catch (const std::exception& e) {
    emit annotationFailed(QString::fromUtf8(e.what()));
  }
  reportCounts();
}

void ReplayWorker::undoAnnotation() {
  changeAnnotation(&pipeline::AnnotationSession::undo);
}

void ReplayWorker::redoAnnotation() {
  changeAnnotation(&pipeline::AnnotationSession::redo);
}

void ReplayWorker::changeAnnotation(pipeline::AnnotationSession::Change (
    pipeline::AnnotationSession::*change)(anchoring::AnchoringSystem&)) {
  if (!annotation_) {
    return;
  }
  try {
    const pipeline::AnnotationSession::Change done = ((*annotation_).*change)(*system_);
    if (done.snapshot) {
      emit frameAnnotated(generation_, done.snapshot);
    }
  } catch (const std::exception& e) {
    emit annotationFailed(QString::fromUtf8(e.what()));
  }
  reportCounts();
}

learning::LabelStore* ReplayWorker::labelStore() {
  return annotation_ ? &annotation_->store() : nullptr;
}

void ReplayWorker::reportCounts() {
  if (annotation_) {
    emit annotationCountsChanged(annotation_->counts(), annotation_->canUndo(),
                                 annotation_->canRedo());
  }
}

}  // namespace anchorlab::ui
