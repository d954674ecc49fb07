// Fuzzes playing a rosbag in kinect2_bridge layout (ros::RosbagSource): opening it (Debian's
// rosbag_storage reads the header, index and chunks), then every frame. A bag that cannot be
// read is InputError naming the file; a frame that cannot be read is a warning. Anything else
// is a finding.
#include <anchorlab/ros/rosbag_source.hpp>
#include <anchorlab/sensing/rgbd_frame.hpp>

#include "fuzz_support.hpp"
#include "temp_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = anchorlab::fuzz::scratchFile("fuzzed.bag", anchorlab::fuzz::text(data, size));
  anchorlab::fuzz::refusesOnlyClearly([&] {
    anchorlab::ros::Kinect2Topics topics;
    topics.resolution = "sd";
    anchorlab::ros::RosbagSource source(path, topics);
    anchorlab::sensing::RgbdFrame frame;
    for (int frames = 0; frames < 64 && source.next(frame); ++frames) {
    }
  });
  return 0;
}
