// Recorded sequences (issue 4): time to write and to read back one frame of the shell game, sd
// and qhd, one core, and the bytes it takes. Writing is split into its stages: the two PNGs and
// the compressed PCD, encoded in memory, then the whole frame written to a temporary directory.
#include <filesystem>
#include <sstream>
#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/imgcodecs.hpp>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <unistd.h>

#include <anchorlab/cloud/organized_cloud.hpp>
#include <anchorlab/cloud/pcd_sequence_source.hpp>
#include <anchorlab/cloud/pcd_sequence_writer.hpp>
#include <anchorlab/sim/builtin_scenarios.hpp>
#include <anchorlab/sim/scenario_frame_source.hpp>

namespace {

namespace fs = std::filesystem;
using namespace anchorlab;

sensing::RgbdFrame shellGameFrame(const char* preset) {
  sim::Scenario scenario = sim::builtinScenario("shell-game");
  scenario.camera_preset = preset;
  sim::ScenarioFrameSource source(scenario, std::nullopt);
  sensing::RgbdFrame frame;
  source.next(frame);
  return frame;
}

fs::path scratch(const char* name) {
  return fs::temp_directory_path() /
         ("anchorlab_pcd_bench_" + std::to_string(static_cast<long>(::getpid())) + "_" + name);
}

void encodeColourPng(benchmark::State& state, const char* preset) {
  const sensing::RgbdFrame frame = shellGameFrame(preset);
  std::vector<unsigned char> buffer;
  for (auto _ : state) {
    cv::imencode(".png", frame.bgr, buffer);
  }
  state.counters["bytes"] = static_cast<double>(buffer.size());
}

void encodeDepthPng(benchmark::State& state, const char* preset) {
  const sensing::RgbdFrame frame = shellGameFrame(preset);
  std::vector<unsigned char> buffer;
  for (auto _ : state) {
    cv::imencode(".png", frame.depth_mm, buffer);
  }
  state.counters["bytes"] = static_cast<double>(buffer.size());
}

void encodeCompressedPcd(benchmark::State& state, const char* preset) {
  const sensing::RgbdFrame frame = shellGameFrame(preset);
  std::size_t bytes = 0;
  for (auto _ : state) {
    pcl::PCLPointCloud2 message;
    pcl::toPCLPointCloud2(*cloud::toOrganizedCloud(frame.bgr, frame.points), message);
    std::ostringstream out;
    pcl::PCDWriter().writeBinaryCompressed(out, message);
    bytes = out.str().size();
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}

void writeFrame(benchmark::State& state, const char* preset) {
  const sensing::RgbdFrame frame = shellGameFrame(preset);
  const fs::path dir = scratch(preset);
  fs::remove_all(dir);
  std::uint64_t bytes = 0;
  {
    cloud::PcdSequenceWriter writer(dir.string(), {"bench", 30.0, false});
    for (auto _ : state) {
      bytes = writer.write(frame);
    }
  }
  fs::remove_all(dir);
  state.counters["bytes"] = static_cast<double>(bytes);
}

void readFrame(benchmark::State& state, const char* preset) {
  const sensing::RgbdFrame frame = shellGameFrame(preset);
  const fs::path dir = scratch(preset);
  fs::remove_all(dir);
  {
    cloud::PcdSequenceWriter writer(dir.string(), {"bench", 30.0, false});
    for (int i = 0; i < 4; ++i) {
      writer.write(frame);
    }
  }
  cloud::PcdSequenceSource source(dir.string(), {});
  sensing::RgbdFrame read;
  for (auto _ : state) {
    if (!source.next(read)) {
      source.rewind();
      source.next(read);
    }
    benchmark::DoNotOptimize(read.points.data);
  }
  fs::remove_all(dir);
}

BENCHMARK_CAPTURE(encodeColourPng, sd, "sd")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(encodeDepthPng, sd, "sd")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(encodeCompressedPcd, sd, "sd")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(writeFrame, sd, "sd")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(readFrame, sd, "sd")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(encodeColourPng, qhd, "qhd")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(encodeDepthPng, qhd, "qhd")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(encodeCompressedPcd, qhd, "qhd")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(writeFrame, qhd, "qhd")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(readFrame, qhd, "qhd")->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
