#include <sstream>

#include <gtest/gtest.h>

#include <anchorlab/anchoring/rule_matcher.hpp>
#include <anchorlab/pipeline/builtin_sequence.hpp>
#include <anchorlab/pipeline/replay_runner.hpp>
#include <anchorlab/pipeline/run_report.hpp>
#include <anchorlab/pipeline/sequence_source.hpp>

#include "support/percept_factory.hpp"

namespace anchorlab::pipeline {
namespace {

PerceptSequence twoObjectSequence() {
  // A cup always visible; a ball visible in frames 0-1, hidden in 2, back in 3 (within 0.3 s).
  PerceptSequence sequence;
  sequence.source = "test";
  for (int f = 0; f < 4; ++f) {
    PerceptFrame frame;
    frame.time_s = 0.1 * f;
    frame.percepts.push_back(
        test::makePercept("p0", "cup", 0, {0, 0.6, 0.05}, {0.08, 0.08, 0.1}, frame.time_s));
    frame.percepts.back().truth_id = "cup-a";
    if (f != 2) {
      frame.percepts.push_back(
          test::makePercept("p1", "ball", 220, {0.3, 0.6, 0.03}, {0.06, 0.06, 0.06}, frame.time_s));
      frame.percepts.back().truth_id = "ball-a";
    }
    sequence.frames.push_back(frame);
  }
  sequence.truth_ids = {"ball-a", "cup-a"};
  return sequence;
}

nlohmann::json runReport(const PerceptSequence& sequence, RunSummary* summary = nullptr) {
  anchoring::AnchoringSystem system({}, std::make_shared<anchoring::RuleMatcher>());
  SequenceSource source(sequence);
  ReplayRunner runner(source, system);
  RunReportBuilder builder(source);
  while (!runner.finished())
    builder.addFrame(*runner.step());
  if (summary)
    *summary = builder.summary();
  return builder.report();
}

TEST(RunReport, FramesEventsAndTruth) {
  RunSummary summary;
  const nlohmann::json report = runReport(twoObjectSequence(), &summary);
  ASSERT_EQ(report["frames"].size(), 4u);
  const auto& hidden = report["frames"][2];
  EXPECT_TRUE(hidden["truth"]["ball-a"].is_null());  // not visible in frame 2
  EXPECT_EQ(hidden["truth"]["cup-a"], "cup-1");
  bool ball_lost = false;
  for (const auto& anchor : hidden["anchors"]) {
    if (anchor["id"] == "ball-1")
      ball_lost = anchor["state"] == "lost";
  }
  EXPECT_TRUE(ball_lost);
  EXPECT_EQ(report["frames"][3]["truth"]["ball-a"], "ball-1");  // re-acquired, not new
  EXPECT_EQ(summary.frames, 4u);
  EXPECT_EQ(summary.percepts, 7u);
  EXPECT_EQ(summary.anchors, 2u);
  EXPECT_EQ(summary.acquires, 2u);
  EXPECT_EQ(summary.reacquires, 5u);
  EXPECT_EQ(summary.identity_switches, 0u);
  EXPECT_EQ(summary.consistent_percepts, 7u);
  EXPECT_EQ(summary.reacquired_after_unseen, 1u);  // the ball, back in frame 3
  EXPECT_EQ(summary.not_reacquired_after_unseen, 0u);
  EXPECT_EQ(summary.spurious_acquisitions, 0u);
  EXPECT_EQ(report["events"].size(), 7u);
  const auto& reacquire = report["events"][2];
  EXPECT_EQ(reacquire["action"], "re-acquire");
  EXPECT_EQ(reacquire["candidate"], reacquire["anchor"]);
  EXPECT_EQ(reacquire["similarities"].size(), 5u);
  EXPECT_GT(reacquire["score"].get<double>(), 0.0);
  EXPECT_NE(report["matcher"].get<std::string>().find("rule-based"), std::string::npos);
  EXPECT_EQ(formatSummary(summary).substr(0, 9), "4 frames,");
}

TEST(RunReport, ALongOcclusionShowsAsASpuriousAcquisition) {
  // The ball is hidden for 5 s and comes back 30 cm away: time similarity 0.011, position
  // 0.74, so the rule-based matcher acquires it anew, which the report counts against
  // anchoring alone. (The cup, unseen as long but where it was, is re-acquired.)
  PerceptSequence sequence = twoObjectSequence();
  for (std::size_t f = 3; f < sequence.frames.size(); ++f) {
    sequence.frames[f].time_s += 5.0;
    for (auto& percept : sequence.frames[f].percepts) {
      percept.time_s += 5.0;
      if (percept.truth_id == "ball-a")
        percept.position_m.x() += 0.3;
    }
  }
  RunSummary summary;
  runReport(sequence, &summary);
  EXPECT_EQ(summary.not_reacquired_after_unseen, 1u);
  EXPECT_EQ(summary.reacquired_after_unseen, 0u);  // the cup was seen in every frame
  EXPECT_EQ(summary.spurious_acquisitions, 1u);
  EXPECT_EQ(summary.fragmented_objects, 1u);
  EXPECT_EQ(summary.anchors, 3u);
  // The same in the standard measures. A recorded input has no visibility, so the ground truth
  // is the labelled percepts: 7 (cup 4, ball 3), all matched. The ball's return under ball-2 is
  // one mismatch: MOTA = 1 − 1/7. IDF1: cup-a↔cup-1 4 frames, ball-a↔ball-1 2: IDTP 6 of 7
  // and 7, IDF1 = 12/14.
  ASSERT_TRUE(summary.tracking);
  EXPECT_EQ(summary.tracking->ground_truth, 7u);
  EXPECT_EQ(summary.tracking->id_switches, 1u);
  EXPECT_DOUBLE_EQ(summary.tracking->mota, 1.0 - 1.0 / 7.0);
  EXPECT_DOUBLE_EQ(summary.tracking->idf1, 12.0 / 14.0);
}

TEST(RunReport, TrackingMeasuresInTheReportAndTheSummary) {
  RunSummary summary;
  const nlohmann::json report = runReport(twoObjectSequence(), &summary);
  const nlohmann::json& tracking = report["summary"]["tracking"];
  EXPECT_EQ(tracking["ground_truth"], 7u);
  EXPECT_EQ(tracking["matches"], 7u);
  EXPECT_EQ(tracking["id_switches"], 0u);
  EXPECT_EQ(tracking["fragmentations"], 0u);  // the ball's unseen frame is no ground truth
  EXPECT_DOUBLE_EQ(tracking["mota"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(tracking["idf1"].get<double>(), 1.0);
  EXPECT_EQ(tracking["track_of_truth"]["ball-a"], "ball-1");
  const std::string text = formatSummary(summary);
  const std::size_t second = text.find('\n') + 1;
  EXPECT_EQ(text.substr(second, text.find('\n', second) - second),
            "tracking: MOTA 1.000, IDF1 1.000 (IDP 1.000, IDR 1.000), 0 ID switches, 0 "
            "fragmentations, 0 misses, 0 false positives of 7 ground-truth detections; 2 mostly "
            "tracked, 0 mostly lost of 2 objects");
  // Without ground truth there is nothing to score.
  PerceptSequence unlabelled = twoObjectSequence();
  unlabelled.truth_ids.clear();
  for (auto& frame : unlabelled.frames) {
    for (auto& percept : frame.percepts) {
      percept.truth_id.reset();
    }
  }
  RunSummary none;
  EXPECT_FALSE(runReport(unlabelled, &none)["summary"].contains("tracking"));
  EXPECT_FALSE(none.tracking);
  EXPECT_EQ(formatSummary(none).find("tracking:"), std::string::npos);
}

TEST(RunReport, BuiltinSequenceKeepsIdentitiesThroughTheShortOcclusion) {
  RunSummary summary;
  const nlohmann::json report = runReport(builtinSequence(), &summary);
  EXPECT_EQ(summary.frames, 80u);
  EXPECT_EQ(summary.truth_objects, 4u);
  // Four objects, four anchors: the ball hidden behind the cup for ~1.2 s is re-acquired.
  EXPECT_EQ(summary.anchors, 4u);
  EXPECT_EQ(summary.acquires, 4u);
  EXPECT_EQ(summary.identity_switches, 0u);
  EXPECT_EQ(summary.consistent_percepts, summary.percepts);
}

}  // namespace
}  // namespace anchorlab::pipeline
