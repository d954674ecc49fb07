#include <cmath>
#include <exception>

#include <anchorlab/ui/worker_base.hpp>

namespace anchorlab::ui {

void WorkerBase::setStopAtUncertain(bool on, double margin) {
  stop_at_uncertain_ = on;
  uncertain_margin_ = margin;
}

void WorkerBase::withLabelStore(const std::function<std::string(learning::LabelStore&)>& task) {
  learning::LabelStore* store = labelStore();
  if (store == nullptr) {
    emit labelStoreMessage(tr("Open a label store first (Annotate ▸ Label store…)"), true);
    return;
  }
  try {
    emit labelStoreMessage(QString::fromStdString(task(*store)), false);
  } catch (const std::exception& e) {
    emit labelStoreMessage(QString::fromUtf8(e.what()), true);
  }
}

QString WorkerBase::uncertainPercept(const std::vector<anchoring::AnchoringEvent>& events) const {
  QString closest;
  if (!stop_at_uncertain_) {
    return closest;
  }
  double closest_margin = uncertain_margin_;
  for (const anchoring::AnchoringEvent& event : events) {
    // Each acquire / re-acquire carries its pair: the chosen one, or the best one rejected.
    if (event.pair && std::abs(event.pair->score) < closest_margin) {
      closest_margin = std::abs(event.pair->score);
      closest = QString::fromStdString(event.percept_id);
    }
  }
  return closest;
}

}  // namespace anchorlab::ui
