#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <utility>

#include <gtest/gtest.h>
#include <unistd.h>

#include <anchorlab/anchoring/rule_matcher.hpp>
#include <anchorlab/learning/oracle_labeller.hpp>
#include <anchorlab/pipeline/sequence_source.hpp>

#include "support/percept_factory.hpp"

namespace anchorlab::learning {
namespace {

namespace fs = std::filesystem;
using pipeline::PerceptFrame;

constexpr double kStep = 0.1;  // seconds per frame

anchoring::Percept objectAt(const std::string& truth, double x, double time_s) {
  const bool ball = truth == "ball";
  anchoring::Percept percept =
      test::makePercept(truth, ball ? "ball" : "cup", ball ? 120.0 : 0.0,
                        Eigen::Vector3d(x, 0.0, 0.05), Eigen::Vector3d(0.08, 0.08, 0.1), time_s);
  percept.truth_id = truth;
  return percept;
}

// Two identical red cups 15 cm apart (twins) and a green ball. Per frame: which objects have a
// percept (and where the ball is); frame 6 merges cup-b into cup-a's segment; frame 8 sees the
// ball half occluded; the light changes around frame 9.
pipeline::PerceptSequence handMade() {
  pipeline::PerceptSequence sequence;
  sequence.source = "hand-made";
  sequence.truth_ids = {"ball", "cup-a", "cup-b"};
  for (int f = 0; f <= 12; ++f) {
    PerceptFrame frame;
    frame.time_s = f * kStep;
    const bool ball_seen = f != 2 && f != 4;
    const double ball_x = f < 5 ? 0.5 : 0.6;  // moved by 10 cm while unseen in frame 4
    if (ball_seen) {
      frame.percepts.push_back(objectAt("ball", ball_x, frame.time_s));
    }
    frame.percepts.push_back(objectAt("cup-a", 0.0, frame.time_s));
    if (f == 6) {
      frame.truth_merged[frame.percepts.back().id] = {"cup-b"};
    } else {
      frame.percepts.push_back(objectAt("cup-b", 0.15, frame.time_s));
    }
    frame.truth_visibility = {{"ball", f == 8 ? 0.5 : 1.0}, {"cup-a", 1.0}, {"cup-b", 1.0}};
    sequence.frames.push_back(std::move(frame));
  }
  return sequence;
}

class OracleLabellerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = fs::temp_directory_path() /
            ("anchorlab_labeller_" + std::to_string(static_cast<long>(::getpid())) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".sqlite");
    fs::remove(path_);
  }
  void TearDown() override {
    for (const char* suffix : {"", "-wal", "-shm"}) {
      fs::remove(path_.string() + suffix);
    }
  }

  // Kind of every stored decision by (frame index, percept id).
  std::map<std::pair<int, std::string>, std::string> kindsOf(const LabelStore& store) const {
    std::map<std::pair<int, std::string>, std::string> kinds;
    for (const LabelRow& row : store.rows()) {
      kinds[{static_cast<int>(std::lround(row.frame_time_s / kStep)), row.percept_id}] = row.kind;
    }
    return kinds;
  }

  OracleLabeller::Params params() const {
    OracleLabeller::Params p;
    p.routine_frame_stride = 10;
    p.light_changing_s = {{0.85, 0.95}};
    p.max_negatives_per_positive = 0.0;  // every row, to see every decision
    return p;
  }

  fs::path path_;
};

TEST_F(OracleLabellerTest, EveryHardDecisionGetsItsKindAndRoutineOnesFollowTheStride) {
  const OracleLabeller::Params p = params();
  LabelStore store = LabelStore::open(path_.string());
  pipeline::SequenceSource source(handMade());
  const OracleLabeller labeller(p, {}, std::make_shared<anchoring::RuleMatcher>());
  const OracleLabeller::Counts counts = labeller.label(source, store, "hand-made");
  const auto kinds = kindsOf(store);
  const auto kind = [&](int frame, const std::string& percept) {
    const auto found = kinds.find({frame, percept});
    return found == kinds.end() ? std::string("(not labelled)") : found->second;
  };
  EXPECT_EQ(kind(0, "ball"), "(not labelled)");  // no anchors yet: nothing to decide against
  EXPECT_EQ(kind(1, "cup-a"), "twins");
  EXPECT_EQ(kind(1, "cup-b"), "twins");
  EXPECT_EQ(kind(1, "ball"), "(not labelled)");      // routine, off the stride
  EXPECT_EQ(kind(3, "ball"), "reappearance");        // unseen in frame 2, back where it was
  EXPECT_EQ(kind(5, "ball"), "moved-while-hidden");  // unseen in frame 4, 10 cm on
  EXPECT_EQ(kind(6, "cup-a"), "merge-split");        // its segment covers cup-b
  EXPECT_EQ(kind(7, "cup-a"), "merge-split");        // the frame after
  EXPECT_EQ(kind(7, "cup-b"), "merge-split");        // out of the merge (not a plain reappearance)
  EXPECT_EQ(kind(8, "ball"), "partial-occlusion");
  EXPECT_EQ(kind(9, "ball"), "light-change");
  EXPECT_EQ(kind(9, "cup-a"), "twins");    // twins come before light changes
  EXPECT_EQ(kind(10, "ball"), "routine");  // on the stride
  EXPECT_EQ(kind(11, "ball"), "(not labelled)");
  EXPECT_EQ(counts.decisions_by_kind.at("merge-split"), 3u);
  EXPECT_EQ(counts.decisions, store.decisionCount());
  // The reappearances are labelled 1 for the ball's own anchor.
  for (const LabelRow& row : store.rows()) {
    if (row.percept_id == "ball" && row.label == 1) {
      EXPECT_EQ(row.anchor_id.rfind("ball-", 0), 0u) << row.anchor_id;
    }
  }
}

TEST_F(OracleLabellerTest, BalancingKeepsAtMostAsManyNegativesAsPositivesPerKind) {
  OracleLabeller::Params p = params();
  p.max_negatives_per_positive = 1.0;
  p.routine_frame_stride = 1;  // many routine decisions with two negatives each
  LabelStore store = LabelStore::open(path_.string());
  pipeline::SequenceSource source(handMade());
  const OracleLabeller labeller(p, {}, std::make_shared<anchoring::RuleMatcher>());
  const OracleLabeller::Counts counts = labeller.label(source, store, "hand-made");
  std::map<std::string, std::pair<int, int>> by_kind;  // kind → (positives, negatives)
  for (const LabelRow& row : store.rows()) {
    (row.label == 1 ? by_kind[row.kind].first : by_kind[row.kind].second) += 1;
  }
  ASSERT_FALSE(by_kind.empty());
  for (const auto& [kind, classes] : by_kind) {
    EXPECT_LE(classes.second, classes.first) << kind;
  }
  EXPECT_GT(counts.negatives_dropped, 0u);
  EXPECT_EQ(counts.rows, store.rowCount());
}

Decision decisionOf(const std::string& kind, int positives, int negatives) {
  Decision decision;
  decision.kind = kind;
  for (int i = 0; i < positives + negatives; ++i) {
    decision.candidates.push_back({"a" + std::to_string(i), {}, i < positives ? 1 : 0});
  }
  return decision;
}

TEST(OracleLabellerBalanceTest, SubsamplesNegativesPerKindSeeded) {
  std::vector<Decision> decisions = {decisionOf("twins", 1, 2), decisionOf("twins", 1, 2),
                                     decisionOf("twins", 0, 2), decisionOf("routine", 1, 0),
                                     decisionOf("reappearance", 1, 1)};
  std::vector<Decision> again = decisions;
  EXPECT_EQ(OracleLabeller::balance(decisions, 1.0, 7), 4u);  // twins: 6 negatives, keep 2
  std::map<std::string, std::pair<int, int>> by_kind;
  for (const Decision& decision : decisions) {
    for (const auto& candidate : decision.candidates) {
      (candidate.label == 1 ? by_kind[decision.kind].first : by_kind[decision.kind].second) += 1;
    }
  }
  EXPECT_EQ(by_kind["twins"], std::make_pair(2, 2));
  EXPECT_EQ(by_kind["routine"], std::make_pair(1, 0));
  EXPECT_EQ(by_kind["reappearance"], std::make_pair(1, 1));
  // The same seed keeps the same rows; no decision is left empty.
  OracleLabeller::balance(again, 1.0, 7);
  ASSERT_EQ(again.size(), decisions.size());
  for (std::size_t d = 0; d < decisions.size(); ++d) {
    ASSERT_EQ(again[d].candidates.size(), decisions[d].candidates.size());
    EXPECT_FALSE(decisions[d].candidates.empty());
    for (std::size_t c = 0; c < decisions[d].candidates.size(); ++c) {
      EXPECT_EQ(again[d].candidates[c].anchor_id, decisions[d].candidates[c].anchor_id);
    }
  }
  // A ratio of 0 keeps everything.
  std::vector<Decision> all = {decisionOf("twins", 1, 5)};
  EXPECT_EQ(OracleLabeller::balance(all, 0.0, 7), 0u);
  EXPECT_EQ(all[0].candidates.size(), 6u);
}

}  // namespace
}  // namespace anchorlab::learning
