#include <algorithm>
#include <filesystem>
#include <regex>

#include <opencv2/imgcodecs.hpp>

#include <anchorlab/cloud/frame_file_names.hpp>
#include <anchorlab/cloud/pcd_frame_file.hpp>
#include <anchorlab/cloud/pcd_sequence_source.hpp>
#include <anchorlab/common/error.hpp>

namespace anchorlab::cloud {
namespace {

namespace fs = std::filesystem;

std::string sizeText(int width, int height) {
  return std::to_string(width) + "×" + std::to_string(height);
}

std::string stemOf(const std::string& file) {
  return file.size() > 4 ? file.substr(0, file.size() - 4) : file;
}

// A PNG beside the cloud: empty when absent; "" or the reason it does not fit the cloud.
std::string readCompanionPng(const fs::path& path, int type, const cv::Size& size, cv::Mat& image) {
  image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  const std::string name = path.filename().string();
  if (image.empty()) {
    return name + " is not a readable PNG";
  }
  if (image.type() != type) {
    return name + " is not " +
           (type == CV_8UC3 ? "8-bit 3-channel colour" : "16-bit 1-channel depth");
  }
  if (image.size() != size) {
    return name + " is " + sizeText(image.cols, image.rows) + ", the cloud " +
           sizeText(size.width, size.height);
  }
  return {};
}

}  // namespace

PcdSequenceSource::PcdSequenceSource(std::string dir, Params params)
    : dir_(std::move(dir)), params_(params) {
  if (!(params_.fps > 0.0)) {
    throw InputError(dir_ + ": the frame rate must be > 0 Hz");
  }
  std::error_code error;
  if (!fs::is_directory(dir_, error)) {
    throw InputError(dir_ +
                     (fs::exists(dir_, error) ? ": not a directory" : ": no such directory"));
  }
  std::vector<std::string> pcd_files;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir_, error)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 4 && name.front() != '.' && name.compare(name.size() - 4, 4, ".pcd") == 0 &&
        entry.is_regular_file(error)) {
      pcd_files.push_back(name);
    }
  }
  if (error) {
    throw InputError(dir_ + ": cannot list the directory: " + error.message());
  }
  std::sort(pcd_files.begin(), pcd_files.end(), naturalLess);
  if (fs::exists(fs::path(dir_) / kCameraFileName, error)) {
    camera_ = readCameraFile((fs::path(dir_) / kCameraFileName).string());
    if (fs::exists(fs::path(dir_) / kIndexFileName, error)) {
      listRecording();
    } else {
      // An index lost or never written: the recording's own frame files, by their numbers.
      static const std::regex kFrameFile(R"(frame_\d+\.pcd)");
      std::vector<std::string> frames;
      std::copy_if(pcd_files.begin(), pcd_files.end(), std::back_inserter(frames),
                   [](const std::string& name) { return std::regex_match(name, kFrameFile); });
      if (camera_->fps > 0.0) {
        params_.fps = camera_->fps;
      }
      listPlainDirectory(frames);
      listing_warnings_.push_back((fs::path(dir_) / kIndexFileName).string() +
                                  ": missing; times from the " + time_rule_);
    }
  } else {
    listPlainDirectory(pcd_files);
  }
  if (entries_.empty()) {
    throw InputError(dir_ + ": no .pcd frames to play");
  }
  requireOnePlayable();
}

void PcdSequenceSource::listRecording() {
  const std::string index = (fs::path(dir_) / kIndexFileName).string();
  std::error_code error;
  for (const SequenceIndexEntry& row : readIndexFile(index, listing_warnings_)) {
    if (!fs::is_regular_file(fs::path(dir_) / row.file, error)) {
      listing_warnings_.push_back((fs::path(dir_) / row.file).string() +
                                  ": listed in frames.csv but missing, skipped");
      continue;
    }
    entries_.push_back({row.file, row.time_s});
  }
  time_rule_ = kIndexFileName;
}

void PcdSequenceSource::listPlainDirectory(const std::vector<std::string>& pcd_files) {
  const FileNameTimes times = timesFromFileNames(pcd_files, params_.fps);
  for (std::size_t i = 0; i < pcd_files.size(); ++i) {
    entries_.push_back({pcd_files[i], times.time_s[i]});
  }
  time_rule_ = times.rule;
}

void PcdSequenceSource::requireOnePlayable() const {
  std::size_t unorganized = 0;
  std::string first_problem, first_unorganized;
  for (const Entry& entry : entries_) {
    const PcdFileCheck check = checkPcdFrameFile((fs::path(dir_) / entry.file).string());
    if (check.problem.empty()) {
      return;
    }
    if (check.unorganized) {
      ++unorganized;
      if (first_unorganized.empty()) {
        first_unorganized = entry.file + " is " + sizeText(check.width, check.height);
      }
    }
    if (first_problem.empty()) {
      first_problem = entry.file + ": " + check.problem;
    }
  }
  if (unorganized == entries_.size()) {
    throw InputError(dir_ +
                     ": the .pcd files hold unorganized clouds (height 1: " + first_unorganized +
                     "); a sequence needs organized clouds (width × height, as a depth camera "
                     "gives them)");
  }
  throw InputError(dir_ + ": no playable frame among " + std::to_string(entries_.size()) +
                   " .pcd files (" + first_problem + ")");
}

void PcdSequenceSource::rewind() {
  next_ = 0;
  played_in_pass_ = 0;
  warnings_.clear();
}

bool PcdSequenceSource::next(sensing::RgbdFrame& frame) {
  warnings_.clear();
  if (next_ == 0) {
    warnings_ = listing_warnings_;
  }
  while (next_ < entries_.size()) {
    const Entry& entry = entries_[next_++];
    const std::string problem = readEntry(entry, frame);
    if (problem.empty()) {
      ++played_in_pass_;
      return true;
    }
    warnings_.push_back((fs::path(dir_) / entry.file).string() + ": " + problem + ", skipped");
  }
  if (played_in_pass_ == 0) {
    throw InputError(dir_ + ": no playable frame among " + std::to_string(entries_.size()) +
                     " .pcd files" +
                     (warnings_.empty() ? std::string() : " (first: " + warnings_.front() + ")"));
  }
  return false;
}

std::string PcdSequenceSource::readEntry(const Entry& entry, sensing::RgbdFrame& frame) {
  // Fresh images every frame: a consumer may still hold the last frame's (cv::Mat shares).
  cv::Mat points, bgr;
  const fs::path pcd = fs::path(dir_) / entry.file;
  const std::string problem = readPcdFrame(pcd.string(), points, bgr);
  if (!problem.empty()) {
    return problem;
  }
  sensing::RgbdFrame out;
  out.time_s = entry.time_s;
  if (!camera_) {
    if (!estimate_ || estimate_->intrinsics.width != points.cols ||
        estimate_->intrinsics.height != points.rows) {
      estimate_ = estimateIntrinsics(points);
      if (!estimate_->ok) {
        warnings_.push_back(pcd.string() + ": too few valid points (" +
                            std::to_string(estimate_->valid_points) +
                            ") to estimate the intrinsics; left unknown");
      }
    }
    if (estimate_->ok) {
      out.intrinsics = estimate_->intrinsics;
    }
    out.depth_mm = depthFromPoints(points);
    out.bgr = bgr;
    out.points = points;
    frame = std::move(out);
    return {};
  }
  const sensing::CameraIntrinsics& k = camera_->intrinsics;
  if (points.cols != k.width || points.rows != k.height) {
    return "the cloud is " + sizeText(points.cols, points.rows) + ", camera.yaml says " +
           sizeText(k.width, k.height);
  }
  const std::string stem = stemOf(entry.file);
  const fs::path colour = fs::path(dir_) / (stem + ".png");
  const fs::path depth = fs::path(dir_) / (stem + "_depth.png");
  std::error_code error;
  if (fs::exists(colour, error)) {
    const std::string bad = readCompanionPng(colour, CV_8UC3, points.size(), out.bgr);
    if (!bad.empty()) {
      return bad;
    }
  } else {
    warnings_.push_back(colour.string() + ": missing; colour from the cloud");
    out.bgr = bgr;
  }
  if (fs::exists(depth, error)) {
    const std::string bad = readCompanionPng(depth, CV_16UC1, points.size(), out.depth_mm);
    if (!bad.empty()) {
      return bad;
    }
  } else {
    warnings_.push_back(depth.string() + ": missing; depth from the cloud");
    out.depth_mm = depthFromPoints(points);
  }
  out.points = points;
  out.intrinsics = k;
  out.camera_to_target = camera_->camera_to_target;
  out.target_frame = camera_->target_frame;
  frame = std::move(out);
  return {};
}

}  // namespace anchorlab::cloud
