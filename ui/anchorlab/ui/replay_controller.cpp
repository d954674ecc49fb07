#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>
#include <utility>

#include <QElapsedTimer>
#include <QTimer>

#include <anchorlab/pipeline/replay_runner.hpp>
#include <anchorlab/ui/replay_controller.hpp>

namespace anchorlab::ui {

/// The half of the controller that lives on the worker thread. Only ever touched from there
/// (after construction), so it needs no locks; it talks to the controller through signals.
class ReplayWorker : public QObject {
  Q_OBJECT

 public:
  ReplayWorker(std::unique_ptr<pipeline::PerceptSource> source,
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

  void play() {
    if (playing_ || runner_->finished()) {
      return;
    }
    setPlaying(true);
    // The first frame is due now; later ones keep their stream-time distance from it.
    restartClock(runner_->nextTime());
    timer_.start(0);
  }

  void pause() {
    timer_.stop();
    setPlaying(false);
  }

  void step() {
    if (!playing_ && !runner_->finished()) {
      processOne();
    }
  }

  void restart(quint64 generation) {
    generation_ = generation;
    timer_.stop();
    resetSystem();
    if (playing_) {
      restartClock(runner_->nextTime());
      timer_.start(0);
    }
  }

  /// Plays `source` from its first frame instead, with new anchors; keeps playing if it was.
  void replaceSource(std::shared_ptr<std::unique_ptr<pipeline::PerceptSource>> source,
                     quint64 generation) {
    source_ = std::move(*source);
    source_->setFrameViews(true);
    restart(generation);
  }

  /// Each run (and each restart) gets a fresh reasoner from `factory`, made on this thread
  /// before its first frame: the embedded Prolog keeps a filter's particles per thread.
  void setReasonerFactory(ReplayController::ReasonerFactory factory) {
    reasoner_factory_ = std::move(factory);
    reasoner_pending_ = true;
  }

  /// The goal asked after every frame from now on (empty: none), and once right away.
  void setQuery(const QString& goal) {
    query_ = goal.trimmed();
    answerQuery();
  }

  void setSpeed(double speed) {
    speed_ = speed;
    if (playing_) {
      // Measure the wait for the next frame from now, at the new speed, from the last frame.
      restartClock(last_time_s_);
      timer_.start(delayToNextMs());
    }
  }

 signals:
  void snapshotMade(quint64 generation, std::shared_ptr<const anchorlab::pipeline::Snapshot> s);
  void finishedRun(quint64 generation);
  void failedWith(quint64 generation, QString message);
  void queryAnswered(QString goal, QStringList answers, QString error);
  void playingChanged(bool playing);

 private:
  void resetSystem() {
    // The runner refers to the system, so it goes first and comes back last.
    runner_.reset();
    system_ = std::make_unique<anchoring::AnchoringSystem>(params_, matcher_);
    source_->rewind();
    runner_ = std::make_unique<pipeline::ReplayRunner>(*source_, *system_);
    last_time_s_ = runner_->nextTime();
    reasoner_pending_ = true;
  }

  void setPlaying(bool playing) {
    if (playing_ != playing) {
      playing_ = playing;
      emit playingChanged(playing_);
    }
  }

  void restartClock(double origin_stream_s) {
    clock_origin_s_ = origin_stream_s;
    clock_.start();
  }

  /// Milliseconds until the next frame is due: stream time since the clock origin / speed.
  int delayToNextMs() const {
    if (speed_ <= 0.0) {
      return 0;
    }
    const double due_ms = (runner_->nextTime() - clock_origin_s_) / speed_ * 1000.0;
    const double wait_ms = due_ms - static_cast<double>(clock_.elapsed());
    // QTimer takes an int; a very slow speed may ask for longer than that.
    const double capped = std::clamp(wait_ms, 0.0, double{std::numeric_limits<int>::max()});
    return static_cast<int>(std::lround(capped));
  }

  void playNext() {
    if (!playing_ || !processOne()) {
      return;
    }
    // Returning to the event loop between frames, even at 0 ms, lets pause and restart in.
    timer_.start(delayToNextMs());
  }

  /// Processes the next frame; false when playing has to stop (the end or an error).
  bool processOne() {
    try {
      if (reasoner_pending_ && reasoner_factory_) {
        runner_->setReasoner(reasoner_factory_());
      }
      reasoner_pending_ = false;
      auto snapshot = runner_->step();
      last_time_s_ = snapshot->time_s;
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
    return true;
  }

  // Asks the standing query of the reasoner, here on the worker thread, where the reasoner's
  // particles live.
  void answerQuery() {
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

  std::unique_ptr<pipeline::PerceptSource> source_;
  anchoring::AnchoringSystem::Params params_;
  std::shared_ptr<const anchoring::Matcher> matcher_;
  std::unique_ptr<anchoring::AnchoringSystem> system_;
  std::unique_ptr<pipeline::ReplayRunner> runner_;
  QTimer timer_{this};
  QElapsedTimer clock_;
  double clock_origin_s_ = 0.0;
  double last_time_s_ = 0.0;
  double speed_ = 1.0;
  bool playing_ = false;
  quint64 generation_ = 0;
  ReplayController::ReasonerFactory reasoner_factory_;
  QString query_;
  bool reasoner_pending_ = false;
};

ReplayController::ReplayController(std::unique_ptr<pipeline::PerceptSource> source,
                                   anchoring::AnchoringSystem::Params params,
                                   std::shared_ptr<const anchoring::Matcher> matcher, double speed,
                                   QObject* parent)
    : QObject(parent),
      speed_(speed),
      frame_count_(source ? source->frameCount() : 0),
      source_name_(source ? source->name() : std::string()) {
  if (!matcher) {
    throw std::invalid_argument("ReplayController: matcher must not be null");
  }
  if (!source) {
    throw std::invalid_argument("ReplayController: source must not be null");
  }
  registerSnapshotMetaType();
  matcher_description_ = matcher->description();
  worker_ = new ReplayWorker(std::move(source), std::move(params), std::move(matcher), speed);
  worker_->moveToThread(&thread_);
  // QThread deletes objects whose deleteLater() came in as it finishes, on that thread.
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);

  // Receivers are `this`, so these are queued onto the controller's thread.
  connect(worker_, &ReplayWorker::snapshotMade, this, [this](quint64 generation, SnapshotPtr s) {
    if (generation == generation_) {
      emit snapshotReady(std::move(s));
    }
  });
  connect(worker_, &ReplayWorker::finishedRun, this, [this](quint64 generation) {
    if (generation == generation_) {
      emit finished();
    }
  });
  connect(worker_, &ReplayWorker::failedWith, this, [this](quint64 generation, QString message) {
    if (generation == generation_) {
      emit failed(message);
    }
  });
  connect(worker_, &ReplayWorker::playingChanged, this, &ReplayController::onWorkerPlayingChanged);
  connect(worker_, &ReplayWorker::queryAnswered, this, &ReplayController::queryAnswered);

  thread_.setObjectName(QStringLiteral("anchorlab-replay"));
  thread_.start();
}

void ReplayController::setReasonerFactory(ReasonerFactory factory) {
  QMetaObject::invokeMethod(
      worker_,
      [worker = worker_, f = std::move(factory)]() mutable {
        worker->setReasonerFactory(std::move(f));
      },
      Qt::QueuedConnection);
}

void ReplayController::setQuery(const QString& goal) {
  QMetaObject::invokeMethod(
      worker_, [w = worker_, goal] { w->setQuery(goal); }, Qt::QueuedConnection);
}

ReplayController::~ReplayController() {
  // quit() takes effect once the worker is back in its event loop, i.e. after at most the frame
  // in progress; pending timer events are simply dropped.
  thread_.quit();
  thread_.wait();
}

void ReplayController::play() {
  QMetaObject::invokeMethod(
      worker_, [w = worker_] { w->play(); }, Qt::QueuedConnection);
}

void ReplayController::pause() {
  QMetaObject::invokeMethod(
      worker_, [w = worker_] { w->pause(); }, Qt::QueuedConnection);
}

void ReplayController::step() {
  QMetaObject::invokeMethod(
      worker_, [w = worker_] { w->step(); }, Qt::QueuedConnection);
}

void ReplayController::restart() {
  ++generation_;
  QMetaObject::invokeMethod(
      worker_, [w = worker_, g = generation_] { w->restart(g); }, Qt::QueuedConnection);
}

void ReplayController::setSource(std::unique_ptr<pipeline::PerceptSource> source) {
  if (!source) {
    throw std::invalid_argument("ReplayController::setSource: source must not be null");
  }
  ++generation_;
  frame_count_ = source->frameCount();
  source_name_ = source->name();
  // invokeMethod copies its functor, so the source travels in a shared holder.
  auto holder = std::make_shared<std::unique_ptr<pipeline::PerceptSource>>(std::move(source));
  QMetaObject::invokeMethod(
      worker_, [w = worker_, holder, g = generation_] { w->replaceSource(holder, g); },
      Qt::QueuedConnection);
  emit sourceChanged(QString::fromStdString(source_name_));
}

void ReplayController::setSpeed(double speed) {
  speed_ = speed;
  QMetaObject::invokeMethod(
      worker_, [w = worker_, speed] { w->setSpeed(speed); }, Qt::QueuedConnection);
}

void ReplayController::onWorkerPlayingChanged(bool playing) {
  if (playing_ != playing) {
    playing_ = playing;
    emit playingChanged(playing_);
  }
}

}  // namespace anchorlab::ui

// The worker is a private Q_OBJECT of this file; AUTOMOC compiles its meta-object from here.
#include "replay_controller.moc"
