#include <filesystem>
#include <memory>

#include <gtest/gtest.h>

#include <anchorlab/anchoring/rule_matcher.hpp>
#include <anchorlab/pipeline/annotation_session.hpp>

#include "support/percept_factory.hpp"

namespace anchorlab::pipeline {
namespace {

using anchoring::AnchoringAction;
using anchoring::AnchoringSystem;
using anchoring::AnchorState;
using anchoring::Percept;

/// A red cup at x, and optionally a second red cup at x + 0.3, at `time_s`.
std::vector<Percept> cups(double time_s, double x_m, bool second = false) {
  std::vector<Percept> percepts = {
      test::makePercept("p0", "cup", 0.0, {x_m, 0.0, 0.8}, {0.08, 0.08, 0.1}, time_s)};
  if (second) {
    percepts.push_back(
        test::makePercept("p1", "cup", 0.0, {x_m + 0.3, 0.0, 0.8}, {0.08, 0.08, 0.1}, time_s));
  }
  return percepts;
}

struct AnnotationSessionTest : ::testing::Test {
  AnnotationSessionTest()
      : path((std::filesystem::temp_directory_path() /
              ("anchorlab-annotation-" + std::to_string(::getpid()) + ".sqlite"))
                 .string()),
        system({}, std::make_shared<anchoring::RuleMatcher>()) {
    std::filesystem::remove(path);
    session.emplace(learning::LabelStore::open(path),
                    AnnotationSession::Params{"ada", "test session"});
  }
  ~AnnotationSessionTest() override {
    session.reset();
    for (const char* suffix : {"", "-wal", "-shm"}) {
      std::filesystem::remove(path + suffix);
    }
  }

  /// Processes a frame the way the window's worker does.
  std::shared_ptr<const Snapshot> play(const std::vector<Percept>& percepts, double time_s) {
    corrections = session->applyCorrections(system);
    session->beforeFrame(system);
    const anchoring::FrameDecision decision = system.process(percepts, time_s);
    auto snapshot = std::make_shared<const Snapshot>(makeSnapshot(system, percepts, decision, 0));
    session->afterFrame(percepts, decision, snapshot);
    return snapshot;
  }

  const AnchorSummary* anchor(const Snapshot& s, const std::string& id) {
    for (const AnchorSummary& a : s.anchors) {
      if (a.id == id) {
        return &a;
      }
    }
    return nullptr;
  }

  std::string path;
  std::vector<std::string> corrections;
  AnchoringSystem system;
  std::optional<AnnotationSession> session;
};

TEST_F(AnnotationSessionTest, NewObjectLabelsEveryCandidateZeroAndAcquires) {
  play(cups(0.0, 0.0), 0.0);
  const auto automatic = play(cups(0.1, 0.01), 0.1);
  ASSERT_EQ(automatic->percepts[0].anchor_id, "cup-1");  // the matcher re-acquired it

  const auto candidates = session->candidates("p0", 3, 5.0);
  ASSERT_EQ(candidates.size(), 1u);
  const auto annotated = session->decide(system, "p0", candidates, std::nullopt, 5.0);
  EXPECT_EQ(annotated->frame, automatic->frame);
  EXPECT_EQ(annotated->percepts[0].anchor_id, "cup-2");
  EXPECT_EQ(annotated->percepts[0].action, AnchoringAction::kAcquire);
  EXPECT_EQ(anchor(*annotated, "cup-1")->state, AnchorState::kLost);
  EXPECT_EQ(system.world().anchors().size(), 2u);

  // The row holds exactly what the core computed for the pair.
  const auto rows = session->store().rows();
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].annotator, "ada");
  EXPECT_EQ(rows[0].session, "test session");
  EXPECT_EQ(rows[0].percept_id, "p0");
  EXPECT_EQ(rows[0].anchor_id, "cup-1");
  EXPECT_EQ(rows[0].similarities, candidates[0].similarities);
  EXPECT_DOUBLE_EQ(rows[0].frame_time_s, 0.1);
  EXPECT_DOUBLE_EQ(rows[0].k_s, 5.0);
  EXPECT_EQ(rows[0].label, 0);
  EXPECT_EQ(session->counts().decisions, 1u);
  EXPECT_EQ(session->counts().non_matches, 1u);
}

TEST_F(AnnotationSessionTest, UndoRemovesTheLabelsAndRevertsTheActionRedoRestoresBoth) {
  play(cups(0.0, 0.0), 0.0);
  play(cups(0.1, 0.01), 0.1);
  session->decide(system, "p0", session->candidates("p0", 3, std::nullopt), std::nullopt, 1.0);
  ASSERT_EQ(system.world().anchors().size(), 2u);

  const auto undone = session->undo(system);
  ASSERT_TRUE(undone.done);
  ASSERT_NE(undone.snapshot, nullptr);
  EXPECT_EQ(undone.snapshot->percepts[0].anchor_id, "cup-1");
  EXPECT_EQ(system.world().anchors().size(), 1u);
  EXPECT_EQ(session->store().decisionCount(), 0u);
  EXPECT_EQ(session->counts().decisions, 0u);
  EXPECT_FALSE(session->undo(system).done);

  const auto redone = session->redo(system);
  ASSERT_TRUE(redone.done);
  EXPECT_EQ(redone.snapshot->percepts[0].anchor_id, "cup-2");
  EXPECT_EQ(session->store().decisionCount(), 1u);
  EXPECT_FALSE(session->canRedo());
}

TEST_F(AnnotationSessionTest, ChoosingAnAnchorLabelsItOneAndTakesItFromTheOtherPercept) {
  play(cups(0.0, 0.0, true), 0.0);  // cup-1 at 0, cup-2 at 0.3
  const auto automatic = play(cups(0.1, 0.0, true), 0.1);
  ASSERT_EQ(automatic->percepts[0].anchor_id, "cup-1");
  ASSERT_EQ(automatic->percepts[1].anchor_id, "cup-2");

  // The person says p0 is cup-2: p1, which had cup-2, becomes a new object.
  const auto shown = session->candidates("p0", 2, std::nullopt);
  ASSERT_EQ(shown.size(), 2u);
  const auto annotated = session->decide(system, "p0", shown, std::string("cup-2"), 2.0);
  EXPECT_EQ(annotated->percepts[0].anchor_id, "cup-2");
  EXPECT_EQ(annotated->percepts[0].action, AnchoringAction::kReacquire);
  EXPECT_EQ(annotated->percepts[1].anchor_id, "cup-3");
  const auto rows = session->store().rows();
  ASSERT_EQ(rows.size(), 2u);
  for (const learning::LabelRow& row : rows) {
    EXPECT_EQ(row.label, row.anchor_id == "cup-2" ? 1 : 0);
  }
  EXPECT_EQ(session->counts().matches, 1u);
  EXPECT_THROW(session->decide(system, "p0", shown, std::string("cup-9"), 2.0),
               std::invalid_argument);
  EXPECT_THROW(session->decide(system, "p7", shown, std::nullopt, 2.0), std::invalid_argument);
}

TEST_F(AnnotationSessionTest, AfterTheRunGoesOnUndoOnlyRemovesTheLabels) {
  play(cups(0.0, 0.0), 0.0);
  play(cups(0.1, 0.01), 0.1);
  session->decide(system, "p0", session->candidates("p0", 3, std::nullopt), std::nullopt, 1.0);
  play(cups(0.2, 0.02), 0.2);
  const std::size_t anchors = system.world().anchors().size();
  const auto undone = session->undo(system);
  EXPECT_TRUE(undone.done);
  EXPECT_EQ(undone.snapshot, nullptr);
  EXPECT_EQ(system.world().anchors().size(), anchors);
  EXPECT_EQ(session->store().decisionCount(), 0u);
}

TEST_F(AnnotationSessionTest, TheFirstObjectHasNoCandidatesAndNoLabels) {
  play(cups(0.0, 0.0), 0.0);
  const auto shown = session->candidates("p0", 3, std::nullopt);
  EXPECT_TRUE(shown.empty());
  const auto annotated = session->decide(system, "p0", shown, std::nullopt, 1.0);
  EXPECT_EQ(annotated->percepts[0].anchor_id, "cup-1");
  EXPECT_EQ(session->store().decisionCount(), 0u);
  EXPECT_EQ(session->counts().decisions, 1u);
  EXPECT_EQ(session->counts().labels, 0u);
}

TEST_F(AnnotationSessionTest, AnEarlierFrameIsLabelledWithItsOwnSimilarities) {
  play(cups(0.0, 0.0), 0.0);
  const auto second = play(cups(0.5, 0.05), 0.5);
  const auto then = session->candidates("p0", 3, std::nullopt);
  ASSERT_EQ(then.size(), 1u);
  // Two frames later the cup has moved on: its similarities to cup-1 are others now.
  play(cups(1.0, 0.1), 1.0);
  const auto newest = play(cups(1.5, 0.4), 1.5);
  ASSERT_TRUE(session->canAnnotate(second->frame));
  const auto kept = session->candidatesAt(second->frame, "p0", 3, std::nullopt);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].anchor_id, then[0].anchor_id);
  EXPECT_EQ(kept[0].similarities, then[0].similarities);
  EXPECT_EQ(kept[0].score, then[0].score);
  EXPECT_NE(session->candidates("p0", 3, std::nullopt)[0].similarities, then[0].similarities);
  // A window shorter than the time since cup-1 was seen then (0.5 s) leaves no candidate.
  EXPECT_TRUE(session->candidatesAt(second->frame, "p0", 3, 0.2).empty());

  // "It was a new object": the labels of frame 2, nothing re-decided.
  EXPECT_EQ(session->decideAt(system, second->frame, "p0", kept, std::nullopt, 5.0), nullptr);
  const std::vector<learning::LabelRow> rows = session->store().rows();
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_DOUBLE_EQ(rows[0].frame_time_s, 0.5);
  EXPECT_EQ(rows[0].similarities, then[0].similarities);
  EXPECT_EQ(rows[0].label, 0);
  ASSERT_EQ(system.world().anchors().size(), 1u);
  EXPECT_EQ(session->frame(), newest->frame);

  // Undo takes the labels back and leaves the anchors alone.
  const AnnotationSession::Change undone = session->undo(system);
  EXPECT_TRUE(undone.done);
  EXPECT_EQ(undone.snapshot, nullptr);
  EXPECT_EQ(session->store().rowCount(), 0u);
  EXPECT_TRUE(session->redo(system).done);
  EXPECT_EQ(session->store().rows()[0].similarities, then[0].similarities);

  // The newest frame still re-decides as before.
  const auto redecided = session->decideAt(
      system, newest->frame, "p0", session->candidates("p0", 3, std::nullopt), std::nullopt, 5.0);
  ASSERT_NE(redecided, nullptr);
  EXPECT_EQ(redecided->percepts[0].anchor_id, "cup-2");
}

TEST_F(AnnotationSessionTest, FramesNotKeptAreRefused) {
  play(cups(0.0, 0.0), 0.0);
  const auto first = play(cups(0.5, 0.05), 0.5);
  EXPECT_FALSE(session->canAnnotate(first->frame + 5));
  EXPECT_THROW(session->candidatesAt(first->frame + 5, "p0", 3, std::nullopt),
               std::invalid_argument);
  play(cups(1.0, 0.1), 1.0);
  EXPECT_THROW(session->candidatesAt(first->frame, "p9", 3, std::nullopt), std::invalid_argument);
  EXPECT_THROW(session->decideAt(system, first->frame, "p0", {}, std::string("cup-1"), 5.0),
               std::invalid_argument);  // not among the candidates shown
  // A restart (frames going back) forgets the frames kept.
  AnchoringSystem fresh({}, std::make_shared<anchoring::RuleMatcher>());
  system = fresh;
  play(cups(0.0, 0.0), 0.0);
  EXPECT_FALSE(session->canAnnotate(first->frame));
  EXPECT_EQ(session->store().rowCount(), 0u);
}

TEST_F(AnnotationSessionTest, EarlierFramesAreKeptForTheLastHundredSecondsOfStreamTime) {
  // A frame a second, as a node slower than its camera takes them: by count alone, 3000 frames
  // of candidates would reach back (and grow the node's memory for) most of an hour.
  std::vector<std::shared_ptr<const Snapshot>> played;
  for (int i = 0; i <= 130; ++i) {
    played.push_back(play(cups(1.0 * i, 0.0), 1.0 * i));
  }
  EXPECT_FALSE(session->canAnnotate(played[29]->frame));
  EXPECT_THROW(session->candidatesAt(played[29]->frame, "p0", 3, std::nullopt),
               std::invalid_argument);
  EXPECT_TRUE(session->canAnnotate(played[30]->frame));  // 100 s before the newest
  EXPECT_TRUE(session->canAnnotate(played[129]->frame));
  EXPECT_EQ(session->candidatesAt(played[30]->frame, "p0", 3, std::nullopt).size(), 1u);
}

TEST_F(AnnotationSessionTest, ClassLabelsAreStoredAndUndoneLikeDecisions) {
  play(cups(0.0, 0.0), 0.0);
  play(cups(0.5, 0.05), 0.5);
  const auto candidates = session->candidates("p0", 3, std::nullopt);
  session->decide(system, "p0", candidates, std::string("cup-1"), 5.0);
  learning::ClassLabel mug;
  mug.percept_id = "p0";
  mug.frame_time_s = 0.5;
  mug.label = "mug";
  mug.size_m = {0.08, 0.08, 0.1};
  mug.patch_png = {1, 2, 3};
  mug.annotator = "someone else";  // the session's annotator is written
  const std::int64_t id = session->labelClass(mug);
  ASSERT_EQ(session->store().classLabelCount(), 1u);
  EXPECT_EQ(session->store().classLabels()[0].id, id);
  EXPECT_EQ(session->store().classLabels()[0].annotator, "ada");
  EXPECT_EQ(session->store().classLabels()[0].session, "test session");
  EXPECT_EQ(session->counts().decisions, 1u);
  EXPECT_EQ(session->counts().class_labels, 1u);
  // The newest match labels are still the decision's (what the node's monitor mirrors).
  ASSERT_NE(session->newestLabels(), nullptr);
  EXPECT_EQ(session->newestLabels()->percept_id, "p0");

  // Undo takes the class label first, then the decision.
  const AnnotationSession::Change first = session->undo(system);
  EXPECT_TRUE(first.done);
  EXPECT_EQ(first.snapshot, nullptr);  // nothing to re-decide
  EXPECT_EQ(session->store().classLabelCount(), 0u);
  EXPECT_EQ(session->store().decisionCount(), 1u);
  EXPECT_NE(session->undo(system).snapshot, nullptr);
  EXPECT_EQ(session->store().decisionCount(), 0u);
  session->redo(system);
  session->redo(system);
  EXPECT_EQ(session->store().classLabelCount(), 1u);
  EXPECT_EQ(session->store().classLabels()[0].label, "mug");
  EXPECT_EQ(session->counts().class_labels, 1u);

  AnnotationSession storeless(AnnotationSession::Params{});
  EXPECT_THROW(storeless.labelClass(mug), std::logic_error);
}

TEST_F(AnnotationSessionTest, AnEarlierNewAnchorSaidToBeAnotherIsMergedFromTheNextFrame) {
  play(cups(0.0, 0.0), 0.0);
  // The cup jumps: the matcher makes a new anchor of it, and keeps it.
  const auto jumped = play(cups(0.5, 1.0), 0.5);
  ASSERT_EQ(jumped->percepts[0].anchor_id, "cup-2");
  ASSERT_EQ(jumped->percepts[0].action, AnchoringAction::kAcquire);
  play(cups(1.0, 1.01), 1.0);
  const auto shown = session->candidatesAt(jumped->frame, "p0", 3, std::nullopt);
  ASSERT_EQ(shown.size(), 1u);
  ASSERT_EQ(shown[0].anchor_id, "cup-1");
  // "It was cup-1": stored with frame 2's similarities, and cup-2 is cup-1 from the next frame.
  EXPECT_EQ(session->decideAt(system, jumped->frame, "p0", shown, std::string("cup-1"), 5.0),
            nullptr);
  EXPECT_EQ(session->pendingCorrection(), "cup-2 is cup-1");
  EXPECT_EQ(system.world().anchors().size(), 2u);  // nothing changes before the next frame
  const auto next = play(cups(1.5, 1.02), 1.5);
  ASSERT_EQ(corrections.size(), 1u);
  EXPECT_EQ(corrections[0], "cup-2 is cup-1 from frame 4 on");
  ASSERT_EQ(system.world().anchors().size(), 1u);
  const anchoring::Anchor& cup = system.world().anchors()[0];
  EXPECT_EQ(cup.id, "cup-1");
  EXPECT_EQ(cup.observation_count, 4u);  // its own first one, cup-2's two, and this frame's
  EXPECT_EQ(next->percepts[0].anchor_id, "cup-1");
  EXPECT_EQ(next->percepts[0].action, AnchoringAction::kReacquire);
  EXPECT_TRUE(session->pendingCorrection().empty());
  // Undone now, the labels go; the merge has happened and stays.
  EXPECT_TRUE(session->undo(system).done);
  EXPECT_EQ(session->store().rowCount(), 0u);
  play(cups(2.0, 1.03), 2.0);
  EXPECT_TRUE(corrections.empty());
  EXPECT_EQ(system.world().anchors().size(), 1u);
}

TEST_F(AnnotationSessionTest, ACorrectionUndoneBeforeTheNextFrameIsDropped) {
  play(cups(0.0, 0.0), 0.0);
  const auto jumped = play(cups(0.5, 1.0), 0.5);
  play(cups(1.0, 1.01), 1.0);
  const auto shown = session->candidatesAt(jumped->frame, "p0", 3, std::nullopt);
  session->decideAt(system, jumped->frame, "p0", shown, std::string("cup-1"), 5.0);
  session->undo(system);
  EXPECT_TRUE(session->pendingCorrection().empty());
  play(cups(1.5, 1.02), 1.5);
  EXPECT_TRUE(corrections.empty());
  EXPECT_EQ(system.world().anchors().size(), 2u);
  // "A new object" about a re-acquire changes no anchor either: nothing to split from.
  const auto reacquired = play(cups(2.0, 1.03), 2.0);
  play(cups(2.5, 1.04), 2.5);
  session->decideAt(system, reacquired->frame, "p0",
                    session->candidatesAt(reacquired->frame, "p0", 3, std::nullopt), std::nullopt,
                    5.0);
  EXPECT_TRUE(session->pendingCorrection().empty());
}

}  // namespace
}  // namespace anchorlab::pipeline
