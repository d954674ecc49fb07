#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <anchorlab/pipeline/tracking_metrics.hpp>

namespace anchorlab::pipeline {
namespace {

struct TestFrame {
  std::map<std::string, double> visibility;
  std::vector<TrackHypothesis> hypotheses;
};

TrackingResult score(const std::vector<TestFrame>& frames) {
  TrackingMetrics metrics;
  for (const TestFrame& frame : frames) {
    metrics.addFrame(frame.visibility, frame.hypotheses);
  }
  return metrics.result();
}

// Object "a" over frames written as one character each: a letter is a percept of it under
// that track (anchor), '-' in view (visible fraction 1) with no percept, '.' hidden (0).
std::vector<TestFrame> objectA(const std::string& frames) {
  std::vector<TestFrame> sequence;
  for (const char c : frames) {
    TestFrame frame;
    frame.visibility["a"] = c == '.' ? 0.0 : 1.0;
    if (c != '.' && c != '-') {
      frame.hypotheses.push_back({std::string(1, c), std::string("a")});
    }
    sequence.push_back(frame);
  }
  return sequence;
}

// Appends object "b" to `sequence` the same way, frame by frame.
void addObjectB(std::vector<TestFrame>& sequence, const std::string& frames) {
  ASSERT_EQ(sequence.size(), frames.size());
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const char c = frames[f];
    sequence[f].visibility["b"] = c == '.' ? 0.0 : 1.0;
    if (c != '.' && c != '-') {
      sequence[f].hypotheses.push_back({std::string(1, c), std::string("b")});
    }
  }
}

TEST(TrackingMetrics, PerfectRun) {
  // a under A and b under B in all 4 frames: GT 8, 8 matches, nothing wrong.
  // MOTA = 1 − 0/8 = 1. IDTP 8 (a↔A 4, b↔B 4), IDFP = IDFN = 0, IDF1 = 1.
  std::vector<TestFrame> frames = objectA("AAAA");
  addObjectB(frames, "BBBB");
  const TrackingResult r = score(frames);
  EXPECT_EQ(r.frames, 4u);
  EXPECT_EQ(r.ground_truth, 8u);
  EXPECT_EQ(r.matches, 8u);
  EXPECT_EQ(r.misses + r.false_positives + r.id_switches + r.fragmentations, 0u);
  EXPECT_DOUBLE_EQ(r.mota, 1.0);
  EXPECT_EQ(r.idtp, 8u);
  EXPECT_DOUBLE_EQ(r.idf1, 1.0);
  EXPECT_EQ(r.mostly_tracked, 2u);
  EXPECT_EQ(r.track_of_truth.at("a"), "A");
  EXPECT_EQ(r.track_of_truth.at("b"), "B");
}

TEST(TrackingMetrics, MissesOnly) {
  // a in view in 4 frames, found in the first 2: GT 4, c 2, FN 2, FP 0.
  // MOTA = 1 − 2/4 = 0.5. IDTP 2, IDFN 2, IDFP 0: IDP 1, IDR 0.5, IDF1 = 4/(4+0+2) = 2/3.
  // No fragmentation: a is never matched again. Matched 2/4 = 50 %: partially tracked.
  const TrackingResult r = score(objectA("AA--"));
  EXPECT_EQ(r.ground_truth, 4u);
  EXPECT_EQ(r.misses, 2u);
  EXPECT_EQ(r.false_positives, 0u);
  EXPECT_EQ(r.fragmentations, 0u);
  EXPECT_DOUBLE_EQ(r.mota, 0.5);
  EXPECT_DOUBLE_EQ(r.idp, 1.0);
  EXPECT_DOUBLE_EQ(r.idr, 0.5);
  EXPECT_DOUBLE_EQ(r.idf1, 2.0 / 3.0);
  EXPECT_EQ(r.partially_tracked, 1u);
}

TEST(TrackingMetrics, GroundTruthByVisibleFractionOrPercept) {
  // One frame: "far" 0.35 in view with no percept is ground truth (a miss); "edge" 0.25 in view
  // with no percept is not; "peek" 0.1 in view with a percept is (a match). GT 2, FN 1.
  TestFrame frame;
  frame.visibility = {{"far", 0.35}, {"edge", 0.25}, {"peek", 0.1}};
  frame.hypotheses = {{"P", std::string("peek")}};
  TrackingMetrics metrics;
  EXPECT_EQ(metrics.groundTruthOf(frame.visibility, frame.hypotheses),
            (std::vector<std::string>{"far", "peek"}));
  metrics.addFrame(frame.visibility, frame.hypotheses);
  const TrackingResult r = metrics.result();
  EXPECT_EQ(r.ground_truth, 2u);
  EXPECT_EQ(r.matches, 1u);
  EXPECT_EQ(r.misses, 1u);
  EXPECT_DOUBLE_EQ(r.mota, 0.5);
  // A recorded input has no visibility: the labelled percepts alone are the ground truth.
  TrackingMetrics recorded;
  recorded.addFrame({}, frame.hypotheses);
  EXPECT_EQ(recorded.result().ground_truth, 1u);
}

TEST(TrackingMetrics, FalsePositive) {
  // a under A in 4 frames; in frame 2 also a percept of nothing (truth none) under X.
  // GT 4, c 4, FP 1: MOTA = 1 − 1/4 = 0.75. IDTP 4 (a↔A), hypotheses 5, IDFP 1, IDFN 0:
  // IDP 0.8, IDR 1, IDF1 = 8/(8+1+0) = 8/9.
  std::vector<TestFrame> frames = objectA("AAAA");
  frames[2].hypotheses.push_back({"X", std::nullopt});
  const TrackingResult r = score(frames);
  EXPECT_EQ(r.false_positives, 1u);
  EXPECT_EQ(r.misses, 0u);
  EXPECT_DOUBLE_EQ(r.mota, 0.75);
  EXPECT_DOUBLE_EQ(r.idp, 0.8);
  EXPECT_DOUBLE_EQ(r.idr, 1.0);
  EXPECT_DOUBLE_EQ(r.idf1, 8.0 / 9.0);
}

TEST(TrackingMetrics, UnlabelledPerceptIsNoCorrespondence) {
  // a in view in 2 frames. Frame 0: A shows a. Frame 1: A's percept is mostly background
  // (truth none), however near a it is: no correspondence, so a miss and a false positive, and
  // no switch. GT 2, c 1, FN 1, FP 1: MOTA = 1 − 2/2 = 0. IDTP 1, IDFN 1, IDFP 1: IDF1 = 0.5.
  std::vector<TestFrame> frames = objectA("AA");
  frames[1].hypotheses[0].truth_id.reset();
  const TrackingResult r = score(frames);
  EXPECT_EQ(r.misses, 1u);
  EXPECT_EQ(r.false_positives, 1u);
  EXPECT_EQ(r.id_switches, 0u);
  EXPECT_DOUBLE_EQ(r.mota, 0.0);
  EXPECT_DOUBLE_EQ(r.idf1, 0.5);
}

TEST(TrackingMetrics, OneSwitch) {
  // a under A in frames 0–2, under B in 3–5. GT 6, c 6, IDSW 1: MOTA = 1 − 1/6.
  // IDF1: a↔A and a↔B share 3 frames each; the best bijection gives IDTP 3, IDFN 3, IDFP 3
  // (B's 3 frames): IDF1 = 6/12 = 0.5.
  const TrackingResult r = score(objectA("AAABBB"));
  EXPECT_EQ(r.id_switches, 1u);
  EXPECT_EQ(r.false_positives, 0u);
  EXPECT_DOUBLE_EQ(r.mota, 1.0 - 1.0 / 6.0);
  EXPECT_EQ(r.idtp, 3u);
  EXPECT_DOUBLE_EQ(r.idf1, 0.5);
}

TEST(TrackingMetrics, SwitchAndSwitchBack) {
  // a under A, except under B in frame 4 of 10: two mismatches (A→B, B→A), MOTA = 1 − 2/10.
  // IDF1 stays high: a↔A shares 9 frames, IDTP 9, IDFN 1, IDFP 1: IDF1 = 18/20 = 0.9.
  const TrackingResult r = score(objectA("AAAABAAAAA"));
  EXPECT_EQ(r.id_switches, 2u);
  EXPECT_DOUBLE_EQ(r.mota, 0.8);
  EXPECT_DOUBLE_EQ(r.idf1, 0.9);
}

TEST(TrackingMetrics, SwitchCountAndIdf1Disagree) {
  // Run 1: one switch in the middle, A×5 then B×5: IDSW 1, MOTA 0.9; IDTP 5: IDF1 = 10/20.
  // Run 2: two switches near the end, A×8, B, C: IDSW 2, MOTA 0.8; IDTP 8: IDF1 = 16/20.
  // Fewer switches, yet lower IDF1: run 2 keeps the right identity for longer.
  const TrackingResult middle = score(objectA("AAAAABBBBB"));
  const TrackingResult late = score(objectA("AAAAAAAABC"));
  EXPECT_EQ(middle.id_switches, 1u);
  EXPECT_EQ(late.id_switches, 2u);
  EXPECT_DOUBLE_EQ(middle.mota, 0.9);
  EXPECT_DOUBLE_EQ(late.mota, 0.8);
  EXPECT_DOUBLE_EQ(middle.idf1, 0.5);
  EXPECT_DOUBLE_EQ(late.idf1, 0.8);
  EXPECT_LT(middle.id_switches, late.id_switches);
  EXPECT_LT(middle.idf1, late.idf1);
}

TEST(TrackingMetrics, SwitchAcrossUnseenFrames) {
  // a under A in frames 0–1, hidden in 2–3 (not ground truth, so no misses), back under B in
  // frame 4: a mismatch against the last match however old. GT 3, IDSW 1, MOTA = 1 − 1/3.
  // No fragmentation: the hidden frames are not part of a's ground-truth trajectory.
  const TrackingResult r = score(objectA("AA..B"));
  EXPECT_EQ(r.ground_truth, 3u);
  EXPECT_EQ(r.misses, 0u);
  EXPECT_EQ(r.id_switches, 1u);
  EXPECT_EQ(r.fragmentations, 0u);
  EXPECT_DOUBLE_EQ(r.mota, 1.0 - 1.0 / 3.0);
}

TEST(TrackingMetrics, Fragmentation) {
  // a in view in all 7 frames, matched in 0–1, 4 and 6: interrupted twice (2–3, 5) and
  // matched again after each: 2 fragmentations, FN 3, no switch.
  // b matched in 0–1 and 4, hidden in 2–3 and 5–6: no fragmentation, no misses.
  // GT 7 + 3 = 10, FN 3: MOTA 0.7. IDTP 4 + 3 = 7, IDFN 3, IDFP 0: IDF1 = 14/17.
  // a matched 4/7 = 57 %: partially tracked; b 3/3: mostly tracked.
  std::vector<TestFrame> frames = objectA("AA--A-A");
  addObjectB(frames, "BB..B..");
  const TrackingResult r = score(frames);
  EXPECT_EQ(r.ground_truth, 10u);
  EXPECT_EQ(r.fragmentations, 2u);
  EXPECT_EQ(r.misses, 3u);
  EXPECT_EQ(r.id_switches, 0u);
  EXPECT_DOUBLE_EQ(r.mota, 0.7);
  EXPECT_DOUBLE_EQ(r.idf1, 14.0 / 17.0);
  EXPECT_EQ(r.mostly_tracked, 1u);
  EXPECT_EQ(r.partially_tracked, 1u);
  EXPECT_EQ(r.mostly_lost, 0u);
}

TEST(TrackingMetrics, ObjectSplitIntoTwoPercepts) {
  // a under "cup-2" in frames 0 and 2; in frame 1 its segment is split in two percepts, under
  // "cup-2" and a new "cup-1". Last frame's correspondence a↔cup-2 stands (step 1), so cup-1
  // is a false positive and there is no switch. GT 3, c 3, FP 1: MOTA = 1 − 1/3.
  // IDTP 3 (a↔cup-2), hypotheses 4, IDFP 1: IDF1 = 6/7.
  std::vector<TestFrame> frames(3);
  for (TestFrame& frame : frames) {
    frame.visibility["a"] = 1.0;
    frame.hypotheses.push_back({"cup-2", std::string("a")});
  }
  frames[1].hypotheses.insert(frames[1].hypotheses.begin(), {"cup-1", std::string("a")});
  const TrackingResult r = score(frames);
  EXPECT_EQ(r.matches, 3u);
  EXPECT_EQ(r.false_positives, 1u);
  EXPECT_EQ(r.id_switches, 0u);
  EXPECT_DOUBLE_EQ(r.mota, 1.0 - 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(r.idf1, 6.0 / 7.0);
  EXPECT_EQ(r.track_trajectories, 2u);
}

TEST(TrackingMetrics, SplitAfterGapPrefersTheLastTrack) {
  // a under "cup-2", hidden a frame, then split under "cup-1" and "cup-2": with no last-frame
  // correspondence, of the two equally valid matches the one without a mismatch is taken.
  std::vector<TestFrame> frames = objectA("A.A");
  for (TestFrame& frame : frames) {
    for (TrackHypothesis& h : frame.hypotheses) {
      h.track_id = "cup-2";
    }
  }
  frames[2].hypotheses.insert(frames[2].hypotheses.begin(), {"cup-1", std::string("a")});
  const TrackingResult r = score(frames);
  EXPECT_EQ(r.id_switches, 0u);
  EXPECT_EQ(r.false_positives, 1u);
}

TEST(TrackingMetrics, Idf1AssignmentIsGlobalNotGreedy) {
  // Frames 0–3: a under B and b under A; frames 4–8: a under A, b hidden.
  // Shared frames: a↔A 5, a↔B 4, b↔A 4. Greedy (a↔A first) gives IDTP 5; the best bijection
  // a↔B, b↔A gives 8. GT 9 + 4 = 13, hypotheses 13: IDF1 = 16/26. a switches B→A once.
  std::vector<TestFrame> frames = objectA("BBBBAAAAA");
  addObjectB(frames, "AAAA.....");
  const TrackingResult r = score(frames);
  EXPECT_EQ(r.idtp, 8u);
  EXPECT_DOUBLE_EQ(r.idf1, 16.0 / 26.0);
  EXPECT_EQ(r.track_of_truth.at("a"), "B");
  EXPECT_EQ(r.track_of_truth.at("b"), "A");
  EXPECT_EQ(r.id_switches, 1u);
  EXPECT_DOUBLE_EQ(r.mota, 1.0 - 1.0 / 13.0);
}

TEST(TrackingMetrics, MostlyLostAndEmpty) {
  // a in view 10 frames, matched in 1: 10 % < 20 %, mostly lost. Nothing added: all zero.
  EXPECT_EQ(score(objectA("A---------")).mostly_lost, 1u);
  const TrackingResult none = TrackingMetrics().result();
  EXPECT_EQ(none.ground_truth, 0u);
  EXPECT_DOUBLE_EQ(none.mota, 0.0);
  EXPECT_DOUBLE_EQ(none.idf1, 0.0);
  TrackingMetrics::Params bad;
  bad.min_visible_fraction = 1.5;
  EXPECT_THROW(TrackingMetrics metrics(bad), std::invalid_argument);
}

}  // namespace
}  // namespace anchorlab::pipeline
