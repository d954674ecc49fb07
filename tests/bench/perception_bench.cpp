// Perception time per frame (issue 4), one core, on frames of the shell game rendered at `sd`
// (512×424) and `qhd` (960×540): the organized pipeline per stage (normals, planes, clusters,
// attributes, classification) and in total — targets ≤ 20 ms sd, ≤ 50 ms qhd — against the
// pipeline most PCL users write first (voxel grid, RANSAC plane, EuclideanClusterExtraction with
// a k-d tree) on the same frames, with the segmentation quality of both against the truth.
//
// `--export DIR` writes the frames (PCD sequence, plus frame_NNNNNN_instance.png truth and
// truth.json) and ours.json for tests/bench/open3d_compare.py, then runs the benchmarks.
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>
#include <unistd.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <anchorlab/classification/classifier_choice.hpp>
#include <anchorlab/cloud/naive_segmenter.hpp>
#include <anchorlab/cloud/organized_plane_finder.hpp>
#include <anchorlab/cloud/pcd_sequence_source.hpp>
#include <anchorlab/cloud/organized_segmenter.hpp>
#include <anchorlab/cloud/pcd_sequence_writer.hpp>
#include <anchorlab/config/stage_params.hpp>
#include <anchorlab/perception/perception_pipeline.hpp>
#include <anchorlab/perception/segmentation_quality.hpp>
#include <anchorlab/sim/builtin_scenarios.hpp>
#include <anchorlab/sim/scenario_frame_source.hpp>

namespace {

using namespace anchorlab;

constexpr std::size_t kFrames = 30;  // every 20th frame of the 601

const config::StageParams& stageParams() {
  static const config::StageParams params = config::readStageParams(config::Config::defaults());
  return params;
}

const std::vector<sensing::RgbdFrame>& shellGame(const std::string& preset) {
  static std::map<std::string, std::vector<sensing::RgbdFrame>> cache;
  std::vector<sensing::RgbdFrame>& frames = cache[preset];
  if (frames.empty()) {
    sim::Scenario scenario = sim::builtinScenario("shell-game");
    scenario.camera_preset = preset;
    const sim::ScenarioFrameSource source(std::move(scenario), std::nullopt);
    for (std::size_t i = 0; i < kFrames; ++i) {
      frames.emplace_back();
      source.renderFrame(i * 20, frames.back());
    }
  }
  return frames;
}

std::shared_ptr<const perception::Segmenter> makeSegmenter(const std::string& kind) {
  const perception::SegmentationParams& params = stageParams().segmentation;
  if (kind == "organized") {
    return std::make_shared<cloud::OrganizedSegmenter>(params);
  }
  return std::make_shared<cloud::NaiveSegmenter>(cloud::NaiveSegmenter::Params::like(params));
}

struct Figures {
  std::map<std::string, double> stage_ms;  // mean per frame
  double total_ms = 0.0;
  perception::SegmentationQuality quality;
};
std::map<std::string, Figures> g_figures;  // "organized/qhd" → figures of the last run

void perceive(benchmark::State& state, const char* kind, const char* preset) {
  const std::vector<sensing::RgbdFrame>& frames = shellGame(preset);
  const perception::PerceptionPipeline pipeline(
      makeSegmenter(kind), stageParams().oracle.attributes,
      classification::setupClassifier(stageParams().classifier).classifier);
  Figures figures;
  for (const sensing::RgbdFrame& frame : frames) {  // quality, outside the timed loop
    figures.quality += perception::scoreSegmentation(frame, pipeline.perceive(frame).segments);
  }
  std::size_t next = 0;
  std::size_t runs = 0;
  for (auto _ : state) {
    const perception::PerceptionResult result = pipeline.perceive(frames[next]);
    next = (next + 1) % frames.size();
    ++runs;
    for (const auto& [stage, ms] : result.stage_ms) {
      figures.stage_ms[stage] += ms;
    }
    figures.total_ms += result.totalMs();
  }
  for (auto& [stage, ms] : figures.stage_ms) {
    ms /= static_cast<double>(runs);
    state.counters[stage + "_ms"] = ms;
  }
  figures.total_ms /= static_cast<double>(runs);
  state.counters["found_%"] = 100.0 * figures.quality.foundFraction();
  state.counters["IoU"] = figures.quality.meanIou();
  state.counters["merged"] = static_cast<double>(figures.quality.merged);
  g_figures[std::string(kind) + "/" + preset] = figures;
}

BENCHMARK_CAPTURE(perceive, organized_sd, "organized", "sd")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(perceive, organized_qhd, "organized", "qhd")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(perceive, naive_sd, "naive", "sd")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(perceive, naive_qhd, "naive", "qhd")->Unit(benchmark::kMillisecond);

// --- Real frames (issue 17): the whole 640 × 480 Kinect frame, no workspace given ----------

const sensing::RgbdFrame& realFrame(const std::string& file) {
  static std::map<std::string, sensing::RgbdFrame> cache;
  sensing::RgbdFrame& frame = cache[file];
  if (frame.points.empty()) {
    // A plain PCD directory of the one file, as a user's recording would be.
    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      ("anchorlab_bench_" + std::to_string(::getpid()) + "_" + file);
    std::filesystem::create_directories(dir);
    std::filesystem::copy_file(std::string(ANCHORLAB_SOURCE_DIR) + "/tests/data/pcl/" + file,
                               dir / file, std::filesystem::copy_options::overwrite_existing);
    cloud::PcdSequenceSource source(dir.string(), {});
    source.next(frame);
    std::filesystem::remove_all(dir);
  }
  return frame;
}

perception::WorkspaceFinding finding() {
  perception::WorkspaceFinding workspace;
  workspace.finder =
      std::make_shared<const cloud::OrganizedPlaneFinder>(stageParams().segmentation);
  workspace.params = stageParams().segmentation.support;
  workspace.box_frame = stageParams().segmentation.workspace.frame;
  return workspace;
}

// A stream of the frame at 30 Hz: the workspace is searched on the first frame and every
// reestimate_s, as a camera's stream would have it; the stage times are means per frame.
// With `find` false, the frame as before issue 17: the whole image segmented, nothing cropped.
void perceiveReal(benchmark::State& state, const char* file, bool find) {
  const perception::PerceptionPipeline pipeline(
      makeSegmenter("organized"), stageParams().oracle.attributes,
      classification::setupClassifier(stageParams().classifier).classifier, finding());
  perception::WorkspaceTracker tracker(stageParams().segmentation.support);
  std::map<std::string, double> stage_ms;
  double total = 0.0;
  double searches_ms = 0.0;
  std::size_t runs = 0;
  std::size_t percepts = 0;
  for (auto _ : state) {
    sensing::RgbdFrame frame = realFrame(file);
    frame.time_s = static_cast<double>(runs) / 30.0;
    const int searches = tracker.searches();
    const perception::PerceptionResult result =
        find ? pipeline.perceive(frame, &tracker) : pipeline.perceive(frame);
    for (const auto& [stage, ms] : result.stage_ms) {
      stage_ms[stage] += ms;
      if (stage == "workspace" && tracker.searches() > searches) {
        searches_ms += ms;
      }
    }
    total += result.totalMs();
    percepts = result.percepts.size();
    ++runs;
  }
  for (const auto& [stage, ms] : stage_ms) {
    state.counters[stage + "_ms"] = ms / static_cast<double>(runs);
  }
  state.counters["total_ms"] = total / static_cast<double>(runs);
  state.counters["search_ms"] = searches_ms / std::max(1, tracker.searches());
  state.counters["percepts"] = static_cast<double>(percepts);
}

BENCHMARK_CAPTURE(perceiveReal, milk_carton_vga, "milk_cartoon_all_small_clorox.pcd", true)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);
BENCHMARK_CAPTURE(perceiveReal, office_vga, "office1.pcd", true)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);
BENCHMARK_CAPTURE(perceiveReal, milk_carton_vga_whole_frame, "milk_cartoon_all_small_clorox.pcd",
                  false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(perceiveReal, office_vga_whole_frame, "office1.pcd", false)
    ->Unit(benchmark::kMillisecond);

// The workspace search itself (planes on the decimated grid, then the support's choice and
// prism), on the shell game's sd and qHD frames and the real frames.
void searchWorkspace(benchmark::State& state, const sensing::RgbdFrame& frame) {
  const cloud::OrganizedPlaneFinder finder(stageParams().segmentation);
  const perception::SupportParams& params = stageParams().segmentation.support;
  const auto [up, tilt] = perception::upOf(frame, params);
  bool found = false;
  for (auto _ : state) {
    const perception::SupportSurface support =
        perception::chooseSupport(finder.planes(frame, params), up, tilt, params);
    found = support.hasPlane();
  }
  state.counters["found"] = found ? 1.0 : 0.0;
}

void searchShellGame(benchmark::State& state, const char* preset) {
  searchWorkspace(state, shellGame(preset).front());
}
void searchReal(benchmark::State& state, const char* file) { searchWorkspace(state, realFrame(file)); }

BENCHMARK_CAPTURE(searchShellGame, sd, "sd")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(searchShellGame, qhd, "qhd")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(searchReal, milk_carton_vga, "milk_cartoon_all_small_clorox.pcd")
    ->Unit(benchmark::kMillisecond);

void printComparison() {
  std::printf("\n%-6s %-10s %9s %9s %9s %11s %15s %10s %7s %7s\n", "stream", "pipeline", "normals",
              "planes", "clusters", "attributes", "classification", "total ms", "found", "IoU");
  for (const char* preset : {"sd", "qhd"}) {
    for (const char* kind : {"organized", "naive"}) {
      const auto found = g_figures.find(std::string(kind) + "/" + preset);
      if (found == g_figures.end()) {
        continue;
      }
      const Figures& f = found->second;
      auto stage = [&](const char* name) {
        const auto it = f.stage_ms.find(name);
        return it == f.stage_ms.end() ? 0.0 : it->second;
      };
      std::printf("%-6s %-10s %9.2f %9.2f %9.2f %11.2f %15.2f %10.2f %6.1f%% %7.3f\n", preset, kind,
                  stage("normals"), stage("planes"), stage("clusters"), stage("attributes"),
                  stage("classification"), f.total_ms, 100.0 * f.quality.foundFraction(),
                  f.quality.meanIou());
    }
    const auto organized = g_figures.find(std::string("organized/") + preset);
    const auto naive = g_figures.find(std::string("naive/") + preset);
    if (organized != g_figures.end() && naive != g_figures.end()) {
      std::printf("%-6s organized is %.2f× faster than voxel/RANSAC/k-d tree\n", preset,
                  naive->second.total_ms / organized->second.total_ms);
    }
  }
}

// The frames, their truth and our figures on them, for the Open3D comparison script.
void exportFrames(const std::string& dir) {
  for (const char* preset : {"sd", "qhd"}) {
    const std::string sub = dir + "/" + preset;
    cloud::PcdSequenceWriter::Params params;
    params.source = std::string("builtin:shell-game (") + preset + ", every 20th frame)";
    cloud::PcdSequenceWriter writer(sub, params);
    nlohmann::json truth = nlohmann::json::array();
    const std::vector<sensing::RgbdFrame>& frames = shellGame(preset);
    for (std::size_t i = 0; i < frames.size(); ++i) {
      writer.write(frames[i]);
      char name[64];
      std::snprintf(name, sizeof name, "/frame_%06zu_instance.png", i);
      cv::imwrite(sub + name, frames[i].truth.instance);
      truth.push_back({{"object_ids", frames[i].truth.object_ids},
                       {"visible_fraction", frames[i].truth.visible_fraction}});
    }
    const perception::Workspace& box = stageParams().segmentation.workspace;
    std::ofstream(sub + "/truth.json")
        << nlohmann::json(
               {{"frames", truth},
                {"workspace_min_m", {box.min_m.x(), box.min_m.y(), box.min_m.z()}},
                {"workspace_max_m", {box.max_m.x(), box.max_m.y(), box.max_m.z()}},
                {"plane_distance_m", stageParams().segmentation.plane_distance_threshold_m},
                {"cluster_tolerance_m", stageParams().segmentation.cluster_tolerance_m}})
               .dump(1);
  }
}

void writeOurs(const std::string& dir) {
  nlohmann::json ours = nlohmann::json::object();
  for (const auto& [name, f] : g_figures) {
    ours[name] = {{"total_ms", f.total_ms},          {"found_fraction", f.quality.foundFraction()},
                  {"mean_iou", f.quality.meanIou()}, {"expected", f.quality.expected},
                  {"merged", f.quality.merged},      {"split", f.quality.split}};
  }
  std::ofstream(dir + "/ours.json") << ours.dump(1);
}

}  // namespace

int main(int argc, char** argv) {
  std::string export_dir;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--export") == 0) {
      export_dir = argv[i + 1];
      for (int j = i; j + 2 <= argc; ++j) {
        argv[j] = argv[j + 2];
      }
      argc -= 2;
      break;
    }
  }
  benchmark::Initialize(&argc, argv);
  if (!export_dir.empty()) {
    exportFrames(export_dir);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  printComparison();
  if (!export_dir.empty()) {
    writeOurs(export_dir);
  }
  return 0;
}
