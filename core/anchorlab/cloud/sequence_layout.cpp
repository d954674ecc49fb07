#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include <anchorlab/cloud/sequence_layout.hpp>
#include <anchorlab/common/error.hpp>

namespace anchorlab::cloud {
namespace {

// std::to_chars without a precision gives the shortest text that reads back as the same double,
// so a round trip through camera.yaml and frames.csv is exact.
std::string number(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

// A plain YAML scalar for a free-text field: double-quoted, with quotes and backslashes escaped.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
    }
    out += c;
  }
  return out + "\"";
}

YAML::Node required(const YAML::Node& parent, const std::string& key, const std::string& where,
                    const std::string& path) {
  if (!parent.IsMap()) {
    // yaml-cpp throws on a key looked up in a scalar (found by fuzzing camera.yaml).
    throw InputError(path + ": " + (where.empty() ? "the file" : where.substr(0, where.size() - 1)) +
                     ": expected a mapping");
  }
  const YAML::Node node = parent[key];
  if (!node) {
    throw InputError(path + ": " + where + key + ": missing");
  }
  return node;
}

template <typename T>
T scalar(const YAML::Node& parent, const std::string& key, const std::string& where,
         const std::string& path) {
  const YAML::Node node = required(parent, key, where, path);
  try {
    if (!node.IsScalar()) {
      throw YAML::Exception(YAML::Mark::null_mark(), "not a scalar");
    }
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw InputError(path + ": " + where + key + ": expected " +
                     (std::is_same_v<T, std::string> ? "a string"
                      : std::is_integral_v<T>        ? "a whole number"
                                                     : "a number"));
  }
}

}  // namespace

std::string frameStem(std::size_t index) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "frame_%06zu", index);
  return buffer;
}

std::string cameraFileText(const SequenceCamera& camera) {
  const sensing::CameraIntrinsics& k = camera.intrinsics;
  std::ostringstream out;
  out << "# anchorlab recorded sequence: the camera of every frame (README \"Recorded "
         "sequences\").\n"
      << "format: " << kSequenceFormat << "\n"
      << "version: " << kSequenceVersion << "\n"
      << "source: " << quoted(camera.source) << "\n"
      << "fps: " << number(camera.fps) << "\n"
      << "intrinsics:\n"
      << "  width: " << k.width << "\n"
      << "  height: " << k.height << "\n"
      << "  fx: " << number(k.fx) << "\n"
      << "  fy: " << number(k.fy) << "\n"
      << "  cx: " << number(k.cx) << "\n"
      << "  cy: " << number(k.cy) << "\n"
      << "camera_to_target:\n"
      << "  frame: " << quoted(camera.target_frame) << "\n"
      << "  matrix:\n";
  const Eigen::Matrix4d& m = camera.camera_to_target.matrix();
  for (int r = 0; r < 4; ++r) {
    out << "    - [";
    for (int c = 0; c < 4; ++c) {
      out << (c ? ", " : "") << number(m(r, c));
    }
    out << "]\n";
  }
  return out.str();
}

SequenceCamera readCameraFile(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path + ": cannot open");
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
  }
  if (!root.IsMap()) {
    throw InputError(path + ": expected a mapping of camera fields");
  }
  if (scalar<std::string>(root, "format", "", path) != kSequenceFormat) {
    throw InputError(path + ": format: expected '" + kSequenceFormat + "'");
  }
  const int version = scalar<int>(root, "version", "", path);
  if (version < 1 || version > kSequenceVersion) {
    throw InputError(path + ": version: " + std::to_string(version) +
                     " is not one this build "
                     "reads (1 to " +
                     std::to_string(kSequenceVersion) + ")");
  }
  SequenceCamera camera;
  camera.source = root["source"] ? scalar<std::string>(root, "source", "", path) : std::string();
  camera.fps = scalar<double>(root, "fps", "", path);
  if (!(camera.fps >= 0.0) || !std::isfinite(camera.fps)) {
    throw InputError(path + ": fps: expected a number ≥ 0");
  }
  const YAML::Node k = required(root, "intrinsics", "", path);
  sensing::CameraIntrinsics& in = camera.intrinsics;
  in.width = scalar<int>(k, "width", "intrinsics.", path);
  in.height = scalar<int>(k, "height", "intrinsics.", path);
  in.fx = scalar<double>(k, "fx", "intrinsics.", path);
  in.fy = scalar<double>(k, "fy", "intrinsics.", path);
  in.cx = scalar<double>(k, "cx", "intrinsics.", path);
  in.cy = scalar<double>(k, "cy", "intrinsics.", path);
  if (in.width <= 0 || in.height <= 0) {
    throw InputError(path + ": intrinsics: width and height must be > 0");
  }
  const YAML::Node pose = required(root, "camera_to_target", "", path);
  camera.target_frame = scalar<std::string>(pose, "frame", "camera_to_target.", path);
  const YAML::Node matrix = required(pose, "matrix", "camera_to_target.", path);
  const std::string bad = path + ": camera_to_target.matrix: expected 4 rows of 4 numbers";
  if (!matrix.IsSequence() || matrix.size() != 4) {
    throw InputError(bad);
  }
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r) {
    const YAML::Node row = matrix[static_cast<std::size_t>(r)];
    if (!row.IsSequence() || row.size() != 4) {
      throw InputError(bad);
    }
    for (int c = 0; c < 4; ++c) {
      try {
        m(r, c) = row[static_cast<std::size_t>(c)].as<double>();
      } catch (const YAML::Exception&) {
        throw InputError(bad);
      }
    }
  }
  if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9) {
    throw InputError(path + ": camera_to_target.matrix: the last row must be 0 0 0 1");
  }
  camera.camera_to_target.matrix() = m;
  return camera;
}

bool isSequenceCameraFile(const std::string& path) {
  try {
    const YAML::Node root = YAML::LoadFile(path);
    return root.IsMap() && root["format"] && root["format"].IsScalar() &&
           root["format"].as<std::string>() == kSequenceFormat;
  } catch (const YAML::Exception&) {
    return false;
  }
}

std::string indexHeaderLine() {
  return "index,time_s,file\n";
}

std::string indexLine(const SequenceIndexEntry& entry) {
  return std::to_string(entry.index) + "," + number(entry.time_s) + "," + entry.file + "\n";
}

std::vector<SequenceIndexEntry> readIndexFile(const std::string& path,
                                              std::vector<std::string>& warnings) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path + ": cannot open");
  }
  std::stringstream text;
  text << in.rdbuf();
  const std::string content = text.str();
  std::vector<SequenceIndexEntry> entries;
  std::size_t start = 0;
  for (std::size_t line = 1; start < content.size(); ++line) {
    const std::size_t end = content.find('\n', start);
    const std::string where = path + ":" + std::to_string(line) + ": ";
    if (end == std::string::npos) {
      warnings.push_back(where + "incomplete last row (a write cut short), left out");
      break;
    }
    const std::string row = content.substr(start, end - start);
    start = end + 1;
    if (line == 1) {
      if (row + "\n" != indexHeaderLine()) {
        throw InputError(where + "expected the header 'index,time_s,file'");
      }
      continue;
    }
    const std::size_t comma1 = row.find(',');
    const std::size_t comma2 = comma1 == std::string::npos ? comma1 : row.find(',', comma1 + 1);
    SequenceIndexEntry entry;
    bool ok = comma2 != std::string::npos && comma2 + 1 < row.size();
    if (ok) {
      const char* first = row.data();
      const auto index = std::from_chars(first, first + comma1, entry.index);
      const auto time = std::from_chars(first + comma1 + 1, first + comma2, entry.time_s);
      ok = index.ec == std::errc() && index.ptr == first + comma1 && time.ec == std::errc() &&
           time.ptr == first + comma2 && std::isfinite(entry.time_s);
      entry.file = row.substr(comma2 + 1);
      ok = ok && entry.file.find('/') == std::string::npos;
    }
    if (!ok) {
      warnings.push_back(where + "expected index,time_s,file, row left out");
      continue;
    }
    entries.push_back(std::move(entry));
  }
  return entries;
}

}  // namespace anchorlab::cloud
