#include <memory>

#include <gtest/gtest.h>

#include <anchorlab/anchoring/rule_matcher.hpp>
#include <anchorlab/common/error.hpp>
#include <anchorlab/pipeline/annotation_protocol.hpp>
#include <anchorlab/pipeline/snapshot_json.hpp>

#include "support/percept_factory.hpp"

namespace anchorlab::pipeline {
namespace {

using anchoring::AnchoringAction;
using anchoring::Percept;

std::vector<Percept> cup(double time_s, double x_m) {
  return {test::makePercept("p0", "cup", 0.0, {x_m, 0.0, 0.8}, {0.08, 0.08, 0.1}, time_s)};
}

/// A request and its reply, both through their JSON documents, as they cross between processes.
AnnotationReply ask(AnnotationServer& server, anchoring::AnchoringSystem& system,
                    const AnnotationRequest& request) {
  const AnnotationRequest sent = requestFromJson(requestJson(request), "request");
  return replyFromJson(replyJson(server.handle(sent, system)), "reply");
}

struct AnnotationProtocolTest : ::testing::Test {
  std::shared_ptr<const Snapshot> play(const std::vector<Percept>& percepts, double time_s) {
    server.beforeFrame(system);
    const anchoring::FrameDecision decision = system.process(percepts, time_s);
    auto snapshot = std::make_shared<const Snapshot>(makeSnapshot(system, percepts, decision, 0));
    server.afterFrame(percepts, decision, snapshot);
    return snapshot;
  }

  anchoring::AnchoringSystem system{{}, std::make_shared<anchoring::RuleMatcher>()};
  AnnotationServer server;
};

TEST(SnapshotJsonTest, RoundTripKeepsAnchorsBeliefsEventsAndOutlines) {
  Snapshot snapshot;
  snapshot.frame = 7;
  snapshot.time_s = 0.7;
  snapshot.matcher = "rule";
  snapshot.reasoner = "ddc";
  snapshot.percepts.push_back({"p0", std::string("ball"), "ball-1", AnchoringAction::kReacquire});
  AnchorSummary ball;
  ball.id = "ball-1";
  ball.class_label = "ball";
  ball.color_word = "red";
  ball.position_m = {0.1, 0.2, 0.3};
  ball.size_m = {0.05, 0.05, 0.05};
  ball.observation_count = 4;
  AnchorSummary block = ball;
  block.id = "block-1";
  block.state = anchoring::AnchorState::kTracked;
  anchoring::TrackBelief belief;
  belief.time_s = 0.7;
  belief.mean_m = {1.0, 2.0, 3.0};
  belief.covariance_m2(0, 1) = 0.25;
  belief.particle_count = 300;
  belief.relations.push_back({"under", "block-1", "cup-2", 0.91});
  block.belief = belief;
  snapshot.anchors = {ball, block};
  anchoring::AnchoringEvent event;
  event.frame = 7;
  event.action = AnchoringAction::kReacquire;
  event.anchor_id = "ball-1";
  event.percept_id = "p0";
  event.pair = anchoring::Candidate{"ball-1", {1.0, 0.9, 0.8, 0.7, 0.6}, 0.5};
  snapshot.events.push_back(event);
  auto view = std::make_shared<FrameView>();
  view->target_frame = "world";
  view->camera_to_target.translation() = Eigen::Vector3d(0.0, -1.0, 1.5);
  view->table_xy = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}};
  view->outlines.push_back({"p0", {{{1, 2}, {3, 4}, {5, 1}}}, cv::Rect(1, 1, 5, 4)});
  auto workspace = std::make_shared<WorkspacePrism>();
  workspace->base = {{0, 0, 0.015}, {1, 0, 0.015}, {1, 1, 0.015}};
  workspace->top = {{0, 0, 0.6}, {1, 0, 0.6}, {1, 1, 0.6}};
  workspace->max_distance_m = 1.5;
  workspace->area_m2 = 0.5;
  workspace->camera_height_m = 0.46;
  workspace->estimated_at_s = 0.2;
  workspace->description = "support plane 0.46 m below the camera";
  snapshot.workspace = workspace;
  snapshot.view = view;
  snapshot.stage_ms = {{"segmentation", 12.5}};

  const Snapshot back = snapshotFromJson(liveSnapshotJson(snapshot), "test");
  ASSERT_TRUE(back.workspace);
  EXPECT_EQ(back.workspace->base, workspace->base);
  EXPECT_EQ(back.workspace->top, workspace->top);
  EXPECT_EQ(back.workspace->description, workspace->description);
  EXPECT_DOUBLE_EQ(back.workspace->camera_height_m, 0.46);
  ASSERT_TRUE(back.view);
  EXPECT_EQ(back.view->workspace, back.workspace) << "the view draws the snapshot's workspace";
  EXPECT_EQ(back.frame, 7u);
  ASSERT_EQ(back.anchors.size(), 2u);
  EXPECT_EQ(back.anchors[0].color_word, "red");
  EXPECT_EQ(back.anchors[1].state, anchoring::AnchorState::kTracked);
  ASSERT_TRUE(back.anchors[1].belief);
  EXPECT_EQ(back.anchors[1].belief->mean_m, belief.mean_m);
  EXPECT_EQ(back.anchors[1].belief->covariance_m2, belief.covariance_m2);
  EXPECT_EQ(back.anchors[1].belief->relations.at(0).text(), "under(block-1, cup-2)");
  ASSERT_EQ(back.events.size(), 1u);
  ASSERT_TRUE(back.events[0].pair);
  EXPECT_EQ(back.events[0].pair->similarities, event.pair->similarities);
  EXPECT_EQ(back.percepts.at(0).truth_id, std::optional<std::string>("ball"));
  ASSERT_TRUE(back.view);
  EXPECT_EQ(back.view->target_frame, "world");
  EXPECT_TRUE(back.view->camera_to_target.isApprox(view->camera_to_target));
  EXPECT_EQ(back.view->table_xy.size(), 3u);
  ASSERT_EQ(back.view->outlines.size(), 1u);
  EXPECT_EQ(back.view->outlines[0].contours, view->outlines[0].contours);
  EXPECT_EQ(back.view->outlines[0].box, view->outlines[0].box);
  EXPECT_EQ(back.stage_ms, snapshot.stage_ms);
}

TEST(SnapshotJsonTest, MalformedDocumentsNameTheSourceAndTheField) {
  nlohmann::json document = liveSnapshotJson(Snapshot{});
  document.erase("anchors");
  try {
    snapshotFromJson(document, "/anchorlab/snapshot");
    FAIL() << "accepted a snapshot without anchors";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/anchorlab/snapshot"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("anchors"), std::string::npos);
  }
  document = liveSnapshotJson(Snapshot{});
  document["percepts"] = {{{"id", "p0"}, {"truth_id", nullptr}, {"anchor", "a"}, {"action", "?"}}};
  EXPECT_THROW(snapshotFromJson(document, "s"), InputError);
  document = liveSnapshotJson(Snapshot{});
  document["workspace"] = {{"base", {{0, 0, 0}}}, {"top", nlohmann::json::array()}};
  EXPECT_THROW(snapshotFromJson(document, "s"), InputError);
  document.erase("workspace");  // an older node's snapshot
  EXPECT_FALSE(snapshotFromJson(document, "s").workspace);
  EXPECT_THROW(requestFromJson({{"op", "explode"}}, "r"), InputError);
  AnnotationRequest request;
  request.op = "explode";
  EXPECT_THROW(requestFromJson(requestJson(request), "r"), InputError);
  EXPECT_THROW(replyFromJson(nlohmann::json::array(), "r"), InputError);
}

TEST_F(AnnotationProtocolTest, CandidatesDecideUndoRedoTravelAsJson) {
  play(cup(0.0, 0.0), 0.0);
  const auto automatic = play(cup(0.1, 0.01), 0.1);
  ASSERT_EQ(automatic->percepts[0].anchor_id, "cup-1");

  AnnotationRequest request;
  request.client = "monitor-1";
  request.id = 1;
  request.op = "candidates";
  request.frame = automatic->frame;
  request.percept = "p0";
  const AnnotationReply candidates = ask(server, system, request);
  ASSERT_TRUE(candidates.ok) << candidates.error;
  EXPECT_EQ(candidates.client, "monitor-1");
  EXPECT_EQ(candidates.id, 1u);
  ASSERT_EQ(candidates.candidates.size(), 1u);
  EXPECT_EQ(candidates.candidates[0].anchor_id, "cup-1");

  request.id = 2;
  request.op = "decide";
  request.shown = candidates.candidates;
  request.k_s = 5.0;
  const AnnotationReply decided = ask(server, system, request);
  ASSERT_TRUE(decided.ok) << decided.error;
  ASSERT_TRUE(decided.labels);
  EXPECT_EQ(decided.labels->percept_id, "p0");
  ASSERT_EQ(decided.labels->candidates.size(), 1u);
  EXPECT_EQ(decided.labels->candidates[0].label, 0);
  EXPECT_EQ(decided.labels->candidates[0].similarities, candidates.candidates[0].similarities);
  ASSERT_TRUE(decided.snapshot);
  const Snapshot& annotated = *decided.snapshot;
  EXPECT_EQ(annotated.percepts[0].anchor_id, "cup-2");
  EXPECT_EQ(decided.counts.decisions, 1u);
  EXPECT_TRUE(decided.can_undo);

  request.op = "undo";
  const AnnotationReply undone = ask(server, system, request);
  EXPECT_TRUE(undone.changed);
  ASSERT_TRUE(undone.labels);  // the labels the monitor removes
  EXPECT_EQ(undone.labels->candidates[0].anchor_id, "cup-1");
  EXPECT_EQ(undone.snapshot->percepts[0].anchor_id, "cup-1");
  EXPECT_EQ(undone.counts.decisions, 0u);
  EXPECT_TRUE(undone.can_redo);

  request.op = "redo";
  const AnnotationReply redone = ask(server, system, request);
  EXPECT_TRUE(redone.changed);
  ASSERT_TRUE(redone.labels);
  EXPECT_EQ(redone.snapshot->percepts[0].anchor_id, "cup-2");

  request.op = "redo";
  EXPECT_FALSE(ask(server, system, request).changed);
}

TEST_F(AnnotationProtocolTest, AFrameNotKeptOrUnknownPerceptIsAClearRefusal) {
  play(cup(0.0, 0.0), 0.0);
  play(cup(0.1, 0.01), 0.1);
  AnnotationRequest request;
  request.op = "candidates";
  request.frame = 0;  // an earlier frame is kept: its (no) candidates
  request.percept = "p0";
  AnnotationReply reply = ask(server, system, request);
  EXPECT_TRUE(reply.ok) << reply.error;
  EXPECT_TRUE(reply.candidates.empty());
  request.frame = 7;
  reply = ask(server, system, request);
  EXPECT_FALSE(reply.ok);
  EXPECT_NE(reply.error.find("frame 8 is no longer kept"), std::string::npos) << reply.error;
  request.frame = 1;
  request.percept = "p9";
  reply = ask(server, system, request);
  EXPECT_FALSE(reply.ok);
  EXPECT_NE(reply.error.find("p9"), std::string::npos);
}

TEST_F(AnnotationProtocolTest, FreezeAndResume) {
  AnnotationRequest request;
  request.op = "freeze";
  EXPECT_TRUE(ask(server, system, request).frozen);
  EXPECT_TRUE(server.frozen());
  request.op = "resume";
  EXPECT_FALSE(ask(server, system, request).frozen);
}

}  // namespace
}  // namespace anchorlab::pipeline
