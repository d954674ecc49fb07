#include <memory>

#include <gtest/gtest.h>

#include <anchorlab/pipeline/mot_export.hpp>
#include <anchorlab/pipeline/snapshot.hpp>

namespace anchorlab::pipeline {
namespace {

Snapshot frameWith(std::size_t frame, const std::string& anchor_of_cup) {
  // The cup (a percept with an outline) under `anchor_of_cup`, a percept of nothing under
  // "ball-1"; the cup and the block in view; the ball object hidden.
  Snapshot snapshot;
  snapshot.frame = frame;
  snapshot.percepts = {{"p0", std::string("cup-a"), anchor_of_cup}, {"p1", std::nullopt, "ball-1"}};
  for (const std::string& id : {std::string("ball-1"), anchor_of_cup}) {
    AnchorSummary anchor;
    anchor.id = id;
    anchor.position_m = {0.5, -0.25, 0.125};
    snapshot.anchors.push_back(anchor);
  }
  auto view = std::make_shared<FrameView>();
  view->outlines.push_back({"p0", {}, cv::Rect(10, 20, 30, 40)});
  view->outlines.push_back({"p1", {}, cv::Rect()});
  snapshot.view = view;
  snapshot.truth_visibility = {{"ball-a", 0.0}, {"block-a", 0.9}, {"cup-a", 1.0}};
  TruthRegion cup;
  cup.box = cv::Rect(11, 21, 29, 39);
  cup.centre_m = {0.5, -0.25, 0.1};
  snapshot.truth_regions["cup-a"] = cup;
  return snapshot;
}

TEST(MotExport, HypothesesTruthAndTheirNumbering) {
  MotExport mot({"ball-a", "block-a", "cup-a"});
  mot.addFrame(frameWith(0, "cup-1"));
  mot.addFrame(frameWith(1, "cup-2"));
  // Anchors numbered by first appearance: cup-1 1, ball-1 2, cup-2 3. A percept without a
  // mask box gets -1s.
  EXPECT_EQ(mot.hypotheses(),
            "1,1,10,20,30,40,1,0.5000,-0.2500,0.1250\n"
            "1,2,-1,-1,-1,-1,1,0.5000,-0.2500,0.1250\n"
            "2,3,10,20,30,40,1,0.5000,-0.2500,0.1250\n"
            "2,2,-1,-1,-1,-1,1,0.5000,-0.2500,0.1250\n");
  EXPECT_EQ(mot.trackIds(), "id,anchor\n1,cup-1\n2,ball-1\n3,cup-2\n");
  // Truth: block-a (id 2) in view with no region known, cup-a (id 3); the hidden ball-a not.
  EXPECT_EQ(mot.truth(),
            "1,2,-1,-1,-1,-1,1,-1.0000,-1.0000,-1.0000\n"
            "1,3,11,21,29,39,1,0.5000,-0.2500,0.1000\n"
            "2,2,-1,-1,-1,-1,1,-1.0000,-1.0000,-1.0000\n"
            "2,3,11,21,29,39,1,0.5000,-0.2500,0.1000\n");
  EXPECT_EQ(mot.truthIds(), "id,object\n1,ball-a\n2,block-a\n3,cup-a\n");
}

TEST(MotExport, WithoutViewsTheBoxesAreUnknown) {
  Snapshot snapshot = frameWith(4, "cup-1");
  snapshot.view.reset();
  MotExport mot({"cup-a"});
  mot.addFrame(snapshot);
  EXPECT_EQ(mot.hypotheses().substr(0, 19), "5,1,-1,-1,-1,-1,1,0");
}

}  // namespace
}  // namespace anchorlab::pipeline
