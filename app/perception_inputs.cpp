#include "perception_inputs.hpp"

#include <cstdio>

#include <anchorlab/classification/classifier_choice.hpp>
#include <anchorlab/cloud/organized_plane_finder.hpp>
#include <anchorlab/cloud/organized_segmenter.hpp>
#include <anchorlab/pipeline/perceiving_source.hpp>

namespace anchorlab::app {
namespace {

void printWarning(const std::string& warning) {
  std::fprintf(stderr, "anchorlab: warning: %s\n", warning.c_str());
}

}  // namespace

std::shared_ptr<const perception::PerceptionPipeline> makePerception(
    const config::StageParams& params) {
  // The sink prints the setup's warnings (a model that did not load) and the fallback's.
  classification::ClassifierSetup classifier =
      classification::setupClassifier(params.classifier, printWarning);
  perception::WorkspaceFinding workspace;
  workspace.finder = std::make_shared<const cloud::OrganizedPlaneFinder>(params.segmentation);
  workspace.params = params.segmentation.support;
  workspace.box_frame = params.segmentation.workspace.frame;
  return std::make_shared<const perception::PerceptionPipeline>(
      std::make_shared<const cloud::OrganizedSegmenter>(params.segmentation),
      params.oracle.attributes, std::move(classifier.classifier), std::move(workspace));
}

std::unique_ptr<pipeline::PerceptSource> perceivingSource(
    std::unique_ptr<sensing::FrameSource> frames,
    std::shared_ptr<const perception::PerceptionPipeline> perception) {
  return std::make_unique<pipeline::PerceivingSource>(std::move(frames), std::move(perception),
                                                      printWarning);
}

}  // namespace anchorlab::app
