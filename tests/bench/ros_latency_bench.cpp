// End-to-end latency of `anchorlab ros`: from a kinect2_bridge frame's stamp to the node's
// markers for it arriving back, with the node as a process of its own on a real roscore on a
// free loopback port, fed qHD frames of the shell game at 15 Hz (kinect2_bridge's qHD rate) and
// at 30 Hz (the Kinect2's own rate).
// Prints the median and the 99th percentile per configuration, and the share of frames whose
// markers came (the node keeps only the newest two frames when it falls behind).
#include <algorithm>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>

#include <benchmark/benchmark.h>

#include <anchorlab/ros/ros_process.hpp>
#include <anchorlab/sim/builtin_scenarios.hpp>
#include <anchorlab/sim/scenario_frame_source.hpp>

#include "child_process.hpp"
#include "node_test_support.hpp"
#include "ros_master.hpp"

namespace anchorlab::ros {
namespace {

/// The master, the frames and the latencies seen, shared by the benchmarks of the process (ROS
/// reads the master's address once per process).
struct Rig {
  Rig() {
    dir = std::filesystem::temp_directory_path() /
          ("anchorlab-ros-latency-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const int port = test::useLoopbackMaster(dir);
    roscore = std::make_unique<test::ChildProcess>(
        std::vector<std::string>{"roscore", "-p", std::to_string(port)},
        (dir / "ros.log").string());
    initRosOnce();
    test::waitFor([] { return ::ros::master::check(); }, 30);
    spinner = std::make_unique<::ros::AsyncSpinner>(1);
    spinner->start();
    camera = std::make_unique<test::CameraPublisher>();
    // Two seconds of the shell game at 15 Hz, played forth and back (frame(i)): looped, the
    // scene jumped back every two seconds, which a camera never shows, and every jump made new
    // anchors and hid the old ones.
    sim::ScenarioFrameSource source(sim::resolveScenario("shell-game"), std::nullopt);
    sensing::RgbdFrame frame;
    for (int i = 0; source.next(frame) && frame.time_s < 2.0; ++i) {
      if (i % 2 == 0) {
        frames.push_back(frame);
      }
    }
  }
  ~Rig() {
    spinner->stop();
    roscore.reset();
    std::filesystem::remove_all(dir);
  }

  /// The i-th frame sent: forth through the frames, then back, and so on.
  const sensing::RgbdFrame& frame(std::size_t i) const {
    const std::size_t n = frames.size();
    const std::size_t k = n < 2 ? 0 : i % (2 * n - 2);
    return frames[k < n ? k : 2 * n - 2 - k];
  }

  void listen(const std::string& ns) {
    ::ros::NodeHandle nh;
    const boost::function<void(const visualization_msgs::MarkerArray::ConstPtr&)> on_markers =
        [this](const visualization_msgs::MarkerArray::ConstPtr& m) {
          if (m->markers.empty()) {
            return;
          }
          const double latency_s = (::ros::Time::now() - m->markers.front().header.stamp).toSec();
          const std::lock_guard<std::mutex> lock(mutex);
          latencies_s[m->markers.front().header.stamp] = latency_s;
        };
    markers = nh.subscribe<visualization_msgs::MarkerArray>(ns + "/markers", 64, on_markers);
  }

  std::filesystem::path dir;
  std::unique_ptr<test::ChildProcess> roscore;
  std::unique_ptr<::ros::AsyncSpinner> spinner;
  std::unique_ptr<test::CameraPublisher> camera;
  std::vector<sensing::RgbdFrame> frames;
  ::ros::Subscriber markers;
  std::mutex mutex;
  std::map<::ros::Time, double> latencies_s;
};

Rig& rig() {
  static Rig instance;
  return instance;
}

/// Arg 0: anchoring alone (--no-reasoning); arg N > 0: with the shell-game reasoner at N
/// particles.
void BM_StampToMarkers(benchmark::State& state) {
  Rig& r = rig();
  const int particles = static_cast<int>(state.range(0));
  const auto rate_hz = static_cast<double>(state.range(1));
  const std::string ns = "/bench_" + std::to_string(particles);
  std::vector<std::string> argv = {ANCHORLAB_BINARY, "ros", "--namespace", ns};
  if (particles == 0) {
    argv.emplace_back("--no-reasoning");
  } else {
    argv.insert(argv.end(), {"--particles", std::to_string(particles)});
  }
  test::ChildProcess node(argv, (r.dir / ("node" + ns.substr(1) + ".log")).string());
  r.listen(ns);
  if (!test::waitFor(
          [&] { return r.camera->subscribers() > 0 && r.markers.getNumPublishers() > 0; }, 60)) {
    state.SkipWithError("the node did not start");
    return;
  }
  // One second of warm-up: the first frames load models and fill caches.
  auto due = std::chrono::steady_clock::now();
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / rate_hz));
  for (std::size_t i = 0; i < static_cast<std::size_t>(rate_hz); ++i) {
    r.camera->publish(r.frame(i), ::ros::Time::now());
    std::this_thread::sleep_until(due += period);
  }
  std::this_thread::sleep_for(std::chrono::seconds(2));
  {
    const std::lock_guard<std::mutex> lock(r.mutex);
    r.latencies_s.clear();
  }
  std::size_t sent = 0;
  due = std::chrono::steady_clock::now();
  for (auto _ : state) {
    r.camera->publish(r.frame(sent), ::ros::Time::now());
    ++sent;
    std::this_thread::sleep_until(due += period);
  }
  // The last frames' markers are still on their way.
  std::this_thread::sleep_for(std::chrono::seconds(2));
  std::vector<double> latencies_ms;
  {
    const std::lock_guard<std::mutex> lock(r.mutex);
    for (const auto& [stamp, latency_s] : r.latencies_s) {
      latencies_ms.push_back(latency_s * 1000.0);
    }
  }
  node.stop();
  if (latencies_ms.empty()) {
    state.SkipWithError("no markers came back");
    return;
  }
  std::sort(latencies_ms.begin(), latencies_ms.end());
  const auto at = [&](double q) {
    return latencies_ms[std::min(
        latencies_ms.size() - 1,
        static_cast<std::size_t>(q * static_cast<double>(latencies_ms.size())))];
  };
  state.counters["median_ms"] = at(0.5);
  state.counters["p99_ms"] = at(0.99);
  state.counters["max_ms"] = latencies_ms.back();
  state.counters["delivered"] =
      static_cast<double>(latencies_ms.size()) / static_cast<double>(sent);
}

// 300 frames per configuration: 20 s at 15 Hz, 10 s at 30 Hz. Arguments: particles (0: no
// reasoner), frames per second.
BENCHMARK(BM_StampToMarkers)
    ->ArgsProduct({{0, 300}, {15, 30}})
    ->Iterations(300)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace anchorlab::ros

BENCHMARK_MAIN();
