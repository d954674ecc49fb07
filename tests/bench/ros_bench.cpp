// kinect2_bridge messages ↔ frames (issue 8): a qHD / sd PointCloud2 with its images into an
// organized frame (the ≤ 5 ms target), and a frame into messages (export, the node).
#include <benchmark/benchmark.h>

#include <anchorlab/ros/kinect2_messages.hpp>
#include <anchorlab/sim/builtin_scenarios.hpp>
#include <anchorlab/sim/scenario_frame_source.hpp>

namespace {

using anchorlab::ros::Kinect2Messages;

/// The first frame of the shell game rendered at `preset` ("sd" or "qhd").
anchorlab::sensing::RgbdFrame renderedFrame(const std::string& preset) {
  anchorlab::sim::Scenario scenario = anchorlab::sim::resolveScenario("shell-game");
  scenario.camera_preset = preset;
  anchorlab::sim::ScenarioFrameSource frames(std::move(scenario), std::nullopt);
  anchorlab::sensing::RgbdFrame frame;
  frames.next(frame);
  return frame;
}

const char* presetOf(const benchmark::State& state) {
  return state.range(0) == 0 ? "sd" : "qhd";
}

void BM_MessagesToFrame(benchmark::State& state) {
  const Kinect2Messages m =
      anchorlab::ros::toMessages(renderedFrame(presetOf(state)), ::ros::Time(1.7e9), "cam");
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        anchorlab::ros::fromMessages(m.points, m.color, m.depth, m.info, 0.0, "bench"));
  }
  state.SetLabel(std::string(presetOf(state)) + ", " + std::to_string(m.points.width) + " × " +
                 std::to_string(m.points.height));
}
BENCHMARK(BM_MessagesToFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_FrameToMessages(benchmark::State& state) {
  const anchorlab::sensing::RgbdFrame frame = renderedFrame(presetOf(state));
  for (auto _ : state) {
    benchmark::DoNotOptimize(anchorlab::ros::toMessages(frame, ::ros::Time(1.7e9), "cam"));
  }
  state.SetLabel(presetOf(state));
}
BENCHMARK(BM_FrameToMessages)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
