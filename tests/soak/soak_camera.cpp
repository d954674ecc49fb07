// The soak's camera (tests/soak/soak.sh): generated shell games one after another (seeds from
// --seed on, sim::GeneratedGamesSource) published on kinect2_bridge's topics in real time, as
// the bridge would, with the camera's pose on /tf_static, until SIGINT / SIGTERM. Prints, once
// a minute, the frames published.
//
//   anchorlab_soak_camera [--seed N] [--rate HZ]
#include <algorithm>
#include <atomic>
#include <cmath>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_msgs/TFMessage.h>

#include <anchorlab/ros/camera_pose.hpp>
#include <anchorlab/ros/kinect2_messages.hpp>
#include <anchorlab/ros/kinect2_topics.hpp>
#include <anchorlab/ros/ros_process.hpp>
#include <anchorlab/sim/generated_games_source.hpp>

namespace {

std::atomic<bool> g_stop{false};

void onSignal(int /*signal*/) {
  g_stop = true;
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t seed = 1000;
  double rate_hz = 15.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string option = argv[i];
    if (option == "--seed") {
      seed = std::strtoull(argv[i + 1], nullptr, 10);
    } else if (option == "--rate") {
      rate_hz = std::strtod(argv[i + 1], nullptr);
    } else {
      std::fprintf(stderr, "usage: anchorlab_soak_camera [--seed N] [--rate HZ]\n");
      return 2;
    }
  }
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  anchorlab::ros::initRosOnce();
  ::ros::NodeHandle nh;
  const anchorlab::ros::Kinect2Topics topics;
  const char* frame_id = "kinect2_rgb_optical_frame";
  ::ros::Publisher points = nh.advertise<sensor_msgs::PointCloud2>(topics.points(), 2);
  ::ros::Publisher color = nh.advertise<sensor_msgs::Image>(topics.color(), 2);
  ::ros::Publisher depth = nh.advertise<sensor_msgs::Image>(topics.depth(), 2);
  ::ros::Publisher info = nh.advertise<sensor_msgs::CameraInfo>(topics.cameraInfo(), 2);
  ::ros::Publisher pose = nh.advertise<tf2_msgs::TFMessage>(
      anchorlab::ros::Kinect2Topics::kTfStatic, 1, true);

  anchorlab::sim::GeneratedGamesSource games(seed);
  anchorlab::sensing::RgbdFrame frame;
  const auto start = std::chrono::steady_clock::now();
  auto minute = start;
  std::size_t published = 0;
  std::size_t in_minute = 0;
  bool posed = false;
  // The simulator renders at 30 Hz; frames between two published ones are skipped unrendered.
  const int every = std::max(1, static_cast<int>(std::lround(30.0 / rate_hz)));
  while (!g_stop && ::ros::ok() && games.next(frame)) {
    for (int i = 1; i < every; ++i) {
      games.skip();
    }
    // Real time: a frame goes out when its stream time comes.
    std::this_thread::sleep_until(start + std::chrono::duration_cast<std::chrono::nanoseconds>(
                                              std::chrono::duration<double>(frame.time_s)));
    if (!posed) {
      pose.publish(anchorlab::ros::cameraPoseMessage(frame, ::ros::Time::now(), frame_id));
      posed = true;
    }
    const anchorlab::ros::Kinect2Messages m =
        anchorlab::ros::toMessages(frame, ::ros::Time(1700000000.0 + frame.time_s), frame_id);
    color.publish(m.color);
    depth.publish(m.depth);
    info.publish(m.info);
    points.publish(m.points);
    ++published;
    ++in_minute;
    const auto now = std::chrono::steady_clock::now();
    if (now - minute >= std::chrono::minutes(1)) {
      std::printf("anchorlab_soak_camera: %.0f s: %zu frames published (%zu this minute), game "
                  "seed %llu\n",
                  std::chrono::duration<double>(now - start).count(), published, in_minute,
                  static_cast<unsigned long long>(games.seed()));
      std::fflush(stdout);
      minute = now;
      in_minute = 0;
    }
  }
  std::printf("anchorlab_soak_camera: %zu frames published\n", published);
  return 0;
}
