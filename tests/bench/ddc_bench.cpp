// DDC particle filter step time (issues 5 and 16) against particles (100, 1 000, 10 000) and
// tracked objects (4, 10, 20): every object a 3-D random walk observed with noise, half of them
// observed each step. Targets: 1 000 particles with 10 objects ≤ 15 ms a step on one core.
// turningWalk: the same with a nonlinear motion, so that the particles stay distinct, on 1 and
// 2 threads (wall time). distinct: how many particles differ after the last step.
// shellGame: the shipped models/reasoning/shell-game.pl with the evidence the application sends
// (4, 10, 20 anchors: half cups, always seen and sliding; the rest blocks, first seen next to a
// cup, then every other block hidden under its cup).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <anchorlab/reasoning/ddc_filter.hpp>

namespace {

using anchorlab::reasoning::DdcFilter;

// The walk's motion: the next position a gaussian around the last (kept unsampled), or around
// the last turned about the origin (a nonlinear motion, so each particle samples its position).
const char* const kStraightMotion =
    "pos(O):t+1 ~ gaussian(P, [0.0001, 0, 0, 0, 0.0001, 0, 0, 0, 0.0001]) <- "
    "object(O), pos(O):t ~= P.\n";
const char* const kTurningMotion =
    "pos(O):t+1 ~ gaussian(Q, [0.0001, 0, 0, 0, 0.0001, 0, 0, 0, 0.0001]) <- "
    "object(O), pos(O):t ~= [X, Y, Z], "
    "QX is X * cos(0.01) - Y * sin(0.01), QY is X * sin(0.01) + Y * cos(0.01), "
    "Q = [QX, QY, Z].\n";

// A random-walk model of `objects` objects with `motion`, half of them observed with noise.
std::string modelFile(int objects, const char* motion, const std::string& tag) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("anchorlab_ddc_bench_" + tag + std::to_string(::getpid()) + "_" +
                             std::to_string(objects) + ".pl"))
                               .string();
  std::ofstream out(path);
  for (int i = 0; i < objects; ++i) {
    out << "object(o" << i << ").\n";
  }
  out << motion
      << "pos(O):t+1 ~ gaussian([0, 0, 0], [1, 0, 0, 0, 1, 0, 0, 0, 1]) <- "
         "object(O), \\+ pos(O):t ~= _.\n"
         "observation(pos(O)):t+1 ~ gaussian(P, [0.0004, 0, 0, 0, 0.0004, 0, 0, 0, 0.0004]) <- "
         "pos(O):t+1 ~= P.\n";
  return path;
}

void step(benchmark::State& state) {
  const auto particles = static_cast<std::size_t>(state.range(0));
  const int objects = static_cast<int>(state.range(1));
  const std::string path = modelFile(objects, kStraightMotion, "");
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
  state.counters["distinct"] = static_cast<double>(filter.distinctParticles());
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  std::filesystem::remove(path);
}

BENCHMARK(step)
    ->ArgsProduct({{100, 1000, 10000}, {4, 10, 20}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.5);

// turningWalk: every particle samples each step, and the particles stay distinct: the cost of
// the filter per particle, and what threads gain.

void turningWalk(benchmark::State& state) {
  const auto particles = static_cast<std::size_t>(state.range(0));
  const int objects = static_cast<int>(state.range(1));
  const auto threads = static_cast<std::size_t>(state.range(2));
  const std::string path = modelFile(objects, kTurningMotion, "turn_");
  // Resampled every step, so that every step has the same work: each particle is stepped on
  // its own (each samples), then the copies of a particle are told apart again.
  DdcFilter filter(path, {particles, 1, 1.0, threads});
  std::vector<std::string> evidence;
  for (int i = 0; i < objects; i += 2) {
    evidence.push_back("observation(pos(o" + std::to_string(i) + ")) ~= [0.1, 0.2, 0.0]");
  }
  filter.step(evidence);
  filter.step(evidence);
  for (auto _ : state) {
    filter.step(evidence);
  }
  state.counters["particles"] = static_cast<double>(particles);
  state.counters["objects"] = objects;
  state.counters["threads"] = static_cast<double>(threads);
  state.counters["distinct"] = static_cast<double>(filter.distinctParticles());
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  std::filesystem::remove(path);
}

BENCHMARK(turningWalk)
    ->ArgsProduct({{300, 1000}, {4, 10}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(0.5);

std::string point(double x, double y, double z) {
  return "[" + std::to_string(x) + ", " + std::to_string(y) + ", " + std::to_string(z) + "]";
}

// The evidence of frame `frame` for `anchors` anchors, as the application words it: cups
// ('cup-1', ...) at 0.25 m from each other, sliding 1 mm a frame; block i starts 3 cm from cup
// i (mod the cups); from frame 2 the odd blocks are unseen (under their cups), the even ones
// stay in view.
std::vector<std::string> shellGameEvidence(int anchors, int frame) {
  const int cups = anchors / 2;
  std::vector<std::string> evidence;
  for (int c = 0; c < cups; ++c) {
    const std::string cup = DdcFilter::atom("cup-" + std::to_string(c + 1));
    evidence.push_back("observation(pos(" + cup +
                       ")) ~= " + point(0.25 * c + 0.001 * frame, 0.0, 0.05));
    evidence.push_back("observation(attributes(" + cup +
                       ")) ~= attributes(cup, red, [0.08, 0.08, 0.1])");
  }
  for (int b = 0; b < anchors - cups; ++b) {
    const std::string block = DdcFilter::atom("block-" + std::to_string(b + 1));
    if (b % 2 == 0 && frame >= 2) {
      evidence.push_back("observation(unseen(" + block + ")) ~= true");
    } else {
      const int c = b % cups;
      evidence.push_back("observation(pos(" + block + ")) ~= " +
                         point(0.25 * c + 0.03 + (b % 2 == 0 ? 0.001 * frame : 0.0), 0.02, 0.02));
      evidence.push_back("observation(attributes(" + block +
                         ")) ~= attributes(block, blue, [0.04, 0.04, 0.04])");
    }
  }
  return evidence;
}

void shellGame(benchmark::State& state) {
  const auto particles = static_cast<std::size_t>(state.range(0));
  const int anchors = static_cast<int>(state.range(1));
  DdcFilter filter(std::string(ANCHORLAB_SOURCE_DIR) + "/models/reasoning/shell-game.pl",
                   {particles, 1, 0.5});
  // Seen, seen, then hidden: every clause of the model has had its first use.
  int frame = 0;
  for (; frame < 3; ++frame) {
    filter.step(shellGameEvidence(anchors, frame));
  }
  for (auto _ : state) {
    filter.step(shellGameEvidence(anchors, frame++));
  }
  state.counters["particles"] = static_cast<double>(particles);
  state.counters["anchors"] = anchors;
  state.counters["distinct"] = static_cast<double>(filter.distinctParticles());
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// 300 particles is the application's default (reasoning.particles).
BENCHMARK(shellGame)
    ->ArgsProduct({{100, 300, 1000, 10000}, {4, 10, 20}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.5);

}  // namespace

BENCHMARK_MAIN();
