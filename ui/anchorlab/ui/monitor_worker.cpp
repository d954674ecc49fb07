#include <exception>
#include <utility>

#include <anchorlab/ui/monitor_worker.hpp>

namespace anchorlab::ui {

MonitorWorker::MonitorWorker(std::unique_ptr<pipeline::RemoteAnchoring> remote)
    : remote_(std::move(remote)) {
  // 15–30 snapshots a second come in; polling at 50 Hz shows each within a frame.
  poll_timer_.setInterval(20);
  connect(&poll_timer_, &QTimer::timeout, this, &MonitorWorker::poll);
  // Started on the worker thread, from the first request that arrives there.
  QMetaObject::invokeMethod(
      this, [this] { poll_timer_.start(); }, Qt::QueuedConnection);
}

MonitorWorker::~MonitorWorker() = default;

void MonitorWorker::poll() {
  const QString status = QString::fromStdString(remote_->status());
  if (status != status_) {
    status_ = status;
    emit statusChanged(status_);
  }
  for (const std::string& warning : remote_->takeWarnings()) {
    emit annotationFailed(QString::fromStdString(warning));
  }
  for (SnapshotPtr& snapshot : remote_->takeSnapshots()) {
    newest_ = snapshot;
    const QString uncertain = playing_ ? uncertainPercept(snapshot->events) : QString();
    const std::size_t frame = snapshot->frame;
    emit snapshotMade(generation_, std::move(snapshot));
    if (!uncertain.isEmpty()) {
      pause();
      emit stoppedAtUncertain(generation_, frame, uncertain);
    }
  }
}

std::optional<pipeline::AnnotationReply> MonitorWorker::ask(pipeline::AnnotationRequest request,
                                                            double timeout_s) {
  try {
    pipeline::AnnotationReply reply = remote_->ask(std::move(request), timeout_s);
    if (!reply.ok) {
      emit annotationFailed(QString::fromStdString(reply.error));
      return std::nullopt;
    }
    return reply;
  } catch (const std::exception& e) {
    emit annotationFailed(QString::fromUtf8(e.what()));
    return std::nullopt;
  }
}

void MonitorWorker::play() {
  pipeline::AnnotationRequest request;
  request.op = "resume";
  if (ask(request, kFreezeTimeoutS) && !playing_) {
    playing_ = true;
    emit playingChanged(true);
  }
}

void MonitorWorker::pause() {
  pipeline::AnnotationRequest request;
  request.op = "freeze";
  if (ask(request, kFreezeTimeoutS) && playing_) {
    playing_ = false;
    emit playingChanged(false);
  }
}

void MonitorWorker::step() {
  // A live system has no next frame to ask for: the camera decides.
}

void MonitorWorker::restart(quint64 generation) {
  // The controller drops reports of older generations; ours go on under the new one.
  generation_ = generation;
  emit annotationFailed(tr("Monitor mode: the remote node's run cannot be restarted from here"));
}

void MonitorWorker::replaceSource(
    std::shared_ptr<std::unique_ptr<pipeline::PerceptSource>> /*source*/, quint64 generation) {
  generation_ = generation;
  emit annotationFailed(tr("Monitor mode shows %1; start anchorlab without --monitor to open "
                           "files")
                            .arg(QString::fromStdString(remote_->name())));
}

void MonitorWorker::setReasonerFactory(ReasonerFactory /*factory*/) {
  // The reasoner runs in the remote node.
}

void MonitorWorker::setQuery(const QString& goal) {
  if (!goal.trimmed().isEmpty()) {
    emit queryAnswered(goal, {},
                       tr("monitor mode: the reasoner runs in the node; ask it there "
                          "(anchorlab run --query)"));
  }
}

void MonitorWorker::setSpeed(double /*speed*/) {
  // Live: the camera sets the pace.
}

void MonitorWorker::setMatcher(std::shared_ptr<const anchoring::Matcher> /*matcher*/) {
  emit annotationFailed(
      tr("Monitor mode: the matcher is the node's; start anchorlab ros with --matcher FILE"));
}

void MonitorWorker::setClassifier(
    std::shared_ptr<const classification::Classifier> /*classifier*/) {
  emit annotationFailed(tr("Monitor mode: the classifier is the node's; start anchorlab ros "
                           "with --classifier feature:FILE"));
}

void MonitorWorker::openLabelStore(const QString& path,
                                   const pipeline::AnnotationSession::Params& params) {
  try {
    store_ = learning::LabelStore::open(path.toStdString());
  } catch (const std::exception& e) {
    emit annotationFailed(QString::fromUtf8(e.what()));
    return;
  }
  params_ = params;
  decision_ids_.clear();
  class_labels_.clear();
  undone_class_labels_.clear();
  newest_is_class_.clear();
  undone_is_class_.clear();
  emit labelStoreOpened(path);
}

bool MonitorWorker::hasStore() {
  if (!store_) {
    emit annotationFailed(tr("Open a label store first (Annotate ▸ Label store…)"));
  }
  return store_.has_value();
}

void MonitorWorker::requestCandidates(std::size_t frame, const QString& percept_id, int count,
                                      double window_k_s) {
  if (!hasStore()) {
    return;
  }
  pipeline::AnnotationRequest request;
  request.op = "candidates";
  request.frame = frame;
  request.percept = percept_id.toStdString();
  request.count = static_cast<std::size_t>(std::max(1, count));
  if (window_k_s >= 0.0) {
    request.window_k_s = window_k_s;
  }
  if (const std::optional<pipeline::AnnotationReply> reply = ask(request)) {
    emit candidatesReady(percept_id, reply->candidates);
  }
}

SnapshotPtr MonitorWorker::withViewOf(const SnapshotPtr& redecided) const {
  auto snapshot = std::make_shared<pipeline::Snapshot>(*redecided);
  if (newest_ && newest_->frame == snapshot->frame) {
    // The images are the frame's own; beliefs are kept by a re-decision, so are the particles.
    snapshot->view = newest_->view;
    for (pipeline::AnchorSummary& anchor : snapshot->anchors) {
      for (const pipeline::AnchorSummary& before : newest_->anchors) {
        if (before.id == anchor.id && before.belief && anchor.belief) {
          anchor.belief->particles = before.belief->particles;
        }
      }
    }
  }
  return snapshot;
}

void MonitorWorker::mirror(const pipeline::AnnotationReply& reply) {
  try {
    if (reply.changed && reply.op == "undo") {
      // The node undid its newest decision: so do we, in the same order.
      if (!decision_ids_.empty()) {
        if (decision_ids_.back() != 0) {
          store_->removeDecision(decision_ids_.back());
        }
        decision_ids_.pop_back();
      }
    } else if (reply.changed && reply.labels) {
      // decide or redo: the labels are stored here, under this window's annotator.
      learning::Decision labels = *reply.labels;
      labels.annotator = params_.annotator;
      labels.session = params_.session;
      // No anchor to compare with is an acquire without labels, as in AnnotationSession.
      decision_ids_.push_back(labels.candidates.empty() ? 0 : store_->addDecision(labels));
    }
    if (reply.changed && reply.op == "undo") {
      if (!newest_is_class_.empty()) {
        newest_is_class_.pop_back();
      }
      undone_is_class_.push_back(false);
    } else if (reply.changed) {
      newest_is_class_.push_back(false);
      if (reply.op == "redo" && !undone_is_class_.empty()) {
        undone_is_class_.pop_back();
      } else if (reply.op != "redo") {
        undone_is_class_.clear();
        undone_class_labels_.clear();
      }
    }
    if (reply.snapshot) {
      emit frameAnnotated(generation_, withViewOf(reply.snapshot));
    }
  } catch (const std::exception& e) {
    emit annotationFailed(QString::fromUtf8(e.what()));
  }
  counts_ = reply.counts;
  node_can_undo_ = reply.can_undo;
  node_can_redo_ = reply.can_redo;
  reportCounts();
}

void MonitorWorker::reportCounts() {
  AnnotationCounts counts = counts_;
  counts.class_labels = class_labels_.size();
  emit annotationCountsChanged(counts, node_can_undo_ || !class_labels_.empty(),
                               node_can_redo_ || !undone_class_labels_.empty());
}

void MonitorWorker::labelClass(const learning::ClassLabel& label) {
  if (!hasStore()) {
    return;
  }
  try {
    learning::ClassLabel stored = label;
    stored.annotator = params_.annotator;
    stored.session = params_.session;
    stored.id = store_->addClassLabel(stored);
    class_labels_.push_back(std::move(stored));
    newest_is_class_.push_back(true);
    undone_class_labels_.clear();
    undone_is_class_.clear();
    emit classLabelled(QString::fromStdString(label.percept_id),
                       QString::fromStdString(label.label));
  } catch (const std::exception& e) {
    emit annotationFailed(QString::fromUtf8(e.what()));
  }
  reportCounts();
}

void MonitorWorker::annotate(std::size_t frame, const QString& percept_id,
                             const CandidateList& shown, const std::optional<std::string>& chosen,
                             double k_s) {
  if (!hasStore()) {
    return;
  }
  pipeline::AnnotationRequest request;
  request.op = "decide";
  request.frame = frame;
  request.percept = percept_id.toStdString();
  request.shown = shown;
  request.chosen = chosen;
  request.k_s = k_s;
  if (const std::optional<pipeline::AnnotationReply> reply = ask(request)) {
    mirror(*reply);
    if (reply->changed && !reply->snapshot) {
      emit pastFrameLabelled(frame, percept_id, {});
    }
  }
}

void MonitorWorker::changeOnNode(const char* op) {
  if (!store_) {
    return;
  }
  pipeline::AnnotationRequest request;
  request.op = op;
  if (const std::optional<pipeline::AnnotationReply> reply = ask(request)) {
    mirror(*reply);
  }
}

void MonitorWorker::undoAnnotation() {
  if (!store_ || newest_is_class_.empty() || !newest_is_class_.back()) {
    changeOnNode("undo");
    return;
  }
  try {
    store_->removeClassLabel(class_labels_.back().id);
    undone_class_labels_.push_back(std::move(class_labels_.back()));
    class_labels_.pop_back();
    newest_is_class_.pop_back();
    undone_is_class_.push_back(true);
  } catch (const std::exception& e) {
    emit annotationFailed(QString::fromUtf8(e.what()));
  }
  reportCounts();
}

void MonitorWorker::redoAnnotation() {
  if (!store_ || undone_is_class_.empty() || !undone_is_class_.back()) {
    changeOnNode("redo");
    return;
  }
  try {
    learning::ClassLabel label = std::move(undone_class_labels_.back());
    undone_class_labels_.pop_back();
    undone_is_class_.pop_back();
    label.id = store_->addClassLabel(label);
    class_labels_.push_back(std::move(label));
    newest_is_class_.push_back(true);
  } catch (const std::exception& e) {
    emit annotationFailed(QString::fromUtf8(e.what()));
  }
  reportCounts();
}

learning::LabelStore* MonitorWorker::labelStore() {
  return store_ ? &*store_ : nullptr;
}

}  // namespace anchorlab::ui
