#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>

#include <anchorlab/cloud/pcd_frame_file.hpp>

namespace anchorlab::cloud {
namespace {

// PCL prints its own error for every file it cannot read; the source says it once, with the
// file name and what it does about it, so PCL is quiet while a frame is read.
class QuietPcl {
 public:
  QuietPcl() : previous_(pcl::console::getVerbosityLevel()) {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  }
  ~QuietPcl() { pcl::console::setVerbosityLevel(previous_); }
  QuietPcl(const QuietPcl&) = delete;
  QuietPcl& operator=(const QuietPcl&) = delete;

 private:
  pcl::console::VERBOSITY_LEVEL previous_;
};

const pcl::PCLPointField* field(const pcl::PCLPointCloud2& cloud, const std::string& name) {
  for (const pcl::PCLPointField& f : cloud.fields) {
    if (f.name == name) {
      return &f;
    }
  }
  return nullptr;
}

const pcl::PCLPointField* colourField(const pcl::PCLPointCloud2& cloud) {
  const pcl::PCLPointField* rgba = field(cloud, "rgba");
  return rgba != nullptr ? rgba : field(cloud, "rgb");
}

std::string fieldNames(const pcl::PCLPointCloud2& cloud) {
  std::string names;
  for (const pcl::PCLPointField& f : cloud.fields) {
    names += (names.empty() ? "" : " ") + f.name;
  }
  return names;
}

// The header's promises a frame needs: organized, float x y z, a packed 4-byte colour.
PcdFileCheck checkHeader(const pcl::PCLPointCloud2& cloud) {
  PcdFileCheck check;
  check.width = static_cast<int>(cloud.width);
  check.height = static_cast<int>(cloud.height);
  if (cloud.fields.empty()) {
    check.problem = "not a readable PCD file";
    return check;
  }
  for (const char* name : {"x", "y", "z"}) {
    const pcl::PCLPointField* f = field(cloud, name);
    if (f == nullptr || f->datatype != pcl::PCLPointField::FLOAT32 || f->count != 1) {
      check.problem = std::string("wrong fields (") + fieldNames(cloud) + "): no FLOAT32 " + name;
      return check;
    }
  }
  const pcl::PCLPointField* colour = colourField(cloud);
  if (colour == nullptr || colour->count != 1 ||
      (colour->datatype != pcl::PCLPointField::FLOAT32 &&
       colour->datatype != pcl::PCLPointField::UINT32)) {
    check.problem = "wrong fields (" + fieldNames(cloud) + "): no rgb or rgba field";
    return check;
  }
  for (const pcl::PCLPointField* f : {field(cloud, "x"), field(cloud, "y"), field(cloud, "z"), colour}) {
    // PCL lays fields out by the SIZE line, whatever TYPE says: a FLOAT32 field of SIZE 1 ends
    // past the point (found by fuzzing a PCD frame: reading it overran the cloud).
    if (std::uint64_t{f->offset} + 4 > cloud.point_step) {
      check.problem = "wrong fields (" + fieldNames(cloud) + "): " + f->name +
                      " is not 4 bytes inside the point (SIZE)";
      return check;
    }
  }
  if (cloud.height <= 1 || cloud.width <= 1) {
    check.unorganized = true;
    check.problem = "unorganized cloud (" + std::to_string(cloud.width) + "×" +
                    std::to_string(cloud.height) +
                    "); a frame needs an organized one (width × height, as a depth camera "
                    "gives it)";
    return check;
  }
  return check;
}

// Whether the body that follows the header at `data_idx` is all there, from the file's size
// and, for binary compressed data, the two sizes that open the body.
std::string checkBody(const pcl::PCLPointCloud2& cloud, int data_type, std::uint64_t data_idx,
                      std::uint64_t file_size, const unsigned char* sizes) {
  const std::uint64_t expected =
      static_cast<std::uint64_t>(cloud.width) * cloud.height * cloud.point_step;
  if (data_type == 1 && file_size < data_idx + expected) {
    return "truncated: " + std::to_string(file_size > data_idx ? file_size - data_idx : 0) +
           " of " + std::to_string(expected) + " data bytes";
  }
  if (data_type == 2) {
    if (file_size < data_idx + 8 || sizes == nullptr) {
      return "truncated: no compressed data";
    }
    std::uint32_t compressed = 0, uncompressed = 0;
    std::memcpy(&compressed, sizes, 4);
    std::memcpy(&uncompressed, sizes + 4, 4);
    if (uncompressed != expected) {
      return "corrupt: " + std::to_string(uncompressed) +
             " uncompressed bytes, the header "
             "needs " +
             std::to_string(expected);
    }
    if (file_size < data_idx + 8 + compressed) {
      return "truncated: " + std::to_string(file_size - data_idx - 8) + " of " +
             std::to_string(compressed) + " compressed bytes";
    }
  }
  return {};
}

// The sizes a PCD header claims, checked before PCL reads it: PCL's readHeader allocates
// point size × width × height at once, so a COUNT of 10^27 asked for 800 GB (found by fuzzing
// a PCD frame). Each SIZE and COUNT must be 1 to 1024, WIDTH and HEIGHT at most 65 536, and the
// cloud (by WIDTH × HEIGHT and by POINTS) at most 1 GiB. Returns the problem, or empty.
std::string headerSizeProblem(const std::string& head) {
  std::istringstream lines(head);
  std::string line;
  std::uint64_t point_bytes = 0;
  std::vector<std::uint64_t> sizes;
  std::vector<std::uint64_t> counts;
  std::uint64_t width = 1;
  std::uint64_t height = 1;
  std::uint64_t points = 0;
  const auto numbers = [](std::istringstream& words, std::vector<std::uint64_t>& out) {
    std::string word;
    while (words >> word) {
      if (word.size() > 6 || word.find_first_not_of("0123456789") != std::string::npos) {
        return false;
      }
      out.push_back(std::stoull(word));
    }
    return true;
  };
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string key;
    words >> key;
    std::vector<std::uint64_t> values;
    if (key == "SIZE" || key == "COUNT" || key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      if (!numbers(words, values) || values.empty()) {
        return "a " + key + " line that is not whole numbers of at most 6 digits";
      }
    }
    if (key == "SIZE") {
      sizes = values;
    } else if (key == "COUNT") {
      counts = values;
    } else if (key == "WIDTH") {
      width = values[0];
    } else if (key == "HEIGHT") {
      height = values[0];
    } else if (key == "POINTS") {
      points = values[0];  // PCL sizes the cloud by it too (found by fuzzing: 1.9 billion)
    } else if (key == "DATA") {
      break;
    }
  }
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    const std::uint64_t count = i < counts.size() ? counts[i] : 1;
    if (sizes[i] < 1 || sizes[i] > 1024 || count < 1 || count > 1024) {
      return "a field SIZE or COUNT outside 1 to 1024";
    }
    point_bytes += sizes[i] * count;
  }
  const std::uint64_t most = std::max(width * height, points);
  if (width > 65536 || height > 65536 ||
      std::max<std::uint64_t>(point_bytes, 16) * most > (std::uint64_t{1} << 30)) {
    return "a cloud of more than 1 GiB or 65 536 points a side";
  }
  return {};
}

// The DATA line's encoding, from the start of a PCD file, or a problem. PCL reads any other
// word as ASCII and then, on a body that is not, loops forever in readBodyASCII (found by
// fuzzing a PCD frame), so only PCL's three words are let through.
std::string dataEncodingProblem(const std::string& head) {
  const std::size_t data_line = head.rfind("DATA ", 0) == 0 ? 0 : head.find("\nDATA ");
  if (data_line == std::string::npos) {
    return "not a readable PCD file (no DATA line)";
  }
  const std::size_t start = head.find(' ', data_line + 1) + 1;
  std::size_t end = head.find('\n', start);
  if (end == std::string::npos) {
    return "not a readable PCD file (nothing after its DATA line)";
  }
  std::string word = head.substr(start, end - start);
  while (!word.empty() && (word.back() == '\r' || word.back() == ' ')) {
    word.pop_back();
  }
  if (word != "ascii" && word != "binary" && word != "binary_compressed") {
    return "DATA is not ascii, binary or binary_compressed";
  }
  return {};
}

}  // namespace

PcdFileCheck checkPcdFrameFile(const std::string& path) {
  const QuietPcl quiet;
  PcdFileCheck check;
  pcl::PCLPointCloud2 cloud;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0, data_type = 0;
  unsigned int data_idx = 0;
  {
    std::ifstream head_in(path, std::ios::binary);
    std::string head(1 << 16, '\0');
    head_in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(head_in.gcount()));
    // Both before PCL reads the header: PCL reads on past a DATA line it does not know, and a
    // second header after it may claim any size (found by fuzzing).
    check.problem = headerSizeProblem(head);
    if (check.problem.empty()) {
      check.problem = dataEncodingProblem(head);
    }
    if (!check.problem.empty()) {
      return check;
    }
  }
  try {
    if (pcl::PCDReader().readHeader(path, cloud, origin, orientation, version, data_type,
                                    data_idx) != 0) {
      check.problem = "not a readable PCD file";
      return check;
    }
  } catch (const std::exception& e) {
    check.problem = std::string("not a readable PCD file: ") + e.what();
    return check;
  }
  check = checkHeader(cloud);
  if (!check.problem.empty()) {
    return check;
  }
  {
    std::ifstream head_in(path, std::ios::binary);
    std::string head(std::min<std::size_t>(data_idx + 1, 1 << 16), '\0');
    head_in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(head_in.gcount()));
    check.problem = dataEncodingProblem(head);
    if (!check.problem.empty()) {
      return check;
    }
  }
  std::error_code error;
  const std::uint64_t size = std::filesystem::file_size(path, error);
  unsigned char sizes[8] = {};
  bool have_sizes = false;
  if (data_type == 2) {
    std::ifstream in(path, std::ios::binary);
    in.seekg(data_idx);
    have_sizes = static_cast<bool>(in.read(reinterpret_cast<char*>(sizes), 8));
  }
  check.problem =
      checkBody(cloud, data_type, data_idx, error ? 0 : size, have_sizes ? sizes : nullptr);
  return check;
}

std::string readPcdFrame(const std::string& path, cv::Mat& points, cv::Mat& bgr) {
  const QuietPcl quiet;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return "missing or unreadable";
  }
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  pcl::PCLPointCloud2 cloud;
  try {
    pcl::PCDReader reader;
    // PCL parses the header from a stream; a binary body is read from memory, so only an
    // ASCII file's stream needs more than the header (and copying 8 MB of body costs ~3 ms).
    const std::size_t data_line = content.find("\nDATA ");
    const std::size_t header_end =
        data_line == std::string::npos ? std::string::npos : content.find('\n', data_line + 1);
    const bool ascii =
        header_end != std::string::npos && content.compare(data_line + 6, 5, "ascii") == 0;
    const std::string head = content.substr(
        0, std::min<std::size_t>(content.size(),
                                 header_end == std::string::npos ? 1 << 16 : header_end + 1));
    if (std::string problem = headerSizeProblem(head); !problem.empty()) {
      return problem;
    }
    if (std::string problem = dataEncodingProblem(head); !problem.empty()) {
      return problem;
    }
    std::istringstream stream(
        ascii || header_end == std::string::npos ? content : content.substr(0, header_end + 1));
    Eigen::Vector4f origin;
    Eigen::Quaternionf orientation;
    int version = 0, data_type = 0;
    unsigned int data_idx = 0;
    if (reader.readHeader(stream, cloud, origin, orientation, version, data_type, data_idx) != 0) {
      return "not a readable PCD file";
    }
    const PcdFileCheck check = checkHeader(cloud);
    if (!check.problem.empty()) {
      return check.problem;
    }
    if (std::string problem = dataEncodingProblem(content.substr(0, header_end + 1));
        !problem.empty()) {
      return problem;
    }
    const auto* bytes = reinterpret_cast<const unsigned char*>(content.data());
    const std::string body =
        checkBody(cloud, data_type, data_idx, content.size(),
                  content.size() >= std::uint64_t{data_idx} + 8 ? bytes + data_idx : nullptr);
    if (!body.empty()) {
      return body;
    }
    if (data_type == 0) {
      stream.clear();
      stream.seekg(data_idx);  // where PCL's own file reader starts the body, too
    }
    const int result = data_type == 0
                           ? reader.readBodyASCII(stream, cloud, version)
                           : reader.readBodyBinary(bytes, cloud, version, data_type == 2, data_idx);
    if (result != 0 ||
        cloud.data.size() < std::size_t{cloud.width} * cloud.height * cloud.point_step) {
      return data_type == 0 ? "corrupt or truncated ASCII data" : "corrupt data";
    }
  } catch (const std::exception& e) {
    return std::string("not a readable PCD file: ") + e.what();
  }
  const auto offset = [&cloud](const char* name) { return field(cloud, name)->offset; };
  const std::uint32_t ox = offset("x"), oy = offset("y"), oz = offset("z");
  const std::uint32_t oc = colourField(cloud)->offset;
  const int width = static_cast<int>(cloud.width), height = static_cast<int>(cloud.height);
  points.create(height, width, CV_32FC3);
  bgr.create(height, width, CV_8UC3);
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < height; ++v) {
    const std::uint8_t* row = cloud.data.data() + std::size_t{cloud.row_step} * v;
    cv::Vec3f* p = points.ptr<cv::Vec3f>(v);
    cv::Vec3b* c = bgr.ptr<cv::Vec3b>(v);
    for (int u = 0; u < width; ++u) {
      const std::uint8_t* point = row + std::size_t{cloud.point_step} * u;
      float x, y, z;
      std::memcpy(&x, point + ox, 4);
      std::memcpy(&y, point + oy, 4);
      std::memcpy(&z, point + oz, 4);
      const bool valid = std::isfinite(x) && std::isfinite(y) && std::isfinite(z) && z > 0.f;
      p[u] = valid ? cv::Vec3f(x, y, z) : cv::Vec3f(kNaN, kNaN, kNaN);
      // PCL packs colour as 0xAARRGGBB in a little-endian 32-bit word: bytes b, g, r, a.
      c[u] = cv::Vec3b(point[oc], point[oc + 1], point[oc + 2]);
    }
  }
  return {};
}

cv::Mat depthFromPoints(const cv::Mat& points) {
  cv::Mat depth(points.size(), CV_16UC1);
  for (int v = 0; v < points.rows; ++v) {
    const cv::Vec3f* p = points.ptr<cv::Vec3f>(v);
    std::uint16_t* d = depth.ptr<std::uint16_t>(v);
    for (int u = 0; u < points.cols; ++u) {
      const float z_mm = p[u][2] * 1000.f;
      d[u] = std::isfinite(z_mm) && z_mm > 0.f
                 ? static_cast<std::uint16_t>(std::min(std::lround(z_mm), 65535L))
                 : std::uint16_t{0};
    }
  }
  return depth;
}

}  // namespace anchorlab::cloud
