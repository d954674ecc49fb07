#include <QStringList>

#include <anchorlab/ui/pipeline_status.hpp>

namespace anchorlab::ui {

void PipelineStatus::frameArrived(long long now_ms) {
  arrivals_.push_back(now_ms);
  while (!arrivals_.empty() && arrivals_.front() < now_ms - kWindowMs) {
    arrivals_.pop_front();
  }
}

double PipelineStatus::framesPerSecond() const {
  if (arrivals_.size() < 2) {
    return 0.0;
  }
  const long long span_ms = arrivals_.back() - arrivals_.front();
  return span_ms > 0
             ? 1000.0 * static_cast<double>(arrivals_.size() - 1) / static_cast<double>(span_ms)
             : 0.0;
}

QString PipelineStatus::stageTimesText(const pipeline::Snapshot& snapshot) {
  if (snapshot.stage_ms.empty()) {
    return {};
  }
  QStringList parts;
  for (const auto& [stage, ms] : snapshot.stage_ms) {
    parts << QStringLiteral("%1 %2").arg(QString::fromStdString(stage)).arg(ms, 0, 'f', 1);
  }
  QString text = parts.join(QStringLiteral(" · ")) + QStringLiteral(" ms");
  if (snapshot.skipped_frames > 0) {
    // A live source behind the camera drops the older frames: say how many, so a low frame rate
    // is not mistaken for a slow camera.
    text += QStringLiteral(" · %1 skipped").arg(snapshot.skipped_frames);
  }
  return text;
}

}  // namespace anchorlab::ui
