#include <algorithm>

#include <anchorlab/common/error.hpp>
#include <anchorlab/config/segmentation_params_reader.hpp>
#include <anchorlab/config/stage_params.hpp>

namespace anchorlab::config {
namespace {

void readAnchoring(const Config& config, anchoring::AnchoringSystem::Params& params) {
  SectionReader reader(config, "anchoring");
  reader.read("history_length", params.world.history_length);
  reader.read("candidate_count", params.candidate_count);
  reader.section("motion");
  reader.finish();
  if (params.world.history_length < 1) {
    throw InputError(config.source() + ": anchoring.history_length: must be at least 1");
  }
  anchoring::MotionModel::Params& motion = params.motion;
  SectionReader motion_reader(config, "anchoring.motion");
  motion_reader.read("enabled", motion.enabled);
  motion_reader.read("velocity_window", motion.velocity_window_s);
  motion_reader.read("min_observations", motion.min_observations);
  motion_reader.read("min_span", motion.min_span_s);
  motion_reader.read("min_speed", motion.min_speed_m_s);
  motion_reader.read("max_speed", motion.max_speed_m_s);
  motion_reader.read("fade", motion.fade_s);
  motion_reader.read("merge_growth", motion.merge_growth);
  motion_reader.read("merge_margin", motion.merge_margin_m);
  motion_reader.finish();
  auto positive = [&config](double value, const char* key) {
    if (!(value > 0.0)) {
      throw InputError(config.source() + ": anchoring.motion." + key + ": must be > 0");
    }
  };
  positive(motion.velocity_window_s, "velocity_window");
  positive(motion.max_speed_m_s, "max_speed");
  positive(motion.fade_s, "fade");
  positive(motion.merge_growth, "merge_growth");
  if (motion.min_span_s < 0.0 || motion.min_speed_m_s < 0.0 || motion.merge_margin_m < 0.0) {
    throw InputError(config.source() +
                     ": anchoring.motion: min_span, min_speed and merge_margin must be ≥ 0");
  }
}

void readRule(const Config& config, anchoring::RuleMatcher::Params& params) {
  SectionReader reader(config, "matching.rule");
  std::vector<double> weights;
  reader.readNamedNumbers("weights", {"class", "color", "position", "size", "time"}, weights);
  std::copy(weights.begin(), weights.end(), params.weights.begin());
  reader.read("threshold", params.threshold);
  reader.read("use_time", params.use_time);
  reader.finish();
}

void readMatching(const Config& config, StageParams& params) {
  readRule(config, params.rule_matcher);
  SectionReader matching(config, "matching");
  matching.read("model", params.matcher_choice);
  matching.section("rule");
  matching.finish();
}

void readTraining(const Config& config, learning::TrainingParams& params) {
  SectionReader reader(config, "training");
  reader.read("svm_nu", params.svm_nu);
  reader.read("svm_kernel", params.svm_kernel);
  reader.read("mlp_hidden_layers", params.mlp_hidden_layers);
  reader.read("mlp_max_iterations", params.mlp_max_iterations);
  reader.read("mlp_learning_rate", params.mlp_learning_rate);
  reader.read("mlp_momentum", params.mlp_momentum);
  reader.read("knn_k", params.knn_k);
  reader.finish();
}

void readClassifier(const Config& config, classification::ClassifierChoice& choice) {
  SectionReader dnn(config, "perception.classifier.dnn");
  dnn.read("config", choice.dnn.config_path);
  dnn.read("input_width", choice.dnn.input_width);
  dnn.read("input_height", choice.dnn.input_height);
  std::vector<double> mean;
  dnn.readNamedNumbers("mean", {"b", "g", "r"}, mean);
  choice.dnn.mean_bgr = cv::Scalar(mean[0], mean[1], mean[2]);
  dnn.read("scale", choice.dnn.scale);
  dnn.read("swap_rb", choice.dnn.swap_rb);
  dnn.read("softmax", choice.dnn.softmax);
  dnn.finish();
  SectionReader reader(config, "perception.classifier");
  reader.read("model", choice.model);
  reader.read("fallback", choice.fallback);
  std::string known;
  reader.read("known_labels", known);
  reader.section("dnn");
  reader.finish();
  classification::checkClassifierModel(choice.model,
                                       config.source() + ": perception.classifier.model");
  choice.known_labels.clear();
  for (std::size_t begin = 0; begin <= known.size();) {
    const std::size_t end = std::min(known.find(',', begin), known.size());
    const std::string label = known.substr(begin, end - begin);
    const auto first = label.find_first_not_of(' ');
    if (first != std::string::npos) {
      choice.known_labels.push_back(label.substr(first, label.find_last_not_of(' ') - first + 1));
    }
    begin = end + 1;
  }
  const auto& d = choice.dnn;
  if (d.input_width < 1 || d.input_height < 1 ||
      (d.softmax != "auto" && d.softmax != "always" && d.softmax != "never")) {
    throw InputError(config.source() +
                     ": perception.classifier.dnn: input size must be ≥ 1 and softmax one of "
                     "auto, always, never");
  }
}

void readOracle(const Config& config, sim::OracleSegmenter::Params& params) {
  SectionReader attributes(config, "perception.attributes");
  attributes.read("min_points", params.attributes.min_points);
  attributes.read("box_quantile", params.attributes.box_quantile);
  attributes.finish();
  SectionReader perception(config, "perception");
  perception.section("attributes");
  perception.section("classifier");
  perception.section("segmentation");
  perception.finish();
  SectionReader oracle(config, "simulation.oracle");
  oracle.read("min_visible_fraction", params.min_visible_fraction);
  oracle.read("min_pixels", params.min_pixels);
  oracle.read("class_confusion_rate", params.class_confusion_rate);
  oracle.read("confidence_mean", params.confidence_mean);
  oracle.read("confidence_sigma", params.confidence_sigma);
  oracle.finish();
  SectionReader simulation(config, "simulation");
  simulation.section("oracle");
  simulation.finish();
}

void readReasoning(const Config& config, StageParams& params) {
  SectionReader reader(config, "reasoning");
  reader.read("enabled", params.reasoning.enabled);
  reader.read("model", params.reasoning.model);
  reader.read("particles", params.reasoning.particles);
  reader.read("threads", params.reasoning.threads);
  reader.read("seed", params.reasoning.seed);
  reader.read("resample_below", params.reasoning.resample_below);
  reader.read("max_hidden", params.reasoning.max_hidden);
  reader.read("max_distinct", params.reasoning.max_distinct);
  std::string similarity = "particles";
  reader.read("position_similarity", similarity);
  std::string tracked_time = "observation";
  reader.read("tracked_time", tracked_time);
  reader.finish();
  if (tracked_time != "observation" && tracked_time != "belief") {
    throw InputError(config.source() +
                     ": reasoning.tracked_time: expected observation or belief, got '" +
                     tracked_time + "'");
  }
  params.anchoring.tracked_time_from_belief = tracked_time == "belief";
  if (similarity != "particles" && similarity != "mean") {
    throw InputError(config.source() +
                     ": reasoning.position_similarity: expected particles or mean, got '" +
                     similarity + "'");
  }
  params.anchoring.position_from_particles = similarity == "particles";
  if (params.reasoning.particles < 1) {
    throw InputError(config.source() + ": reasoning.particles: must be at least 1");
  }
  if (!(params.reasoning.resample_below >= 0.0 && params.reasoning.resample_below <= 1.0)) {
    throw InputError(config.source() + ": reasoning.resample_below: must be in [0, 1]");
  }
}

}  // namespace

StageParams readStageParams(const Config& config) {
  StageParams params;
  readAnchoring(config, params.anchoring);
  readMatching(config, params);
  readTraining(config, params.training);
  readOracle(config, params.oracle);
  readSegmentationParams(config, params.segmentation);
  readClassifier(config, params.classifier);
  readReasoning(config, params);
  SectionReader replay(config, "replay");
  replay.read("speed", params.replay.speed);
  replay.finish();
  try {
    // The stages check their own ranges; report them against the configuration.
    anchoring::RuleMatcher check(params.rule_matcher);
  } catch (const std::invalid_argument& e) {
    throw InputError(config.source() + ": matching.rule: " + e.what());
  }
  try {
    sim::OracleSegmenter check(params.oracle);
  } catch (const std::invalid_argument& e) {
    throw InputError(config.source() + ": simulation.oracle / perception.attributes: " + e.what());
  }
  return params;
}

}  // namespace anchorlab::config
