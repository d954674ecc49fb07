#pragma once

#include <string>
#include <vector>

namespace anchorlab::cloud {

/// Natural order of file names: runs of digits compare by their value ("frame_9" before
/// "frame_10"), the rest character by character.
bool naturalLess(const std::string& a, const std::string& b);

/// Stream times of a sorted list of frame files and the rule that gave them.
struct FileNameTimes {
  /// Seconds from the first file's time, one per name, strictly increasing.
  std::vector<double> time_s;
  /// How they were found, for messages: e.g. "date-time in the file names",
  /// "nanosecond stamps in the file names", "frame numbers at 30 fps".
  std::string rule;
};

/// Times of frames from their file names (extension ignored), by the first rule that reads every
/// name and gives strictly increasing times:
/// 1. an ISO 8601 basic date-time `YYYYMMDDTHHMMSS[.ffffff]`, as PCL's OpenNI recorders write
///    it (`frame_20120101T101010.123456.pcd`);
/// 2. seconds with a fraction, the last `S.F` in the name (`1350000000.123456789.pcd`, as
///    pcl_ros's pointcloud_to_pcd writes it);
/// 3. the last run of digits, read by its size in the first name: ≥ 10^17 nanoseconds,
///    ≥ 10^14 microseconds, ≥ 10^11 milliseconds, ≥ 10^9 seconds (stamps since 1970),
///    anything smaller a frame number at `fps` (gaps in the numbering keep their time);
/// 4. otherwise the position in the list at `fps`.
/// `fps` must be > 0.
FileNameTimes timesFromFileNames(const std::vector<std::string>& names, double fps);

}  // namespace anchorlab::cloud
