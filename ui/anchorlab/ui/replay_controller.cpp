#include <stdexcept>
#include <utility>

#include <anchorlab/ui/monitor_worker.hpp>
#include <anchorlab/ui/replay_controller.hpp>
#include <anchorlab/ui/replay_worker.hpp>

namespace anchorlab::ui {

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
  startWorker(new ReplayWorker(std::move(source), std::move(params), std::move(matcher), speed));
}

ReplayController::ReplayController(std::unique_ptr<pipeline::RemoteAnchoring> remote,
                                   QObject* parent)
    : QObject(parent), speed_(1.0) {
  if (!remote) {
    throw std::invalid_argument("ReplayController: remote must not be null");
  }
  registerSnapshotMetaType();
  source_name_ = remote->name();
  matcher_description_ = "the node's";
  remote_ = true;
  // A live system plays from the start.
  playing_ = true;
  startWorker(new MonitorWorker(std::move(remote)));
}

void ReplayController::startWorker(WorkerBase* worker) {
  worker_ = worker;
  worker_->moveToThread(&thread_);
  // QThread deletes objects whose deleteLater() came in as it finishes, on that thread.
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);

  // Receivers are `this`, so these are queued onto the controller's thread.
  connect(worker_, &WorkerBase::snapshotMade, this, [this](quint64 generation, SnapshotPtr s) {
    if (generation == generation_) {
      emit snapshotReady(std::move(s));
    }
  });
  connect(worker_, &WorkerBase::finishedRun, this, [this](quint64 generation) {
    if (generation == generation_) {
      emit finished();
    }
  });
  connect(worker_, &WorkerBase::failedWith, this, [this](quint64 generation, QString message) {
    if (generation == generation_) {
      emit failed(message);
    }
  });
  connect(worker_, &WorkerBase::playingChanged, this, &ReplayController::onWorkerPlayingChanged);
  connect(worker_, &WorkerBase::queryAnswered, this, &ReplayController::queryAnswered);
  connect(worker_, &WorkerBase::matcherChanged, this, [this](const QString& description) {
    matcher_description_ = description.toStdString();
    emit matcherChanged(description);
  });
  connect(worker_, &WorkerBase::classifierChanged, this, &ReplayController::classifierChanged);
  connect(worker_, &WorkerBase::labelStoreOpened, this, &ReplayController::labelStoreOpened);
  connect(worker_, &WorkerBase::annotationFailed, this, &ReplayController::annotationFailed);
  connect(worker_, &WorkerBase::candidatesReady, this, &ReplayController::candidatesReady);
  connect(worker_, &WorkerBase::labelStoreMessage, this, &ReplayController::labelStoreMessage);
  connect(worker_, &WorkerBase::annotationCountsChanged, this,
          &ReplayController::annotationCountsChanged);
  connect(worker_, &WorkerBase::frameAnnotated, this, [this](quint64 generation, SnapshotPtr s) {
    if (generation == generation_) {
      emit frameAnnotated(std::move(s));
    }
  });
  connect(worker_, &WorkerBase::pastFrameLabelled, this, &ReplayController::pastFrameLabelled);
  connect(worker_, &WorkerBase::classLabelled, this, &ReplayController::classLabelled);
  connect(worker_, &WorkerBase::statusChanged, this, &ReplayController::sourceStatus);
  connect(worker_, &WorkerBase::stoppedAtUncertain, this,
          [this](quint64 generation, qulonglong frame, const QString& percept_id) {
            if (generation == generation_) {
              emit stoppedAtUncertain(frame, percept_id);
            }
          });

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

void ReplayController::setClassifier(std::shared_ptr<const classification::Classifier> classifier) {
  if (!classifier) {
    throw std::invalid_argument("ReplayController::setClassifier: classifier must not be null");
  }
  QMetaObject::invokeMethod(
      worker_, [w = worker_, classifier] { w->setClassifier(classifier); },
      Qt::QueuedConnection);
}

void ReplayController::setMatcher(std::shared_ptr<const anchoring::Matcher> matcher) {
  if (!matcher) {
    throw std::invalid_argument("ReplayController::setMatcher: matcher must not be null");
  }
  QMetaObject::invokeMethod(
      worker_, [w = worker_, matcher] { w->setMatcher(matcher); }, Qt::QueuedConnection);
}

void ReplayController::openLabelStore(const QString& path, const QString& annotator,
                                      const QString& session) {
  const pipeline::AnnotationSession::Params params{annotator.toStdString(), session.toStdString()};
  QMetaObject::invokeMethod(
      worker_, [w = worker_, path, params] { w->openLabelStore(path, params); },
      Qt::QueuedConnection);
}

void ReplayController::requestCandidates(std::size_t frame, const QString& percept_id, int count,
                                         double window_k_s) {
  QMetaObject::invokeMethod(
      worker_,
      [w = worker_, frame, percept_id, count, window_k_s] {
        w->requestCandidates(frame, percept_id, count, window_k_s);
      },
      Qt::QueuedConnection);
}

void ReplayController::annotate(std::size_t frame, const QString& percept_id,
                                const CandidateList& shown, const QString& chosen_anchor,
                                double k_s) {
  const std::optional<std::string> chosen =
      chosen_anchor.isEmpty() ? std::nullopt : std::optional(chosen_anchor.toStdString());
  QMetaObject::invokeMethod(
      worker_,
      [w = worker_, frame, percept_id, shown, chosen, k_s] {
        w->annotate(frame, percept_id, shown, chosen, k_s);
      },
      Qt::QueuedConnection);
}

void ReplayController::labelClass(const learning::ClassLabel& label) {
  QMetaObject::invokeMethod(
      worker_, [w = worker_, label] { w->labelClass(label); }, Qt::QueuedConnection);
}

void ReplayController::exportLabels(const QString& csv_path) {
  const std::string path = csv_path.toStdString();
  QMetaObject::invokeMethod(
      worker_,
      [w = worker_, path] {
        w->withLabelStore([path](learning::LabelStore& store) {
          store.exportCsv(path);
          return "exported " + std::to_string(store.decisionCount()) + " decisions to " + path;
        });
      },
      Qt::QueuedConnection);
}

void ReplayController::importLabels(const QString& csv_path) {
  const std::string path = csv_path.toStdString();
  QMetaObject::invokeMethod(
      worker_,
      [w = worker_, path] {
        w->withLabelStore([path](learning::LabelStore& store) {
          return "imported " + std::to_string(store.importCsv(path)) + " decisions from " + path;
        });
      },
      Qt::QueuedConnection);
}

void ReplayController::mergeLabels(const QString& other_store) {
  const std::string path = other_store.toStdString();
  QMetaObject::invokeMethod(
      worker_,
      [w = worker_, path] {
        w->withLabelStore([path](learning::LabelStore& store) {
          return "merged " + std::to_string(store.merge(learning::LabelStore::open(path))) +
                 " decisions from " + path;
        });
      },
      Qt::QueuedConnection);
}

void ReplayController::undoAnnotation() {
  QMetaObject::invokeMethod(
      worker_, [w = worker_] { w->undoAnnotation(); }, Qt::QueuedConnection);
}

void ReplayController::redoAnnotation() {
  QMetaObject::invokeMethod(
      worker_, [w = worker_] { w->redoAnnotation(); }, Qt::QueuedConnection);
}

void ReplayController::setStopAtUncertain(bool on, double margin) {
  QMetaObject::invokeMethod(
      worker_, [w = worker_, on, margin] { w->setStopAtUncertain(on, margin); },
      Qt::QueuedConnection);
}

void ReplayController::onWorkerPlayingChanged(bool playing) {
  if (playing_ != playing) {
    playing_ = playing;
    emit playingChanged(playing_);
  }
}

}  // namespace anchorlab::ui
