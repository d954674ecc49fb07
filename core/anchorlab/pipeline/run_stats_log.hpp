#pragma once

#include <chrono>
#include <cstddef>
#include <fstream>
#include <map>
#include <string>

#include <anchorlab/pipeline/snapshot.hpp>

namespace anchorlab::pipeline {

/// Figures of a long run, one JSON line per interval (README "Soak";
/// resources/schemas/run-stats.schema.json): the frames processed and skipped in the interval,
/// the mean and largest milliseconds of every stage, the stream time reached, the process's
/// resident memory and the CPU time it used per frame, plus whatever the owner adds (the
/// window's history size). The stage times are wall-clock and grow when other processes
/// compete for the cores; the CPU time per frame does not, so a run on a loaded machine can
/// tell a slowdown of its own from one of the machine. `anchorlab ros
/// --stats FILE` and the window's `--stats FILE` write it; tests/soak/ plots it.
class RunStatsLog {
 public:
  /// Appends to `path` (created when absent), a line every `interval_s` of wall-clock time.
  /// Throws InputError naming the file when it cannot be opened.
  RunStatsLog(const std::string& path, double interval_s);

  /// Counts one processed frame; writes the interval's line when it is over. `extra` goes into
  /// the line's "extra" object as it is.
  void add(const Snapshot& snapshot, const std::map<std::string, double>& extra = {});

 private:
  struct Stage {
    double sum_ms = 0.0;
    double max_ms = 0.0;
    std::size_t count = 0;
  };
  void write(const std::map<std::string, double>& extra);

  std::string path_;
  std::ofstream out_;
  double interval_s_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point interval_start_;
  double cpu_at_interval_start_s_ = 0.0;
  std::size_t frames_ = 0;
  std::size_t skipped_at_start_ = 0;
  std::size_t skipped_ = 0;
  double stream_s_ = 0.0;
  std::map<std::string, Stage> stages_;
};

/// This process's resident memory in MB (VmRSS of /proc/self/status), or 0 where unknown.
double residentMegabytes();

/// The CPU time this process has used so far, all its threads, user and system, in seconds.
double processCpuSeconds();

}  // namespace anchorlab::pipeline
