#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <anchorlab/common/error.hpp>
#include <anchorlab/pipeline/run_stats_log.hpp>

namespace anchorlab::pipeline {
namespace {

std::vector<nlohmann::json> linesOf(const std::string& path) {
  std::vector<nlohmann::json> lines;
  std::ifstream in(path);
  std::string text;
  while (std::getline(in, text)) {
    lines.push_back(nlohmann::json::parse(text));
  }
  return lines;
}

Snapshot frameWith(double time_s, double segment_ms, double reason_ms, std::size_t skipped) {
  Snapshot snapshot;
  snapshot.time_s = time_s;
  snapshot.stage_ms = {{"segment", segment_ms}, {"reason", reason_ms}};
  snapshot.skipped_frames = skipped;
  return snapshot;
}

/// Spends about `seconds` of this thread's CPU, so that the log has CPU time to count.
void burnCpu(double seconds) {
  const double until = processCpuSeconds() + seconds;
  volatile double sink = 0.0;
  while (processCpuSeconds() < until) {
    for (int i = 0; i < 1000; ++i) {
      sink = sink + 1.0;
    }
  }
}

struct RunStatsLogTest : ::testing::Test {
  std::string path =
      (std::filesystem::temp_directory_path() /
       ("anchorlab-run-stats-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
        "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".jsonl"))
          .string();
  void SetUp() override { std::filesystem::remove(path); }
  void TearDown() override { std::filesystem::remove(path); }
};

TEST_F(RunStatsLogTest, AnIntervalsLineHoldsItsFramesStagesSkipsMemoryAndCpuPerFrame) {
  {
    // An interval of a whole hour: two frames within it write no line.
    RunStatsLog log(path, 3600.0);
    log.add(frameWith(0.5, 10.0, 2.0, 3));
    log.add(frameWith(1.0, 30.0, 4.0, 7));
    EXPECT_TRUE(linesOf(path).empty());
  }
  RunStatsLog log(path, 1e-9);  // every frame ends its interval
  burnCpu(0.05);
  log.add(frameWith(2.0, 12.0, 6.0, 10), {{"anchors", 4.0}});
  log.add(frameWith(2.5, 8.0, 2.0, 12));
  const std::vector<nlohmann::json> lines = linesOf(path);
  ASSERT_EQ(lines.size(), 2u);
  const nlohmann::json& first = lines[0];
  EXPECT_EQ(first["frames"], 1);
  EXPECT_DOUBLE_EQ(first["stream_s"].get<double>(), 2.0);
  EXPECT_EQ(first["skipped"], 10);  // the source's count since its start, for the first line
  EXPECT_DOUBLE_EQ(first["stage_ms"]["segment"]["mean"].get<double>(), 12.0);
  EXPECT_DOUBLE_EQ(first["stage_ms"]["reason"]["max"].get<double>(), 6.0);
  EXPECT_DOUBLE_EQ(first["extra"]["anchors"].get<double>(), 4.0);
  EXPECT_GT(first["rss_mb"].get<double>(), 1.0);
  // The 50 ms of CPU spent before the frame belong to it.
  EXPECT_GE(first["cpu_s"].get<double>(), 0.05);
  EXPECT_NEAR(first["cpu_ms_per_frame"].get<double>(), 1000.0 * first["cpu_s"].get<double>(), 1e-9);
  const nlohmann::json& second = lines[1];
  EXPECT_EQ(second["skipped"], 2);  // 12 − 10: the interval's own
  EXPECT_DOUBLE_EQ(second["stage_ms"]["segment"]["mean"].get<double>(), 8.0);
  EXPECT_TRUE(second["extra"].empty());
  EXPECT_LT(second["cpu_s"].get<double>(), 0.05);  // the burn was counted once
  EXPECT_GE(second["wall_s"].get<double>(), first["wall_s"].get<double>());
}

TEST_F(RunStatsLogTest, AFileThatCannotBeOpenedOrABadIntervalIsSaidNamingTheFile) {
  const std::string folder = (std::filesystem::path(path) / "no-such-folder" / "x.jsonl").string();
  try {
    RunStatsLog log(folder, 60.0);
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(folder), std::string::npos) << error.what();
  }
  EXPECT_THROW(RunStatsLog(path, 0.0), InputError);
}

}  // namespace
}  // namespace anchorlab::pipeline
