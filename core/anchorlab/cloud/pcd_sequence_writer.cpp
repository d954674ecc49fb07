#include <algorithm>
#include <filesystem>
#include <regex>
#include <sstream>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>

#include <anchorlab/cloud/organized_cloud.hpp>
#include <anchorlab/cloud/pcd_frame_file.hpp>
#include <anchorlab/cloud/pcd_sequence_writer.hpp>
#include <anchorlab/common/atomic_file.hpp>
#include <anchorlab/common/error.hpp>

namespace anchorlab::cloud {
namespace {

namespace fs = std::filesystem;

// The files a recording owns, and the temporaries writeFileAtomically leaves when killed.
bool isSequenceFile(const std::string& name) {
  static const std::regex kOwn(
      R"(\.?(frame_\d{6,}(\.pcd|\.png|_depth\.png)|camera\.yaml|frames\.csv)(\.tmp\d+)?)");
  return std::regex_match(name, kOwn);
}

std::string encodePng(const cv::Mat& image, const std::string& path) {
  std::vector<unsigned char> buffer;
  if (!cv::imencode(".png", image, buffer)) {
    throw InputError(path + ": cannot encode the image as PNG");
  }
  return std::string(buffer.begin(), buffer.end());
}

bool sameCamera(const SequenceCamera& a, const sensing::RgbdFrame& frame) {
  const sensing::CameraIntrinsics& k = frame.intrinsics;
  const sensing::CameraIntrinsics& l = a.intrinsics;
  return k.width == l.width && k.height == l.height && k.fx == l.fx && k.fy == l.fy &&
         k.cx == l.cx && k.cy == l.cy && a.target_frame == frame.target_frame &&
         a.camera_to_target.matrix() == frame.camera_to_target.matrix();
}

}  // namespace

PcdSequenceWriter::PcdSequenceWriter(std::string dir, Params params)
    : dir_(std::move(dir)), params_(std::move(params)) {
  std::error_code error;
  if (fs::exists(dir_, error) && !fs::is_directory(dir_, error)) {
    throw InputError(dir_ + ": exists and is not a directory");
  }
  fs::create_directories(dir_, error);
  if (error) {
    throw InputError(dir_ + ": cannot create the directory: " + error.message());
  }
  std::vector<fs::path> own;
  bool foreign = false;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir_, error)) {
    if (isSequenceFile(entry.path().filename().string()) && entry.is_regular_file()) {
      own.push_back(entry.path());
    } else {
      foreign = true;
    }
  }
  if (error) {
    throw InputError(dir_ + ": cannot list the directory: " + error.message());
  }
  if ((foreign || !own.empty()) && !isSequenceDirectory(dir_) && !params_.force) {
    throw InputError(dir_ +
                     ": not empty and not an anchorlab sequence (no camera.yaml of one); "
                     "refusing to write into it");
  }
  // Frames.csv goes first, so an interrupted clean-up never leaves an index of missing frames.
  std::sort(own.begin(), own.end(), [](const fs::path& a, const fs::path& b) {
    return (a.filename() == kIndexFileName) > (b.filename() == kIndexFileName);
  });
  for (const fs::path& path : own) {
    if (path.filename() != kCameraFileName) {
      fs::remove(path, error);
    }
    if (error) {
      throw InputError(path.string() +
                       ": cannot remove the earlier recording's file: " + error.message());
    }
  }
}

bool PcdSequenceWriter::isSequenceDirectory(const std::string& dir) {
  return isSequenceCameraFile((fs::path(dir) / kCameraFileName).string());
}

std::uint64_t PcdSequenceWriter::writeFile(const std::string& name, const std::string& content) {
  writeFileAtomically((fs::path(dir_) / name).string(), content);
  return content.size();
}

void PcdSequenceWriter::start(const sensing::RgbdFrame& frame) {
  SequenceCamera camera;
  camera.intrinsics = frame.intrinsics;
  camera.camera_to_target = frame.camera_to_target;
  camera.target_frame = frame.target_frame;
  camera.fps = params_.fps;
  camera.source = params_.source;
  if (camera.intrinsics.width != frame.bgr.cols || camera.intrinsics.height != frame.bgr.rows) {
    throw InputError(dir_ + ": frame intrinsics are for " +
                     std::to_string(camera.intrinsics.width) + "×" +
                     std::to_string(camera.intrinsics.height) + ", the images are " +
                     std::to_string(frame.bgr.cols) + "×" + std::to_string(frame.bgr.rows));
  }
  bytes_ += writeFile(kCameraFileName, cameraFileText(camera));
  const std::string header = indexHeaderLine();
  bytes_ += writeFile(kIndexFileName, header);
  index_.open(fs::path(dir_) / kIndexFileName, std::ios::binary | std::ios::app);
  if (!index_) {
    throw InputError((fs::path(dir_) / kIndexFileName).string() + ": cannot open for appending");
  }
  camera_ = camera;
}

std::uint64_t PcdSequenceWriter::write(const sensing::RgbdFrame& frame) {
  const std::string stem = frameStem(frames_);
  const std::string where = (fs::path(dir_) / stem).string();
  if (frame.bgr.type() != CV_8UC3 || frame.points.type() != CV_32FC3 ||
      frame.bgr.size() != frame.points.size() || frame.bgr.empty()) {
    throw InputError(where + ": a frame needs CV_8UC3 colour and CV_32FC3 points of one size");
  }
  if (!frame.depth_mm.empty() &&
      (frame.depth_mm.type() != CV_16UC1 || frame.depth_mm.size() != frame.bgr.size())) {
    throw InputError(where + ": depth must be CV_16UC1 of the colour image's size");
  }
  if (!camera_) {
    start(frame);
  } else if (!sameCamera(*camera_, frame)) {
    throw InputError(where +
                     ": the camera (intrinsics or camera_to_target) differs from the "
                     "first frame's; a sequence holds one camera");
  }
  std::uint64_t bytes = 0;
  // Images first, the cloud last: a frame is in frames.csv only once all three are complete.
  bytes += writeFile(stem + ".png", encodePng(frame.bgr, where + ".png"));
  bytes +=
      writeFile(stem + "_depth.png",
                encodePng(frame.depth_mm.empty() ? depthFromPoints(frame.points) : frame.depth_mm,
                          where + "_depth.png"));
  pcl::PCLPointCloud2 message;
  pcl::toPCLPointCloud2(*toOrganizedCloud(frame.bgr, frame.points), message);
  std::ostringstream pcd;
  if (pcl::PCDWriter().writeBinaryCompressed(pcd, message) != 0) {
    throw InputError(where + ".pcd: PCL could not write the cloud");
  }
  bytes += writeFile(stem + ".pcd", pcd.str());
  const std::string line = indexLine({frames_, frame.time_s, stem + ".pcd"});
  // One small write and a flush: the row reaches the file whole or, when killed, not at all.
  index_.write(line.data(), static_cast<std::streamsize>(line.size()));
  index_.flush();
  if (!index_) {
    throw InputError((fs::path(dir_) / kIndexFileName).string() + ": write failed");
  }
  bytes += line.size();
  bytes_ += bytes;
  ++frames_;
  return bytes;
}

}  // namespace anchorlab::cloud
