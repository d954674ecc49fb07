#include <gtest/gtest.h>

#include <anchorlab/common/error.hpp>
#include <anchorlab/config/stage_params.hpp>

namespace anchorlab::config {
namespace {

std::string errorOf(const std::string& yaml) {
  try {
    readStageParams(Config::withOverrideText(yaml, "user.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, ShippedDefaultsEqualTheCompiledDefaults) {
  // resources/config/anchorlab.yaml documents the defaults; the Params structs hold them too.
  // The two must not drift apart.
  const StageParams loaded = readStageParams(Config::defaults());
  const StageParams compiled;
  EXPECT_EQ(loaded.anchoring.world.history_length, compiled.anchoring.world.history_length);
  EXPECT_EQ(loaded.anchoring.candidate_count, compiled.anchoring.candidate_count);
  EXPECT_EQ(loaded.matcher_choice, compiled.matcher_choice);
  EXPECT_EQ(loaded.rule_matcher.weights, compiled.rule_matcher.weights);
  EXPECT_EQ(loaded.rule_matcher.threshold, compiled.rule_matcher.threshold);
  EXPECT_EQ(loaded.rule_matcher.use_time, compiled.rule_matcher.use_time);
  EXPECT_EQ(loaded.training.svm_nu, compiled.training.svm_nu);
  EXPECT_EQ(loaded.training.svm_kernel, compiled.training.svm_kernel);
  EXPECT_EQ(loaded.training.mlp_hidden_layers, compiled.training.mlp_hidden_layers);
  EXPECT_EQ(loaded.training.mlp_max_iterations, compiled.training.mlp_max_iterations);
  EXPECT_EQ(loaded.training.knn_k, compiled.training.knn_k);
  EXPECT_EQ(loaded.replay.speed, compiled.replay.speed);
  EXPECT_EQ(loaded.oracle.min_visible_fraction, compiled.oracle.min_visible_fraction);
  EXPECT_EQ(loaded.oracle.min_pixels, compiled.oracle.min_pixels);
  EXPECT_EQ(loaded.oracle.class_confusion_rate, compiled.oracle.class_confusion_rate);
  EXPECT_EQ(loaded.oracle.confidence_mean, compiled.oracle.confidence_mean);
  EXPECT_EQ(loaded.oracle.confidence_sigma, compiled.oracle.confidence_sigma);
  EXPECT_EQ(loaded.oracle.attributes.min_points, compiled.oracle.attributes.min_points);
  EXPECT_EQ(loaded.oracle.attributes.box_quantile, compiled.oracle.attributes.box_quantile);
  const perception::SupportParams& support = loaded.segmentation.support;
  const perception::SupportParams compiled_support;
  EXPECT_EQ(support.mode, compiled_support.mode);
  EXPECT_EQ(support.max_tilt_deg, compiled_support.max_tilt_deg);
  EXPECT_EQ(support.max_camera_pitch_deg, compiled_support.max_camera_pitch_deg);
  EXPECT_EQ(support.min_area_m2, compiled_support.min_area_m2);
  EXPECT_EQ(support.max_distance_m, compiled_support.max_distance_m);
  EXPECT_EQ(support.min_height_m, compiled_support.min_height_m);
  EXPECT_EQ(support.max_height_m, compiled_support.max_height_m);
  EXPECT_EQ(support.hull_margin_m, compiled_support.hull_margin_m);
  EXPECT_EQ(support.reestimate_s, compiled_support.reestimate_s);
  EXPECT_EQ(support.moved_angle_deg, compiled_support.moved_angle_deg);
  EXPECT_EQ(support.moved_offset_m, compiled_support.moved_offset_m);
  EXPECT_EQ(support.moved_confirmations, compiled_support.moved_confirmations);
  EXPECT_EQ(support.decimation, compiled_support.decimation);
  EXPECT_EQ(support.angular_threshold_deg, compiled_support.angular_threshold_deg);
}

TEST(Config, TheWorkspaceSearchIsConfiguredAndItsMistakesNamed) {
  const StageParams params = readStageParams(Config::withOverrideText(
      "perception:\n  segmentation:\n    support: {mode: always, max_distance_m: 2.5}\n",
      "user.yaml"));
  EXPECT_EQ(params.segmentation.support.mode, "always");
  EXPECT_DOUBLE_EQ(params.segmentation.support.max_distance_m, 2.5);
  EXPECT_EQ(errorOf("perception:\n  segmentation:\n    support: {mode: sometimes}\n"),
            "user.yaml: perception.segmentation.support.mode: \"sometimes\" is not auto, always "
            "or never");
  EXPECT_EQ(errorOf("perception:\n  segmentation:\n    support: {max_distance_m: 0}\n"),
            "user.yaml: perception.segmentation.support.max_distance_m: must be > 0");
  EXPECT_NE(errorOf("perception:\n  segmentation:\n    support: {min_height_m: 0.7}\n")
                .find("min_height_m: must be below max_height_m"),
            std::string::npos);
  EXPECT_EQ(errorOf("perception:\n  segmentation:\n    support: {reach: 2}\n"),
            "user.yaml: unknown key 'perception.segmentation.support.reach'");
}

TEST(Config, UserFileOverridesSomeKeys) {
  const StageParams params = readStageParams(
      Config::withOverrideText("matching:\n  rule:\n    threshold: 0.7\n    weights: {time: 0.0}\n"
                               "training:\n  mlp_hidden_layers: [8]\n",
                               "user.yaml"));
  EXPECT_DOUBLE_EQ(params.rule_matcher.threshold, 0.7);
  EXPECT_DOUBLE_EQ(params.rule_matcher.weights[4], 0.0);
  EXPECT_DOUBLE_EQ(params.rule_matcher.weights[0], 2.0);  // untouched default
  EXPECT_EQ(params.training.mlp_hidden_layers, std::vector<int>{8});
  EXPECT_EQ(params.anchoring.world.history_length, 30u);
}

TEST(Config, UnknownKeyIsNamed) {
  EXPECT_EQ(errorOf("matching:\n  rule:\n    treshold: 0.7\n"),
            "user.yaml: unknown key 'matching.rule.treshold'");
  EXPECT_EQ(errorOf("reasoning:\n  x: 1\n"), "user.yaml: unknown key 'reasoning.x'");
  EXPECT_EQ(errorOf("reasonin:\n  x: 1\n"), "user.yaml: unknown key 'reasonin'");
  EXPECT_EQ(errorOf("simulation:\n  oracle:\n    min_pixel: 3\n"),
            "user.yaml: unknown key 'simulation.oracle.min_pixel'");
  EXPECT_EQ(errorOf("matching:\n  rule:\n    weights: {colour: 1}\n"),
            "user.yaml: unknown key 'matching.rule.weights.colour'");
}

TEST(Config, AKeyThatIsNotANameIsAClearError) {
  // A complex YAML key (found by fuzzing) escaped as yaml-cpp's exception.
  const std::string message = errorOf("anchoring:\n  ? [a, b]\n  : 1\n");
  EXPECT_EQ(message.rfind("user.yaml:2: invalid YAML: ", 0), 0u) << message;
}

TEST(Config, WrongTypeIsNamed) {
  EXPECT_EQ(errorOf("anchoring:\n  history_length: many\n"),
            "user.yaml: anchoring.history_length: expected a number, got 'many'");
  EXPECT_EQ(errorOf("matching:\n  rule:\n    use_time: 3\n"),
            "user.yaml: matching.rule.use_time: expected true or false, got '3'");
  EXPECT_EQ(errorOf("training:\n  mlp_hidden_layers: 10\n"),
            "user.yaml: training.mlp_hidden_layers: expected a list, got a value");
  EXPECT_EQ(errorOf("anchoring:\n  history_length: 2.5\n"),
            "user.yaml: anchoring.history_length: expected a whole number ≥ 0");
  EXPECT_EQ(errorOf("anchoring: 3\n"), "user.yaml: anchoring: expected a map, got a value");
}

TEST(Config, OutOfRangeAndMalformed) {
  EXPECT_NE(errorOf("matching:\n  rule:\n    threshold: 2.0\n").find("matching.rule"),
            std::string::npos);
  EXPECT_NE(errorOf("anchoring: [1, 2\n").find("user.yaml:"), std::string::npos);
  EXPECT_THROW(Config::withOverrides("/nonexistent/anchorlab.yaml"), InputError);
  EXPECT_EQ(errorOf(""), "");  // an empty file changes nothing
}

TEST(Config, DumpRoundTrips) {
  const Config config = Config::withOverrideText("replay: {speed: 2.0}", "user.yaml");
  const StageParams params = readStageParams(Config::withOverrideText(config.dump(), "dump"));
  EXPECT_DOUBLE_EQ(params.replay.speed, 2.0);
}

}  // namespace
}  // namespace anchorlab::config
