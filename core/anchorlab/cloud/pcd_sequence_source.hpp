#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <anchorlab/cloud/intrinsics_estimate.hpp>
#include <anchorlab/cloud/sequence_layout.hpp>
#include <anchorlab/sensing/frame_source.hpp>

namespace anchorlab::cloud {

/// Plays a directory of organized point clouds as RGB-D frames (README "Recorded sequences"):
///
/// - a **recording** (a `camera.yaml` of PcdSequenceWriter's format): the frames of
///   `frames.csv` with their times; colour from `frame_N.png`, depth from `frame_N_depth.png`
///   (from the cloud when the PNG is missing, with a warning), intrinsics, camera_to_target and
///   target frame from camera.yaml. Without frames.csv, its `frame_N.pcd` files at camera.yaml's
///   fps (else Params::fps);
/// - any other directory of organized XYZRGB or XYZRGBA `.pcd` files (as PCL's OpenNI grabber,
///   pcl_ros or PCL's test data write them), in natural file-name order: colour from the
///   cloud, depth from its z, time from the file names (timesFromFileNames) or else
///   Params::fps, intrinsics estimated from the cloud (estimateIntrinsics; once per image size),
///   camera_to_target the identity and target frame "camera". The PCD sensor origin and
///   orientation are ignored: the points are taken as given in the optical frame.
///
/// A frame that cannot be played (truncated or corrupt file, missing file, wrong fields,
/// unorganized cloud, a PNG of another size or type than the cloud, a cloud of another size than
/// camera.yaml's) is skipped, with a line in warnings() naming the file.
class PcdSequenceSource : public sensing::FrameSource {
 public:
  struct Params {
    /// Frame rate for file names that carry no time (and recordings whose camera.yaml has fps
    /// 0 and no frames.csv), Hz; must be > 0.
    double fps = 30.0;
  };

  /// Lists `dir` and checks the headers until one frame is playable. Throws InputError naming
  /// `dir` when it is no directory, holds no `.pcd` file, or none of them can be played (a
  /// directory of unorganized clouds says so), and naming camera.yaml or frames.csv when they
  /// are malformed.
  PcdSequenceSource(std::string dir, Params params);
  explicit PcdSequenceSource(std::string dir) : PcdSequenceSource(std::move(dir), Params{}) {}

  std::string kind() const override { return "sequence"; }
  std::string name() const override { return dir_; }
  /// The frames listed (some may turn out unplayable and be skipped).
  std::size_t frameCount() const override { return entries_.size(); }
  /// The next playable frame. The first call of a pass also reports the listing's warnings
  /// (bad frames.csv rows, listed files that are missing). Throws InputError naming the
  /// directory when a whole pass finds no playable frame.
  bool next(sensing::RgbdFrame& frame) override;
  void rewind() override;
  const std::vector<std::string>& warnings() const override { return warnings_; }

  /// True for a recording (camera.yaml present), false for a plain PCD directory.
  bool isRecording() const { return camera_.has_value(); }
  /// Where the frame times come from: "frames.csv", or a rule of timesFromFileNames.
  const std::string& timeRule() const { return time_rule_; }
  /// The estimate behind the intrinsics of the last frame of a plain PCD directory (empty for
  /// a recording, or before the first frame).
  const std::optional<IntrinsicsEstimate>& intrinsicsEstimate() const { return estimate_; }

 private:
  struct Entry {
    std::string file;  // file name inside dir_
    double time_s = 0.0;
  };

  void listRecording();
  void listPlainDirectory(const std::vector<std::string>& pcd_files);
  void requireOnePlayable() const;
  // Reads entry `index` into `frame`; "" or the reason it is skipped (without the file name).
  std::string readEntry(const Entry& entry, sensing::RgbdFrame& frame);

  std::string dir_;
  Params params_;
  std::optional<SequenceCamera> camera_;
  std::vector<Entry> entries_;
  std::vector<std::string> listing_warnings_;
  std::string time_rule_;
  std::optional<IntrinsicsEstimate> estimate_;
  std::size_t next_ = 0;
  std::size_t played_in_pass_ = 0;
  std::vector<std::string> warnings_;
};

}  // namespace anchorlab::cloud
