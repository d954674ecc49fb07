#pragma once

#include <memory>
#include <string>

#include <anchorlab/config/stage_params.hpp>
#include <anchorlab/perception/perception_pipeline.hpp>
#include <anchorlab/pipeline/percept_source.hpp>
#include <anchorlab/sensing/frame_source.hpp>

namespace anchorlab::app {

/// The perception pipeline the configuration describes: PCL's organized segmentation, the
/// attribute extractor and the configured classifier (with its fallback). Warnings about the
/// classifier (a model that did not load) go to stderr, once.
std::shared_ptr<const perception::PerceptionPipeline> makePerception(
    const config::StageParams& params);

/// `frames` through `perception`, warnings (skipped files, rejected frames) to stderr.
std::unique_ptr<pipeline::PerceptSource> perceivingSource(
    std::unique_ptr<sensing::FrameSource> frames,
    std::shared_ptr<const perception::PerceptionPipeline> perception);

}  // namespace anchorlab::app
