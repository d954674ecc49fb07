// Writes the seeds of the frame-reading fuzz corpora from a real Kinect frame
// (tests/data/pcl/milk_cartoon_all_small_clorox.pcd), cropped to 16 × 12 so each input is small:
// the crop as PCD in PCL's three encodings (pcd_frame), the camera.yaml and frames.csv of a
// two-frame recorded sequence of it (sequence_files), and that sequence as a kinect2_bridge bag,
// plain and LZ4-compressed (rosbag). Usage: anchorlab_fuzz_frame_seeds SOURCE_DIR CORPUS_DIR.
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <opencv2/core.hpp>

#include <anchorlab/cloud/pcd_frame_file.hpp>
#include <anchorlab/cloud/pcd_sequence_source.hpp>
#include <anchorlab/cloud/pcd_sequence_writer.hpp>
#include <anchorlab/ros/bag_export.hpp>

using namespace anchorlab;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << bytes;
}

// An uncompressed PCD of the crop, by hand (PCL's ascii and binary layouts), with `rgb` packed
// as PCL packs it.
std::string pcdText(const cv::Mat& points, const cv::Mat& bgr, bool binary, int height) {
  const int width = points.cols * points.rows / height;
  std::ostringstream out;
  out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z rgb\n"
      << "SIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\nWIDTH " << width << "\nHEIGHT " << height
      << "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << width * height << "\nDATA "
      << (binary ? "binary" : "ascii") << "\n";
  for (int r = 0; r < points.rows; ++r) {
    for (int c = 0; c < points.cols; ++c) {
      const cv::Vec3f p = points.at<cv::Vec3f>(r, c);
      const cv::Vec3b colour = bgr.at<cv::Vec3b>(r, c);
      const std::uint32_t rgb = (std::uint32_t{colour[2]} << 16) | (std::uint32_t{colour[1]} << 8) | colour[0];
      if (binary) {
        out.write(reinterpret_cast<const char*>(&p[0]), 12);
        out.write(reinterpret_cast<const char*>(&rgb), 4);
      } else {
        out << p[0] << ' ' << p[1] << ' ' << p[2] << ' ' << rgb << '\n';
      }
    }
  }
  return out.str();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: anchorlab_fuzz_frame_seeds SOURCE_DIR CORPUS_DIR\n");
    return 2;
  }
  const fs::path source = argv[1];
  const fs::path corpus = argv[2];
  cv::Mat points;
  cv::Mat bgr;
  const std::string problem = cloud::readPcdFrame(
      (source / "tests/data/pcl/milk_cartoon_all_small_clorox.pcd").string(), points, bgr);
  if (!problem.empty()) {
    std::fprintf(stderr, "anchorlab_fuzz_frame_seeds: %s\n", problem.c_str());
    return 1;
  }
  const cv::Rect crop(300, 240, 16, 12);  // on the table, in front of the carton
  sensing::RgbdFrame frame;
  frame.points = points(crop).clone();
  frame.bgr = bgr(crop).clone();
  frame.intrinsics = {16, 12, 525.0 / 40, 525.0 / 40, 7.5, 5.5};

  write(corpus / "pcd_frame" / "crop-ascii.pcd", pcdText(frame.points, frame.bgr, false, 12));
  write(corpus / "pcd_frame" / "crop-binary.pcd", pcdText(frame.points, frame.bgr, true, 12));
  write(corpus / "pcd_frame" / "crop-unorganized.pcd", pcdText(frame.points, frame.bgr, false, 1));

  const fs::path scratch = fs::temp_directory_path() / "anchorlab-frame-seeds";
  fs::remove_all(scratch);
  {
    cloud::PcdSequenceWriter writer((scratch / "sequence").string(), {"milk-crop", 30.0, false});
    writer.write(frame);
    frame.time_s = 1.0 / 30;
    writer.write(frame);
  }
  write(corpus / "pcd_frame" / "crop-binary-compressed.pcd",
        slurp(scratch / "sequence" / "frame_000000.pcd"));
  write(corpus / "sequence_files" / "milk-crop.txt",
        slurp(scratch / "sequence" / cloud::kCameraFileName) + "\n%%%%\n" +
            slurp(scratch / "sequence" / cloud::kIndexFileName));
  for (const bool compress : {false, true}) {
    cloud::PcdSequenceSource frames((scratch / "sequence").string());
    ros::BagExportParams params;
    params.topics.resolution = "sd";
    params.compress = compress;
    const fs::path bag = scratch / (compress ? "lz4.bag" : "plain.bag");
    ros::exportBag(frames, bag.string(), params);
    write(corpus / "rosbag" / bag.filename(), slurp(bag));
  }
  fs::remove_all(scratch);
  return 0;
}
