#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>

namespace anchorlab::config {

/// The configuration tree: the shipped defaults (resources/config/anchorlab.yaml, compiled in),
/// with a user's file laid over them. Every key a user file sets must exist in the defaults and
/// have a value of the same kind (number, boolean, text, list, map); anything else is an
/// InputError naming the file and the dotted key.
class Config {
 public:
  /// The compiled-in defaults.
  static Config defaults();
  /// Defaults overridden by the YAML file at `path`. Throws InputError for an unreadable or
  /// malformed file, an unknown key or a value of the wrong kind.
  static Config withOverrides(const std::string& path);
  /// Defaults overridden by YAML text; `source` names it in messages.
  static Config withOverrideText(const std::string& yaml_text, const std::string& source);

  /// The node at a dotted path ("matching.rule"); throws InputError when absent.
  YAML::Node at(const std::string& dotted_path) const;
  /// Where the values came from, for messages ("defaults" or the user file).
  const std::string& source() const { return source_; }
  /// The whole tree as YAML text (what `anchorlab config` prints).
  std::string dump() const;

 private:
  Config(YAML::Node root, std::string source);
  YAML::Node root_;
  std::string source_;
};

/// The YAML text of the compiled-in defaults.
const std::string& defaultConfigText();

/// Reads the keys of one map of the tree into typed values, checking each, and at `finish`
/// that no key was left unread (which would be a key no stage knows).
class SectionReader {
 public:
  SectionReader(const Config& config, std::string dotted_path);

  void read(const std::string& key, double& value);
  void read(const std::string& key, int& value);
  void read(const std::string& key, std::size_t& value);
  void read(const std::string& key, bool& value);
  void read(const std::string& key, std::string& value);
  void read(const std::string& key, std::vector<int>& value);
  void read(const std::string& key, float& value);
  /// Reads a list of exactly three numbers (a point or extent, e.g. `[0.6, 0.4, 0.8]`).
  void read(const std::string& key, Eigen::Vector3d& value);
  /// Reads a nested map whose keys must be exactly `names`, each a number.
  void readNamedNumbers(const std::string& key, const std::vector<std::string>& names,
                        std::vector<double>& values);
  /// Marks `key` as a nested section that another SectionReader reads.
  void section(const std::string& key);
  /// Throws InputError naming the first key of the section that no read() asked for.
  void finish() const;

 private:
  YAML::Node node(const std::string& key);
  std::string keyPath(const std::string& key) const;

  const Config& config_;
  std::string path_;
  YAML::Node section_;
  std::vector<std::string> read_keys_;
};

}  // namespace anchorlab::config
