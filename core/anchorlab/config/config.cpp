#include <algorithm>
#include <fstream>
#include <functional>
#include <sstream>

#include <anchorlab/common/error.hpp>
#include <anchorlab/config/config.hpp>

namespace anchorlab::config {
namespace detail {
extern const char kDefaultConfigText[];
}  // namespace detail

namespace {

const char* kindName(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Scalar:
      return "a value";
    case YAML::NodeType::Null:
      return "empty";
    default:
      return "undefined";
  }
}

YAML::Node parseYaml(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
  }
}

// A scalar's kind as the defaults use it: a number, a boolean or text.
enum class ScalarKind { kNumber, kBoolean, kText };

ScalarKind scalarKind(const YAML::Node& node) {
  bool flag = false;
  double number = 0.0;
  if (YAML::convert<bool>::decode(node, flag)) {
    return ScalarKind::kBoolean;
  }
  if (YAML::convert<double>::decode(node, number)) {
    return ScalarKind::kNumber;
  }
  return ScalarKind::kText;
}

const char* scalarKindName(ScalarKind kind) {
  switch (kind) {
    case ScalarKind::kNumber:
      return "a number";
    case ScalarKind::kBoolean:
      return "true or false";
    case ScalarKind::kText:
      return "text";
  }
  return "?";
}

// Lays `over` onto `base`, which must already hold every key with a value of the same kind.
void overlay(YAML::Node base, const YAML::Node& over, const std::string& path,
             const std::string& source) {
  if (!over.IsMap()) {
    throw InputError(source + ": " + (path.empty() ? "top level" : path) +
                     ": expected a map, got " + kindName(over));
  }
  for (const auto& entry : over) {
    const std::string key = entry.first.as<std::string>();
    const std::string key_path = path.empty() ? key : path + "." + key;
    YAML::Node target = base[key];
    if (!base.IsMap() || !target.IsDefined() || target.IsNull()) {
      throw InputError(source + ": unknown key '" + key_path + "'");
    }
    const YAML::Node& value = entry.second;
    if (target.IsMap()) {
      overlay(target, value, key_path, source);
      continue;
    }
    if (target.Type() != value.Type()) {
      throw InputError(source + ": " + key_path + ": expected " + kindName(target) + ", got " +
                       kindName(value));
    }
    if (target.IsScalar() && scalarKind(target) != scalarKind(value) &&
        !(scalarKind(target) == ScalarKind::kText)) {
      throw InputError(source + ": " + key_path + ": expected " +
                       scalarKindName(scalarKind(target)) + ", got '" + value.Scalar() + "'");
    }
    base[key] = YAML::Clone(value);
  }
}

}  // namespace

const std::string& defaultConfigText() {
  static const std::string text(detail::kDefaultConfigText);
  return text;
}

Config::Config(YAML::Node root, std::string source)
    : root_(std::move(root)), source_(std::move(source)) {}

Config Config::defaults() {
  return Config(parseYaml(defaultConfigText(), "defaults (resources/config/anchorlab.yaml)"),
                "defaults");
}

Config Config::withOverrides(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw InputError(path + ": cannot open configuration file");
  }
  std::stringstream text;
  text << in.rdbuf();
  return withOverrideText(text.str(), path);
}

Config Config::withOverrideText(const std::string& yaml_text, const std::string& source) {
  Config config = defaults();
  const YAML::Node over = parseYaml(yaml_text, source);
  if (over.IsDefined() && !over.IsNull()) {
    try {
      overlay(config.root_, over, "", source);
    } catch (const YAML::Exception& e) {
      // A value yaml-cpp cannot convert where a key's kind is compared (found by fuzzing).
      throw InputError(source + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " +
                       e.msg);
    }
  }
  config.source_ = source;
  return config;
}

YAML::Node Config::at(const std::string& dotted_path) const {
  std::vector<std::string> parts;
  std::stringstream stream(dotted_path);
  for (std::string part; std::getline(stream, part, '.');) {
    parts.push_back(part);
  }
  // Descend through const nodes: yaml-cpp's non-const operator[] and operator= would edit the
  // tree while walking it.
  std::function<YAML::Node(const YAML::Node&, std::size_t)> descend =
      [&](const YAML::Node& node, std::size_t depth) -> YAML::Node {
    if (depth == parts.size()) {
      return node;
    }
    const YAML::Node child = node[parts[depth]];
    if (!child.IsDefined()) {
      throw InputError(source_ + ": missing key '" + dotted_path + "'");
    }
    return descend(child, depth + 1);
  };
  return descend(static_cast<const YAML::Node&>(root_), 0);
}

std::string Config::dump() const {
  YAML::Emitter out;
  out << root_;
  return std::string(out.c_str()) + "\n";
}

SectionReader::SectionReader(const Config& config, std::string dotted_path)
    : config_(config), path_(std::move(dotted_path)), section_(config.at(path_)) {
  if (!section_.IsMap()) {
    throw InputError(config_.source() + ": " + path_ + ": expected a map");
  }
}

std::string SectionReader::keyPath(const std::string& key) const {
  return path_ + "." + key;
}

YAML::Node SectionReader::node(const std::string& key) {
  read_keys_.push_back(key);
  YAML::Node value = section_[key];
  if (!value.IsDefined()) {
    throw InputError(config_.source() + ": missing key '" + keyPath(key) + "'");
  }
  return value;
}

namespace {

template <typename T>
T convert(const YAML::Node& value, const std::string& source, const std::string& key,
          const char* expected) {
  T result{};
  if (!value.IsScalar() || !YAML::convert<T>::decode(value, result)) {
    throw InputError(source + ": " + key + ": expected " + expected);
  }
  return result;
}

}  // namespace

void SectionReader::read(const std::string& key, double& value) {
  value = convert<double>(node(key), config_.source(), keyPath(key), "a number");
}

void SectionReader::read(const std::string& key, int& value) {
  value = convert<int>(node(key), config_.source(), keyPath(key), "a whole number");
}

void SectionReader::read(const std::string& key, std::size_t& value) {
  const long long number =
      convert<long long>(node(key), config_.source(), keyPath(key), "a whole number ≥ 0");
  if (number < 0) {
    throw InputError(config_.source() + ": " + keyPath(key) + ": expected a whole number ≥ 0");
  }
  value = static_cast<std::size_t>(number);
}

void SectionReader::read(const std::string& key, bool& value) {
  value = convert<bool>(node(key), config_.source(), keyPath(key), "true or false");
}

void SectionReader::read(const std::string& key, std::string& value) {
  value = convert<std::string>(node(key), config_.source(), keyPath(key), "text");
}

void SectionReader::read(const std::string& key, std::vector<int>& value) {
  const YAML::Node list = node(key);
  if (!list.IsSequence()) {
    throw InputError(config_.source() + ": " + keyPath(key) + ": expected a list of whole numbers");
  }
  value.clear();
  for (std::size_t i = 0; i < list.size(); ++i) {
    value.push_back(convert<int>(list[i], config_.source(),
                                 keyPath(key) + "[" + std::to_string(i) + "]", "a whole number"));
  }
}

void SectionReader::read(const std::string& key, Eigen::Vector3d& value) {
  const YAML::Node list = node(key);
  if (!list.IsSequence() || list.size() != 3) {
    throw InputError(config_.source() + ": " + keyPath(key) + ": expected a list of three numbers");
  }
  for (std::size_t i = 0; i < 3; ++i) {
    value[static_cast<Eigen::Index>(i)] = convert<double>(
        list[i], config_.source(), keyPath(key) + "[" + std::to_string(i) + "]", "a number");
  }
}

void SectionReader::read(const std::string& key, float& value) {
  double wide = value;
  read(key, wide);
  value = static_cast<float>(wide);
}

void SectionReader::readNamedNumbers(const std::string& key, const std::vector<std::string>& names,
                                     std::vector<double>& values) {
  const YAML::Node map = node(key);
  if (!map.IsMap()) {
    throw InputError(config_.source() + ": " + keyPath(key) + ": expected a map");
  }
  for (const auto& entry : map) {
    const std::string name = entry.first.as<std::string>();
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      throw InputError(config_.source() + ": unknown key '" + keyPath(key) + "." + name + "'");
    }
  }
  values.clear();
  for (const std::string& name : names) {
    const YAML::Node value = map[name];
    if (!value.IsDefined()) {
      throw InputError(config_.source() + ": missing key '" + keyPath(key) + "." + name + "'");
    }
    values.push_back(
        convert<double>(value, config_.source(), keyPath(key) + "." + name, "a number"));
  }
}

void SectionReader::section(const std::string& key) {
  if (!node(key).IsMap()) {
    throw InputError(config_.source() + ": " + keyPath(key) + ": expected a map");
  }
}

void SectionReader::finish() const {
  for (const auto& entry : section_) {
    const std::string key = entry.first.as<std::string>();
    if (std::find(read_keys_.begin(), read_keys_.end(), key) == read_keys_.end()) {
      throw InputError(config_.source() + ": unknown key '" + keyPath(key) + "'");
    }
  }
}

}  // namespace anchorlab::config
