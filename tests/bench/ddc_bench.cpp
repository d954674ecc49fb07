// DDC particle filter step time (issue 5) against particles (100, 1 000, 10 000) and tracked
// objects (4, 10, 20), one core: every object a 3-D random walk observed with noise, half of
// them observed each step. Target: 1 000 particles with 10 objects ≤ 33 ms a step (30 Hz).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <anchorlab/reasoning/ddc_filter.hpp>

namespace {

using anchorlab::reasoning::DdcFilter;

std::string modelFile(int objects) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("anchorlab_ddc_bench_" + std::to_string(::getpid()) + "_" +
                             std::to_string(objects) + ".pl"))
                               .string();
  std::ofstream out(path);
  for (int i = 0; i < objects; ++i) {
    out << "object(o" << i << ").\n";
  }
  out << "pos(O):t+1 ~ gaussian(P, [0.0001, 0, 0, 0, 0.0001, 0, 0, 0, 0.0001]) <- "
         "object(O), pos(O):t ~= P.\n"
         "pos(O):t+1 ~ gaussian([0, 0, 0], [1, 0, 0, 0, 1, 0, 0, 0, 1]) <- "
         "object(O), \\+ pos(O):t ~= _.\n"
         "observation(pos(O)):t+1 ~ gaussian(P, [0.0004, 0, 0, 0, 0.0004, 0, 0, 0, 0.0004]) <- "
         "pos(O):t+1 ~= P.\n";
  return path;
}

void step(benchmark::State& state) {
  const auto particles = static_cast<std::size_t>(state.range(0));
  const int objects = static_cast<int>(state.range(1));
  const std::string path = modelFile(objects);
  DdcFilter filter(path, {particles, 1, 0.5});
  std::vector<std::string> evidence;
  for (int i = 0; i < objects; i += 2) {
    evidence.push_back("observation(pos(o" + std::to_string(i) + ")) ~= [0.1, 0.2, 0.0]");
  }
  filter.step(evidence);  // the first step defines every object
  for (auto _ : state) {
    filter.step(evidence);
  }
  state.counters["particles"] = static_cast<double>(particles);
  state.counters["objects"] = objects;
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  std::filesystem::remove(path);
}

BENCHMARK(step)
    ->ArgsProduct({{100, 1000, 10000}, {4, 10, 20}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.5);

}  // namespace

BENCHMARK_MAIN();
