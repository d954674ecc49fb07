#pragma once

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <optional>
#include <string>

#include <anchorlab/cloud/sequence_layout.hpp>
#include <anchorlab/sensing/rgbd_frame.hpp>

namespace anchorlab::cloud {

/// Writes RGB-D frames as a recorded sequence directory in PCL's and OpenCV's own formats
/// (README "Recorded sequences"): per frame `frame_000123.pcd` (organized XYZRGBA, binary
/// compressed, sensor origin and orientation left at PCL's defaults, so the points stay in the
/// optical frame), `frame_000123.png` (colour) and `frame_000123_depth.png` (16-bit, mm); once
/// `camera.yaml`; and `frames.csv`, the index of frame, stream time and file.
///
/// Every file is written to a temporary name and renamed into place, and a frame enters
/// frames.csv only after its three files are complete, so a killed recording leaves complete
/// frames only. PcdSequenceSource plays the result.
class PcdSequenceWriter {
 public:
  struct Params {
    /// What is recorded, kept in camera.yaml's `source` ("builtin:shell-game", a file, …).
    std::string source;
    /// Nominal frame rate kept in camera.yaml, Hz (0: unknown).
    double fps = 0.0;
    /// Write into a non-empty directory that is not an anchorlab sequence. Either way only the
    /// sequence's own files (frame_NNNNNN.pcd/.png/_depth.png, camera.yaml, frames.csv) of an
    /// earlier recording are removed; other files stay.
    bool force = false;
  };

  /// Creates `dir` (and its parents) when absent. A directory that already holds an anchorlab
  /// sequence is overwritten. Throws InputError naming `dir` when it cannot be created or
  /// written, or when it is not empty, not a sequence, and `params.force` is false.
  PcdSequenceWriter(std::string dir, Params params);

  /// Appends `frame` (needs CV_8UC3 colour and CV_32FC3 points of one size; depth is derived
  /// from the points' z when empty) and returns the bytes it added. The first frame fixes the
  /// camera (intrinsics, camera_to_target, target frame): a later frame with another one throws
  /// InputError, as does a failed write (naming the file) or an image of the wrong type.
  std::uint64_t write(const sensing::RgbdFrame& frame);

  const std::string& directory() const { return dir_; }
  /// Frames written so far.
  std::size_t frameCount() const { return frames_; }
  /// Bytes of every file written so far (camera.yaml and frames.csv included).
  std::uint64_t byteCount() const { return bytes_; }

  /// True when `dir` holds a camera.yaml of an anchorlab sequence.
  static bool isSequenceDirectory(const std::string& dir);

 private:
  void start(const sensing::RgbdFrame& frame);
  std::uint64_t writeFile(const std::string& name, const std::string& content);

  std::string dir_;
  Params params_;
  std::optional<SequenceCamera> camera_;
  std::ofstream index_;
  std::size_t frames_ = 0;
  std::uint64_t bytes_ = 0;
};

}  // namespace anchorlab::cloud
