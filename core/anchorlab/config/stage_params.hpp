#pragma once

#include <anchorlab/anchoring/anchoring_system.hpp>
#include <anchorlab/anchoring/rule_matcher.hpp>
#include <anchorlab/classification/classifier_choice.hpp>
#include <anchorlab/config/config.hpp>
#include <anchorlab/learning/matcher_trainer.hpp>
#include <anchorlab/perception/segmentation_params.hpp>
#include <anchorlab/sim/oracle_segmenter.hpp>

namespace anchorlab::config {

/// Parameters of the GUI's replay.
struct ReplayParams {
  /// Playback speed relative to stream time (1 = real time).
  double speed = 1.0;
};

/// The reasoner coupled to the anchors (pipeline/ddc_reasoner), as the configuration sets it.
struct ReasoningParams {
  bool enabled = true;
  /// "default" or a DDC model path.
  std::string model = "default";
  std::size_t particles = 300;
  /// Threads that step the particles; 0: one per core. The beliefs do not depend on it.
  std::size_t threads = 0;
  std::size_t seed = 1;
  double resample_below = 0.5;
  /// Anchors the filter keeps hidden at once (DdcReasoner::Params::max_hidden).
  std::size_t max_hidden = 4;
  /// Distinct particles the filter keeps (DdcFilter::Params::max_distinct); 0: no bound.
  std::size_t max_distinct = 32;
};

/// Every stage's parameters, as one YAML file sets them (keys in resources/config/anchorlab.yaml).
struct StageParams {
  anchoring::AnchoringSystem::Params anchoring;
  /// matching.model: "default", "rule" or a model path (pipeline::chooseMatcher).
  std::string matcher_choice = "default";
  anchoring::RuleMatcher::Params rule_matcher;
  learning::TrainingParams training;
  /// The oracle segmentation, with the attribute extractor's parameters inside.
  sim::OracleSegmenter::Params oracle;
  /// perception.segmentation: the organized PCL segmentation.
  perception::SegmentationParams segmentation;
  /// perception.classifier: which classifier perception runs, and its fallback.
  classification::ClassifierChoice classifier;
  ReplayParams replay;
  ReasoningParams reasoning;
};

/// Reads every stage's parameters. Throws InputError naming the key for a wrong type, an
/// out-of-range value or a key no stage knows.
StageParams readStageParams(const Config& config);

}  // namespace anchorlab::config
