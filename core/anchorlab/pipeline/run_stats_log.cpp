#include <algorithm>
#include <ctime>

#include <nlohmann/json.hpp>

#include <anchorlab/common/error.hpp>
#include <anchorlab/pipeline/run_stats_log.hpp>

namespace anchorlab::pipeline {

double residentMegabytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) {
      return std::stod(line.substr(6)) / 1024.0;  // kB
    }
  }
  return 0.0;
}

double processCpuSeconds() {
  timespec now{};
  if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now) != 0) {
    return 0.0;
  }
  return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
}

RunStatsLog::RunStatsLog(const std::string& path, double interval_s)
    : path_(path),
      out_(path, std::ios::app),
      interval_s_(interval_s),
      start_(std::chrono::steady_clock::now()),
      interval_start_(start_),
      cpu_at_interval_start_s_(processCpuSeconds()) {
  if (!out_) {
    throw InputError(path + ": cannot open for the run's figures");
  }
  if (interval_s <= 0.0) {
    throw InputError(path + ": the interval must be positive");
  }
}

void RunStatsLog::add(const Snapshot& snapshot, const std::map<std::string, double>& extra) {
  ++frames_;
  skipped_ = snapshot.skipped_frames;
  stream_s_ = snapshot.time_s;
  for (const auto& [stage, ms] : snapshot.stage_ms) {
    Stage& s = stages_[stage];
    s.sum_ms += ms;
    s.max_ms = std::max(s.max_ms, ms);
    ++s.count;
  }
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - interval_start_).count() >= interval_s_) {
    write(extra);
    interval_start_ = now;
  }
}

void RunStatsLog::write(const std::map<std::string, double>& extra) {
  const auto now = std::chrono::steady_clock::now();
  const double cpu_s = processCpuSeconds();
  const double interval_cpu_s = std::max(0.0, cpu_s - cpu_at_interval_start_s_);
  nlohmann::json stages = nlohmann::json::object();
  for (const auto& [stage, s] : stages_) {
    stages[stage] = {{"mean", s.count > 0 ? s.sum_ms / static_cast<double>(s.count) : 0.0},
                     {"max", s.max_ms}};
  }
  nlohmann::json line = {
      {"wall_s", std::chrono::duration<double>(now - start_).count()},
      {"interval_s", std::chrono::duration<double>(now - interval_start_).count()},
      {"frames", frames_},
      // The source counts skipped frames from its start; the line gives the interval's.
      {"skipped", skipped_ >= skipped_at_start_ ? skipped_ - skipped_at_start_ : skipped_},
      {"stream_s", stream_s_},
      {"rss_mb", residentMegabytes()},
      {"cpu_s", interval_cpu_s},
      {"cpu_ms_per_frame",
       frames_ > 0 ? 1000.0 * interval_cpu_s / static_cast<double>(frames_) : 0.0},
      {"stage_ms", std::move(stages)},
      {"extra", extra}};
  out_ << line.dump() << '\n';
  out_.flush();
  frames_ = 0;
  cpu_at_interval_start_s_ = cpu_s;
  skipped_at_start_ = skipped_;
  stages_.clear();
}

}  // namespace anchorlab::pipeline
