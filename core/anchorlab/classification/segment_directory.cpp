#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <anchorlab/classification/segment_directory.hpp>
#include <anchorlab/common/atomic_file.hpp>
#include <anchorlab/common/error.hpp>
#include <anchorlab/common/label_name.hpp>

namespace anchorlab::classification {
namespace {

namespace fs = std::filesystem;

std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\r");
  if (begin == std::string::npos) {
    return {};
  }
  return text.substr(begin, text.find_last_not_of(" \t\r") - begin + 1);
}

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  std::string field;
  while (std::getline(stream, field, ',')) {
    fields.push_back(trim(field));
  }
  if (!line.empty() && line.back() == ',') {
    fields.emplace_back();
  }
  return fields;
}

double readExtent(const std::string& text, const std::string& where, const char* column) {
  double value = 0.0;
  std::size_t used = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(value) || value < 0.0) {
    throw InputError(where + ": " + column + ": expected a number ≥ 0 (metres), got '" + text +
                     "'");
  }
  return value;
}

// The patch and mask of an RGBA image whose alpha is the mask; `where` names it in errors.
void patchFromImage(cv::Mat image, const std::string& where, LabelledSegment& segment) {
  if (image.channels() != 4) {
    throw InputError(where + ": has " + std::to_string(image.channels()) +
                     " channels; a segment image is RGBA with the mask as alpha");
  }
  if (image.depth() == CV_16U) {
    image.convertTo(image, CV_8U, 1.0 / 257.0);
  } else if (image.depth() != CV_8U) {
    throw InputError(where + ": expected 8- or 16-bit channels");
  }
  std::vector<cv::Mat> channels;
  cv::split(image, channels);
  segment.mask_patch = channels[3] > 0;
  if (cv::countNonZero(segment.mask_patch) == 0) {
    throw InputError(where + ": the mask (alpha) is empty");
  }
  cv::cvtColor(image, segment.bgr_patch, cv::COLOR_BGRA2BGR);
}

// The segment's patch as BGRA, alpha 255 on the mask.
cv::Mat imageOf(const LabelledSegment& segment) {
  cv::Mat bgra;
  cv::cvtColor(segment.bgr_patch, bgra, cv::COLOR_BGR2BGRA);
  std::vector<cv::Mat> channels;
  cv::split(bgra, channels);
  channels[3] = cv::Mat::zeros(segment.mask_patch.size(), CV_8U);
  channels[3].setTo(255, segment.mask_patch);
  cv::merge(channels, bgra);
  return bgra;
}

// The segment of one index line; `where` is "DIR/segments.csv:LINE".
LabelledSegment readSegment(const fs::path& directory, const std::vector<std::string>& fields,
                            const std::string& where) {
  if (fields.size() != 5) {
    throw InputError(where + ": expected 5 columns (" + kSegmentIndexHeader + "), got " +
                     std::to_string(fields.size()));
  }
  if (fields[0].empty()) {
    throw InputError(where + ": file: empty");
  }
  if (fields[1].empty()) {
    throw InputError(where + ": label: empty");
  }
  LabelledSegment segment;
  segment.label = fields[1];
  segment.attributes.size_m = {readExtent(fields[2], where, "size_x_m"),
                               readExtent(fields[3], where, "size_y_m"),
                               readExtent(fields[4], where, "size_z_m")};
  const fs::path image_path = directory / fields[0];
  segment.source = image_path.string();
  if (!fs::is_regular_file(image_path)) {
    throw InputError(image_path.string() + ": no such image (listed at " + where + ")");
  }
  cv::Mat image;
  try {
    image = cv::imread(image_path.string(), cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw InputError(image_path.string() + ": cannot read image (" + e.err + ")");
  }
  if (image.empty()) {
    throw InputError(image_path.string() + ": not a readable image");
  }
  patchFromImage(image, image_path.string(), segment);
  return segment;
}

}  // namespace

std::vector<LabelledSegment> readSegmentDirectory(const std::string& directory) {
  const fs::path dir(directory);
  const fs::path index = dir / kSegmentIndexName;
  if (!fs::is_directory(dir)) {
    throw InputError(directory + ": no such segment directory");
  }
  std::ifstream in(index);
  if (!in) {
    throw InputError(index.string() + ": missing; a segment directory lists its segments there");
  }
  std::string line;
  if (!std::getline(in, line) || trim(line) != kSegmentIndexHeader) {
    throw InputError(index.string() + ":1: expected the header '" + kSegmentIndexHeader + "'");
  }
  std::vector<LabelledSegment> segments;
  for (int number = 2; std::getline(in, line); ++number) {
    if (trim(line).empty()) {
      continue;
    }
    segments.push_back(
        readSegment(dir, splitFields(line), index.string() + ":" + std::to_string(number)));
  }
  if (segments.empty()) {
    throw InputError(index.string() + ": lists no segments");
  }
  return segments;
}

void writeSegmentDirectory(const std::string& directory,
                           const std::vector<LabelledSegment>& segments) {
  const fs::path dir(directory);
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) {
    throw InputError(directory + ": cannot create directory (" + error.message() + ")");
  }
  std::ostringstream index;
  index << kSegmentIndexHeader << "\n";
  index.precision(9);
  std::size_t number = 0;
  for (const LabelledSegment& segment : segments) {
    if (!isPortableLabel(segment.label)) {
      throw InputError(segment.source + ": label '" + segment.label +
                       "' cannot be written to segments.csv (empty, or has a comma or quote)");
    }
    std::string stem = segment.label;
    for (char& c : stem) {
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') {
        c = '_';  // a label may hold characters a file name should not
      }
    }
    const std::string name = stem + "_" + std::to_string(number++) + ".png";
    const cv::Mat bgra = imageOf(segment);
    bool written = false;
    try {
      written = cv::imwrite((dir / name).string(), bgra);
    } catch (const cv::Exception&) {
      written = false;
    }
    if (!written) {
      throw InputError((dir / name).string() + ": cannot write image");
    }
    const Eigen::Vector3d& size = segment.attributes.size_m;
    index << name << "," << segment.label << "," << size.x() << "," << size.y() << "," << size.z()
          << "\n";
  }
  writeFileAtomically((dir / kSegmentIndexName).string(), index.str());
}

std::vector<std::uint8_t> encodeSegmentImage(const LabelledSegment& segment) {
  if (segment.bgr_patch.empty() || segment.bgr_patch.type() != CV_8UC3 ||
      segment.mask_patch.size() != segment.bgr_patch.size() ||
      segment.mask_patch.type() != CV_8UC1) {
    throw std::invalid_argument("encodeSegmentImage: " + segment.source +
                                ": needs a CV_8UC3 patch and a CV_8UC1 mask of its size");
  }
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(".png", imageOf(segment), bytes)) {
    throw std::runtime_error("encodeSegmentImage: " + segment.source + ": PNG encoding failed");
  }
  return bytes;
}

void decodeSegmentImage(const std::vector<std::uint8_t>& png, const std::string& where,
                        LabelledSegment& segment) {
  cv::Mat image;
  try {
    image = cv::imdecode(png, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw InputError(where + ": cannot decode the patch image (" + e.err + ")");
  }
  if (image.empty()) {
    throw InputError(where + ": the patch is not a readable image");
  }
  patchFromImage(image, where, segment);
}

}  // namespace anchorlab::classification
