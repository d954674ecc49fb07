#include <cstdio>

#include <anchorlab/common/error.hpp>
#include <anchorlab/pipeline/perceiving_source.hpp>

namespace anchorlab::pipeline {

PerceivingSource::PerceivingSource(std::unique_ptr<sensing::FrameSource> frames,
                                   std::shared_ptr<const perception::PerceptionPipeline> perception,
                                   WarningSink sink)
    : frames_(std::move(frames)),
      perception_(std::move(perception)),
      truth_ids_(frames_->truthIds()),
      sink_(std::move(sink)) {}

bool PerceivingSource::next(PerceptFrame& frame) {
  sensing::RgbdFrame rgbd;
  const bool more = frames_->next(rgbd);
  std::vector<std::string> warnings = frames_->warnings();
  if (more) {
    perception::PerceptionResult result;
    try {
      result = perception_->perceive(rgbd);
    } catch (const InputError& e) {
      char time[32];
      std::snprintf(time, sizeof time, "%.3f", rgbd.time_s);
      result.warnings.push_back(frames_->name() + ": frame at " + time + " s: " + e.what());
    }
    warnings.insert(warnings.end(), result.warnings.begin(), result.warnings.end());
    frame.time_s = rgbd.time_s;
    frame.percepts = result.percepts;
    frame.truth_holders = rgbd.truth.holders;
    last_frame_ = std::move(rgbd);
    last_result_ = std::move(result);
  }
  if (sink_) {
    for (const std::string& warning : warnings) {
      sink_(warning);
    }
  }
  return more;
}

}  // namespace anchorlab::pipeline
