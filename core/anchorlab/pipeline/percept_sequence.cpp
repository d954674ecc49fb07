#include <cmath>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include <anchorlab/anchoring/color_grounding.hpp>
#include <anchorlab/common/error.hpp>
#include <anchorlab/pipeline/percept_sequence.hpp>

namespace anchorlab::pipeline {
namespace {

using nlohmann::json;

// A problem with one field of one line; `field` is a JSON path like "percepts[2].size".
struct FieldError {
  std::string field;
  std::string problem;
};

[[noreturn]] void fail(std::string field, std::string problem) {
  throw FieldError{std::move(field), std::move(problem)};
}

double number(const json& value, const std::string& field) {
  if (!value.is_number()) {
    fail(field, "expected a number");
  }
  const double result = value.get<double>();
  if (!std::isfinite(result)) {
    fail(field, "expected a finite number");
  }
  return result;
}

std::vector<double> numbers(const json& value, const std::string& field, std::size_t count) {
  if (!value.is_array() || value.size() != count) {
    fail(field, "expected a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> result;
  for (std::size_t i = 0; i < count; ++i) {
    result.push_back(number(value[i], field + "[" + std::to_string(i) + "]"));
  }
  return result;
}

std::string text(const json& value, const std::string& field) {
  if (!value.is_string() || value.get<std::string>().empty()) {
    fail(field, "expected a non-empty string");
  }
  return value.get<std::string>();
}

Eigen::Vector3d vector3(const json& value, const std::string& field) {
  const std::vector<double> v = numbers(value, field, 3);
  return {v[0], v[1], v[2]};
}

anchoring::ColorHistogram histogram(const json& percept, const std::string& field) {
  const bool has_histogram = percept.contains("color_histogram");
  const bool has_hsv = percept.contains("color_hsv");
  if (has_histogram == has_hsv) {
    fail(field, "give exactly one of color_histogram and color_hsv");
  }
  if (has_histogram) {
    const std::vector<double> bins = numbers(
        percept.at("color_histogram"), field + ".color_histogram", anchoring::HsvBins::kCount);
    anchoring::ColorHistogram result(bins.begin(), bins.end());
    try {
      anchoring::normalizeHistogram(result);
    } catch (const std::invalid_argument& e) {
      fail(field + ".color_histogram", e.what());
    }
    return result;
  }
  const std::vector<double> hsv = numbers(percept.at("color_hsv"), field + ".color_hsv", 3);
  if (hsv[1] < 0 || hsv[1] > 1 || hsv[2] < 0 || hsv[2] > 1) {
    fail(field + ".color_hsv", "saturation and value must be in [0, 1]");
  }
  std::vector<double> spread{8.0, 0.05, 0.05};
  if (percept.contains("color_spread")) {
    spread = numbers(percept.at("color_spread"), field + ".color_spread", 3);
    if (spread[0] < 0 || spread[1] < 0 || spread[2] < 0) {
      fail(field + ".color_spread", "must not be negative");
    }
  }
  return anchoring::histogramFromColor({hsv[0], hsv[1], hsv[2]}, {spread[0], spread[1], spread[2]});
}

const std::set<std::string> kPerceptFields = {
    "id",           "position",   "size",  "color_histogram",  "color_hsv",
    "color_spread", "color_word", "class", "class_confidence", "class_distribution",
    "truth_id"};

anchoring::Percept parsePercept(const json& value, const std::string& field, double time_s) {
  if (!value.is_object()) {
    fail(field, "expected an object");
  }
  for (const auto& item : value.items()) {
    if (!kPerceptFields.count(item.key())) {
      fail(field + "." + item.key(), "unknown field");
    }
  }
  for (const char* required : {"id", "position", "size", "class"}) {
    if (!value.contains(required)) {
      fail(field + "." + required, "missing");
    }
  }
  anchoring::Percept percept;
  percept.id = text(value.at("id"), field + ".id");
  percept.time_s = time_s;
  percept.position_m = vector3(value.at("position"), field + ".position");
  percept.size_m = vector3(value.at("size"), field + ".size");
  if ((percept.size_m.array() < 0.0).any()) {
    fail(field + ".size", "extents must be ≥ 0");
  }
  percept.color_histogram = histogram(value, field);
  percept.color_word = value.contains("color_word")
                           ? text(value.at("color_word"), field + ".color_word")
                           : anchoring::colorWord(percept.color_histogram);
  percept.class_label = text(value.at("class"), field + ".class");
  if (value.contains("class_confidence")) {
    percept.class_confidence = number(value.at("class_confidence"), field + ".class_confidence");
    if (percept.class_confidence < 0.0 || percept.class_confidence > 1.0) {
      fail(field + ".class_confidence", "must be in [0, 1]");
    }
  }
  if (value.contains("class_distribution")) {
    const json& distribution = value.at("class_distribution");
    if (!distribution.is_object()) {
      fail(field + ".class_distribution", "expected an object of label: probability");
    }
    for (const auto& item : distribution.items()) {
      const double p = number(item.value(), field + ".class_distribution." + item.key());
      if (p < 0.0 || p > 1.0) {
        fail(field + ".class_distribution." + item.key(), "must be in [0, 1]");
      }
      percept.class_distribution[item.key()] = p;
    }
  } else {
    percept.class_distribution[percept.class_label] = percept.class_confidence;
  }
  if (value.contains("truth_id")) {
    percept.truth_id = text(value.at("truth_id"), field + ".truth_id");
  }
  return percept;
}

PerceptFrame parseFrame(const json& line, double previous_time_s, bool first) {
  if (!line.is_object()) {
    fail("(line)", "expected a JSON object");
  }
  for (const auto& item : line.items()) {
    if (item.key() != "time" && item.key() != "percepts") {
      fail(item.key(), "unknown field");
    }
  }
  if (!line.contains("time")) {
    fail("time", "missing");
  }
  if (!line.contains("percepts")) {
    fail("percepts", "missing");
  }
  PerceptFrame frame;
  frame.time_s = number(line.at("time"), "time");
  if (!first && frame.time_s <= previous_time_s) {
    fail("time", "must be greater than the previous frame's " + std::to_string(previous_time_s));
  }
  const json& percepts = line.at("percepts");
  if (!percepts.is_array()) {
    fail("percepts", "expected a list");
  }
  std::set<std::string> ids;
  for (std::size_t i = 0; i < percepts.size(); ++i) {
    const std::string field = "percepts[" + std::to_string(i) + "]";
    frame.percepts.push_back(parsePercept(percepts[i], field, frame.time_s));
    if (!ids.insert(frame.percepts.back().id).second) {
      fail(field + ".id", "'" + frame.percepts.back().id + "' occurs twice in this frame");
    }
  }
  return frame;
}

}  // namespace

PerceptSequence readPerceptSequence(std::istream& in, const std::string& source) {
  PerceptSequence sequence;
  sequence.source = source;
  std::set<std::string> truth_ids;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const auto start = line.find_first_not_of(" \t\r");
    if (start == std::string::npos || line[start] == '#') {
      continue;
    }
    const std::string where = source + ":" + std::to_string(number) + ": ";
    json value;
    try {
      value = json::parse(line);
    } catch (const json::exception& e) {
      // A syntax error, or a number too large for a double (out_of_range, found by fuzzing).
      const std::string message = e.what();
      throw InputError(where + "invalid JSON: " + message.substr(message.find(']') + 2));
    }
    try {
      const double previous = sequence.frames.empty() ? 0.0 : sequence.frames.back().time_s;
      sequence.frames.push_back(parseFrame(value, previous, sequence.frames.empty()));
    } catch (const FieldError& e) {
      throw InputError(where + e.field + ": " + e.problem);
    }
    for (const anchoring::Percept& percept : sequence.frames.back().percepts) {
      if (percept.truth_id) {
        truth_ids.insert(*percept.truth_id);
      }
    }
  }
  if (sequence.frames.empty()) {
    throw InputError(source + ": no frames");
  }
  sequence.truth_ids.assign(truth_ids.begin(), truth_ids.end());
  return sequence;
}

PerceptSequence readPerceptSequenceFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw InputError(path + ": cannot open percept file");
  }
  return readPerceptSequence(in, path);
}

}  // namespace anchorlab::pipeline
