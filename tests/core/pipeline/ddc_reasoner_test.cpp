#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include <anchorlab/anchoring/rule_matcher.hpp>
#include <anchorlab/anchoring/similarity.hpp>
#include <anchorlab/common/error.hpp>
#include <anchorlab/learning/label_store.hpp>
#include <anchorlab/learning/oracle_labeller.hpp>
#include <anchorlab/pipeline/ddc_reasoner.hpp>
#include <anchorlab/pipeline/replay_runner.hpp>
#include <anchorlab/pipeline/run_report.hpp>
#include <anchorlab/pipeline/sequence_source.hpp>

#include "../reasoning/prolog_test_support.hpp"
#include "support/percept_factory.hpp"

namespace anchorlab::pipeline {
namespace {

namespace fs = std::filesystem;
using test::makePercept;

const Eigen::Vector3d kCupSize(0.09, 0.09, 0.10);
const Eigen::Vector3d kBlockSize(0.04, 0.04, 0.04);

anchoring::Percept cup(const std::string& truth, double x, double y, double t) {
  anchoring::Percept percept = makePercept(truth, "cup", 0, {x, y, 0.05}, kCupSize, t);
  percept.truth_id = truth;
  return percept;
}

anchoring::Percept block(double x, double y, double t) {
  anchoring::Percept percept = makePercept("block", "block", 120, {x, y, 0.02}, kBlockSize, t);
  percept.truth_id = "block";
  return percept;
}

// A small shell game at 10 Hz: the block vanishes under cup-b (x = 0) at 0.5 s, cup-b travels
// 0.5 m to the right while cup-a stays, then at 3.5 s cup-b is lifted off and the block is seen
// where cup-b went: too far, after too long, for anchoring alone to take it for the same block.
// `cup_a_y`: where cup-a stands (0.08: near enough to the block to hold it as well).
PerceptSequence shellGame(double cup_a_y) {
  PerceptSequence sequence;
  sequence.source = "test:shell-game";
  sequence.truth_ids = {"block", "cup-a", "cup-b"};
  for (int i = 0; i < 40; ++i) {
    const double t = 0.1 * i;
    PerceptFrame frame;
    frame.time_s = t;
    const double cup_b_x = i < 10 ? 0.0 : std::min(0.5, 0.03 * (i - 10));
    frame.percepts.push_back(cup("cup-a", 0.0, cup_a_y, t));
    frame.percepts.push_back(cup("cup-b", cup_b_x, 0.0, t));
    if (i < 5) {
      frame.percepts.push_back(block(0.0, 0.0, t));
    } else if (i >= 35) {
      frame.percepts.back().position_m.z() = 0.2;  // cup-b lifted
      frame.percepts.push_back(block(0.5, 0.0, t));
    } else {
      frame.truth_holders["block"] = "cup-b";
    }
    for (std::size_t p = 0; p < frame.percepts.size(); ++p) {
      frame.percepts[p].id = "p" + std::to_string(p);
    }
    sequence.frames.push_back(std::move(frame));
  }
  return sequence;
}

struct Played {
  RunSummary summary;
  std::vector<std::shared_ptr<const Snapshot>> snapshots;
};

Played play(PerceptSequence sequence, std::shared_ptr<Reasoner> reasoner,
            bool position_from_particles = true) {
  SequenceSource source(std::move(sequence));
  anchoring::AnchoringSystem::Params params;
  params.position_from_particles = position_from_particles;
  anchoring::AnchoringSystem system(params, std::make_shared<anchoring::RuleMatcher>());
  ReplayRunner runner(source, system);
  runner.setReasoner(std::move(reasoner));
  RunReportBuilder report(source);
  Played played;
  while (!runner.finished()) {
    played.snapshots.push_back(runner.step());
    report.addFrame(*played.snapshots.back());
  }
  played.summary = report.summary();
  return played;
}

std::shared_ptr<DdcReasoner> shippedReasoner(std::size_t particles = 200) {
  DdcReasoner::Params params;
  params.filter.particles = particles;
  return std::make_shared<DdcReasoner>(params);
}

const AnchorSummary* anchorIn(const Snapshot& snapshot, const std::string& id) {
  for (const AnchorSummary& anchor : snapshot.anchors) {
    if (anchor.id == id) {
      return &anchor;
    }
  }
  return nullptr;
}

TEST(DdcReasonerTest, AnchorIdsAreQuotedInQueriesAndUnquotedInAnswers) {
  const std::set<std::string> ids = {"block-1", "cup-1", "cup-12"};
  EXPECT_EQ(quoteAnchorIds("under(block-1, C)", ids), "under('block-1', C)");
  EXPECT_EQ(quoteAnchorIds("under(X, cup-12), \\+ under(X, cup-1)", ids),
            "under(X, 'cup-12'), \\+ under(X, 'cup-1')");
  EXPECT_EQ(quoteAnchorIds("under('block-1', C), mycup-1", ids), "under('block-1', C), mycup-1");
  EXPECT_EQ(unquoteAnchorIds("under('block-1','cup-12')", ids), "under(block-1,cup-12)");
  anchoring::RelationBelief relation;
  ASSERT_TRUE(parseRelation("under('block-1','cup-2')", relation));
  EXPECT_EQ(relation.text(), "under(block-1, cup-2)");
  EXPECT_FALSE(parseRelation("pos('block-1')", relation));
  EXPECT_FALSE(parseRelation("near('a', [1, 2])", relation));
}

TEST(DdcReasonerTest, ShippedModelsLoadByNameAndMatchTheFilesOnDisk) {
  for (const reasoning::BuiltinModel& model : reasoning::builtinModels()) {
    DdcReasoner::Params params;
    params.model = model.name;
    params.filter.particles = 10;
    EXPECT_NO_THROW(DdcReasoner reasoner(params)) << model.name;
    const std::string file = model.name.substr(std::string("builtin:").size());
    std::ifstream in(std::string(ANCHORLAB_SOURCE_DIR) + "/" + file);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_EQ(text.str(), model.text) << file;
  }
  DdcReasoner::Params missing;
  missing.model = "builtin:models/reasoning/nothing.pl";
  EXPECT_THROW(DdcReasoner reasoner(missing), InputError);
}

TEST(DdcReasonerTest, AnIncludedFileWithAnErrorIsNamed) {
  const std::string inner =
      reasoning::test::writeTempFile("inner.pl", "pos(A):t+1 ~ gaussian(P <- q.\n");
  const std::string outer = reasoning::test::writeTempFile(
      "outer.pl", ":- include('" + fs::path(inner).filename().string() + "').\n");
  DdcReasoner::Params params;
  params.model = outer;
  try {
    DdcReasoner reasoner(params);
    FAIL() << "a broken include loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(outer + ":1:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(inner + ":1:"), std::string::npos) << e.what();
  }
}

// The shell game: with the reasoner the hidden block follows its cup, is believed under it, and
// is re-acquired under its old anchor; without, it gets a new one.
TEST(DdcReasonerTest, AHiddenBlockFollowsItsCupAndIsReacquired) {
  const Played alone = play(shellGame(0.3), nullptr);
  EXPECT_EQ(alone.summary.reacquired_after_unseen, 0u);
  EXPECT_EQ(alone.summary.spurious_acquisitions, 1u);

  const Played reasoned = play(shellGame(0.3), shippedReasoner());
  EXPECT_EQ(reasoned.summary.reacquired_after_unseen, 1u);
  EXPECT_EQ(reasoned.summary.spurious_acquisitions, 0u);
  EXPECT_EQ(reasoned.summary.tracks, 1u);
  // Just before the reveal: tracked at cup-b's place, under cup-b.
  const Snapshot& before = *reasoned.snapshots[34];
  const AnchorSummary* hidden = anchorIn(before, "block-1");
  ASSERT_NE(hidden, nullptr);
  EXPECT_EQ(hidden->state, anchoring::AnchorState::kTracked);
  ASSERT_TRUE(hidden->belief.has_value());
  EXPECT_NEAR(hidden->belief->mean_m.x(), 0.5, 0.03);
  EXPECT_NEAR(hidden->belief->mean_m.y(), 0.0, 0.03);
  EXPECT_EQ(hidden->belief->particle_count, 200u);
  bool under_cup = false;
  for (const anchoring::RelationBelief& relation : hidden->belief->relations) {
    if (relation.relation == "under") {
      EXPECT_EQ(relation.object, "cup-2");
      EXPECT_GT(relation.probability, 0.99);
      under_cup = true;
    }
  }
  EXPECT_TRUE(under_cup);
  ASSERT_EQ(reasoned.summary.hidden_spells.size(), 1u);
  const HiddenSpell& spell = reasoned.summary.hidden_spells[0];
  EXPECT_EQ(spell.holder_anchor, "cup-2");
  EXPECT_TRUE(spell.rightHolder());
  EXPECT_TRUE(spell.reacquired());
}

// Two cups near the block when it vanishes: the belief is split between them and its mean lies
// between the cups, near neither. Where the block reappears (under cup-b), the similarity over
// the particles is higher than the similarity to the mean.
TEST(DdcReasonerTest, ATwoModeBeliefIsKeptAndComparedByItsParticles) {
  SequenceSource source(shellGame(0.08));
  anchoring::AnchoringSystem system({}, std::make_shared<anchoring::RuleMatcher>());
  ReplayRunner runner(source, system);
  runner.setReasoner(shippedReasoner(400));
  std::shared_ptr<const Snapshot> before;
  for (int i = 0; i < 35; ++i) {
    before = runner.step();
  }
  const AnchorSummary* hidden = anchorIn(*before, "block-1");
  ASSERT_NE(hidden, nullptr);
  ASSERT_TRUE(hidden->belief.has_value());
  double under_a = 0.0, under_b = 0.0;
  for (const anchoring::RelationBelief& relation : hidden->belief->relations) {
    if (relation.relation == "under") {
      (relation.object == "cup-1" ? under_a : under_b) = relation.probability;
    }
  }
  EXPECT_NEAR(under_a, 0.5, 0.1);
  EXPECT_NEAR(under_b, 0.5, 0.1);
  EXPECT_NEAR(under_a + under_b, 1.0, 1e-9);

  const anchoring::Percept reappearing = block(0.5, 0.0, 3.5);
  double by_particles = 0.0;
  for (const anchoring::Candidate& candidate : system.bestCandidates(reappearing, 3.5, 5)) {
    if (candidate.anchor_id == "block-1") {
      by_particles = candidate.similarities[2];
    }
  }
  const double by_mean =
      anchoring::positionSimilarity(hidden->belief->mean_m, reappearing.position_m);
  // Half the particles sit on the percept (similarity 1), half 0.5 m away (0.61).
  EXPECT_NEAR(by_particles, 0.5 * 1.0 + 0.5 * std::exp(-0.5), 0.06);
  EXPECT_GT(by_particles, by_mean);
}

TEST(DdcReasonerTest, QueriesAnswerWithProbabilities) {
  const std::shared_ptr<DdcReasoner> reasoner = shippedReasoner(100);
  PerceptSequence game = shellGame(0.3);
  game.frames.resize(20);  // stop while the block is hidden
  play(game, reasoner);
  const std::vector<ReasonerAnswer> answers = reasoner->query("under(block-1, C)");
  ASSERT_EQ(answers.size(), 1u);
  EXPECT_EQ(answers[0].instance, "under(block-1,cup-2)");
  EXPECT_NEAR(answers[0].probability, 1.0, 1e-9);
  EXPECT_TRUE(reasoner->query("under(cup-1, C)").empty());
  EXPECT_THROW(reasoner->query("under(block-1, "), std::runtime_error);
}

// A model that raises at run time disables the reasoner with a warning; anchoring goes on.
TEST(DdcReasonerTest, AModelErrorAtRunTimeDisablesTheReasonerVisibly) {
  const std::string path = reasoning::test::writeTempFile("broken.pl", R"(
pos(A):t+1 ~ val(P) <- observation(pos(A)) ~= P.
hidden(A):t+1 <- observation(unseen(A)) ~= true, X is foo + 1, X > 0.
)");
  DdcReasoner::Params params;
  params.model = path;
  params.filter.particles = 10;
  const Played played = play(shellGame(0.3), std::make_shared<DdcReasoner>(params));
  std::size_t warnings = 0;
  for (const auto& snapshot : played.snapshots) {
    warnings += snapshot->warnings.size();
    if (!snapshot->warnings.empty()) {
      EXPECT_NE(snapshot->warnings[0].find("reasoning disabled at 0.500 s"), std::string::npos)
          << snapshot->warnings[0];
      EXPECT_NE(snapshot->warnings[0].find("foo"), std::string::npos) << snapshot->warnings[0];
    }
  }
  EXPECT_EQ(warnings, 1u);
  EXPECT_EQ(played.snapshots.back()->reasoner.rfind("disabled: ", 0), 0u);
  EXPECT_EQ(played.summary.frames, 40u);
  EXPECT_EQ(played.summary.reacquired_after_unseen, 0u);  // anchoring alone from 0.5 s
}

// Labelling with the reasoner: the reappearance's true pair holds the similarities the running
// system compares, the block's position where the reasoner believed it was (under cup-b).
TEST(DdcReasonerTest, LabelsWithTheReasonerCompareTheBelief) {
  const fs::path store_path =
      fs::temp_directory_path() / ("anchorlab_coupling_" + std::to_string(::getpid()) + ".sqlite");
  fs::remove(store_path);
  double with_reasoner = 0.0, without = 0.0;
  for (const bool reasoning : {true, false}) {
    learning::LabelStore store = learning::LabelStore::open(store_path.string());
    const learning::OracleLabeller labeller({}, {}, std::make_shared<anchoring::RuleMatcher>());
    SequenceSource source(shellGame(0.3));
    const std::shared_ptr<DdcReasoner> reasoner = reasoning ? shippedReasoner(100) : nullptr;
    const std::string session = reasoning ? "with" : "without";
    labeller.label(source, store, session, reasoner.get());
    for (const learning::LabelRow& row : store.rows()) {
      if (row.session == session && row.label == 1 && row.anchor_id == "block-1" &&
          std::abs(row.frame_time_s - 3.5) < 1e-9) {
        (reasoning ? with_reasoner : without) = row.similarities[2];
      }
    }
  }
  fs::remove(store_path);
  EXPECT_NEAR(without, std::exp(-0.5), 0.01);  // last seen 0.5 m away
  EXPECT_GT(with_reasoner, 0.95);              // believed under cup-b, where it reappears
}

// An object that vanishes with nothing near to hide it is tracked for 150 frames, then let go:
// lost, not tracked forever.
TEST(DdcReasonerTest, ABeliefNothingExplainsIsLetGo) {
  PerceptSequence sequence;
  sequence.source = "test:gone";
  for (int i = 0; i < 170; ++i) {
    PerceptFrame frame;
    frame.time_s = i / 30.0;
    if (i < 5) {
      frame.percepts.push_back(block(0.0, 0.0, frame.time_s));
      frame.percepts.back().id = "p0";
    }
    sequence.frames.push_back(std::move(frame));
  }
  const Played played = play(sequence, shippedReasoner(50));
  EXPECT_EQ(anchorIn(*played.snapshots[100], "block-1")->state, anchoring::AnchorState::kTracked);
  EXPECT_EQ(anchorIn(*played.snapshots[154], "block-1")->state, anchoring::AnchorState::kTracked);
  EXPECT_EQ(anchorIn(*played.snapshots[156], "block-1")->state, anchoring::AnchorState::kLost);
  EXPECT_EQ(anchorIn(*played.snapshots[169], "block-1")->state, anchoring::AnchorState::kLost);
}

// Five blocks, each under its own cup, vanish one after another: the filter keeps the most
// recently hidden max_hidden, and lets the ones hidden longest go (lost, for the matcher).
TEST(DdcReasonerTest, AtMostMaxHiddenAnchorsAreKeptTheLongestHiddenAreLetGo) {
  PerceptSequence sequence;
  sequence.source = "test:many-hidden";
  for (int i = 0; i < 40; ++i) {
    PerceptFrame frame;
    frame.time_s = 0.1 * i;
    for (int k = 0; k < 5; ++k) {
      frame.percepts.push_back(cup("cup-" + std::to_string(k), 0.3 * k, 0.0, frame.time_s));
      if (i < 5 + 5 * k) {  // block k vanishes under cup k at 0.5 + 0.5 k s
        anchoring::Percept b = block(0.3 * k, 0.0, frame.time_s);
        b.truth_id = "block-" + std::to_string(k);
        frame.percepts.push_back(b);
      }
    }
    for (std::size_t p = 0; p < frame.percepts.size(); ++p) {
      frame.percepts[p].id = "p" + std::to_string(p);
    }
    sequence.frames.push_back(std::move(frame));
  }
  const auto tracked = [](const Snapshot& snapshot) {
    std::vector<std::string> ids;
    for (const AnchorSummary& anchor : snapshot.anchors) {
      if (anchor.state == anchoring::AnchorState::kTracked) {
        ids.push_back(anchor.id);
      }
    }
    return ids;
  };
  DdcReasoner::Params params;
  params.filter.particles = 50;
  params.max_hidden = 2;
  const Played capped = play(sequence, std::make_shared<DdcReasoner>(params));
  // The blocks were acquired in the order of their cups: block-1 (under cup-1) … block-5.
  const Snapshot& last = *capped.snapshots.back();
  EXPECT_EQ(tracked(last), (std::vector<std::string>{"block-4", "block-5"}));
  EXPECT_EQ(anchorIn(last, "block-1")->state, anchoring::AnchorState::kLost);
  ASSERT_NE(anchorIn(last, "block-5"), nullptr);
  EXPECT_TRUE(anchorIn(last, "block-5")->belief.has_value());
  // With room for all, all five stay under their cups.
  params.max_hidden = 5;
  const Played roomy = play(sequence, std::make_shared<DdcReasoner>(params));
  EXPECT_EQ(tracked(*roomy.snapshots.back()).size(), 5u);
}

TEST(DdcReasonerTest, TheSameSeedGivesTheSameBeliefs) {
  const Played first = play(shellGame(0.08), shippedReasoner(100));
  const Played second = play(shellGame(0.08), shippedReasoner(100));
  const AnchorSummary* a = anchorIn(*first.snapshots[20], "block-1");
  const AnchorSummary* b = anchorIn(*second.snapshots[20], "block-1");
  ASSERT_TRUE(a && b && a->belief && b->belief);
  EXPECT_EQ(a->belief->mean_m, b->belief->mean_m);
}

}  // namespace
}  // namespace anchorlab::pipeline
