#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <anchorlab/sensing/camera_intrinsics.hpp>

#include <Eigen/Geometry>

namespace anchorlab::cloud {

/// The files of a recorded sequence directory (README "Recorded sequences"): per frame
/// `frame_000123.pcd` (organized XYZRGBA, binary compressed), `frame_000123.png` (colour) and
/// `frame_000123_depth.png` (16-bit, mm); `camera.yaml` (the camera); `frames.csv` (the index).
inline constexpr const char* kCameraFileName = "camera.yaml";
inline constexpr const char* kIndexFileName = "frames.csv";
/// The `format` value of camera.yaml that marks a directory as an anchorlab sequence.
inline constexpr const char* kSequenceFormat = "anchorlab-pcd-sequence";
/// The camera.yaml `version` this build writes and the newest it reads.
inline constexpr int kSequenceVersion = 1;

/// What camera.yaml holds: one camera for the whole sequence.
struct SequenceCamera {
  /// Intrinsics of the stream every image and cloud is registered to, pixels.
  sensing::CameraIntrinsics intrinsics;
  /// Optical frame → `target_frame`, as in sensing::RgbdFrame.
  Eigen::Isometry3d camera_to_target = Eigen::Isometry3d::Identity();
  std::string target_frame = "camera";
  /// Nominal frame rate, Hz (0: unknown); the times themselves are in frames.csv.
  double fps = 0.0;
  /// What was recorded ("builtin:shell-game", a scenario file, …).
  std::string source;
};

/// One row of frames.csv: the frame's number, its stream time (s) and its PCD file name.
struct SequenceIndexEntry {
  std::size_t index = 0;
  double time_s = 0.0;
  std::string file;
};

/// "frame_000123": the stem of frame `index`'s files.
std::string frameStem(std::size_t index);

/// camera.yaml's text: every number in the shortest form that reads back bit for bit.
std::string cameraFileText(const SequenceCamera& camera);
/// Reads camera.yaml. Throws InputError naming the file and the field that is missing or wrong.
SequenceCamera readCameraFile(const std::string& path);
/// True when `path` is a camera.yaml with `format: anchorlab-pcd-sequence` (never throws).
bool isSequenceCameraFile(const std::string& path);

/// The header line of frames.csv, with its line end.
std::string indexHeaderLine();
/// One row of frames.csv, with its line end.
std::string indexLine(const SequenceIndexEntry& entry);
/// Reads frames.csv. A row that is not `index,time_s,file` and a last row without its line end
/// (a write cut short) are left out, each with a line in `warnings` naming the file and line.
/// Throws InputError when the file cannot be opened or its header is wrong.
std::vector<SequenceIndexEntry> readIndexFile(const std::string& path,
                                              std::vector<std::string>& warnings);

}  // namespace anchorlab::cloud
