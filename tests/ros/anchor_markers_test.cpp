#include <gtest/gtest.h>

#include <anchorlab/common/error.hpp>
#include <anchorlab/ros/anchor_markers.hpp>

namespace anchorlab::ros {
namespace {

pipeline::Snapshot twoAnchors() {
  pipeline::Snapshot snapshot;
  pipeline::AnchorSummary cup;
  cup.id = "cup-1";
  cup.position_m = {0.1, 0.0, 0.8};
  cup.size_m = {0.09, 0.09, 0.1};
  pipeline::AnchorSummary block = cup;
  block.id = "block-1";
  block.state = anchoring::AnchorState::kTracked;
  anchoring::TrackBelief belief;
  belief.mean_m = {0.2, 0.0, 0.8};
  belief.particle_count = 2;
  belief.particles = {{{0.19, 0.0, 0.8}, 0.25}, {{0.21, 0.0, 0.8}, 0.75}};
  block.belief = belief;
  pipeline::AnchorSummary lost = cup;
  lost.id = "ball-1";
  lost.state = anchoring::AnchorState::kLost;
  snapshot.anchors = {cup, block, lost};
  return snapshot;
}

TEST(AnchorMarkers, BoxesIdsAndParticlesPerAnchorAndLostOnesDeleted) {
  std_msgs::Header header;
  header.frame_id = "kinect2_rgb_optical_frame";
  header.stamp = ::ros::Time(1700000000, 5);
  const visualization_msgs::MarkerArray markers = anchorMarkers(twoAnchors(), header);
  ASSERT_EQ(markers.markers.size(), 9u);
  std::vector<std::string> texts;
  for (const visualization_msgs::Marker& m : markers.markers) {
    EXPECT_EQ(m.header.stamp, header.stamp);
    EXPECT_EQ(m.header.frame_id, header.frame_id);
    if (m.ns == "ids" && m.action == visualization_msgs::Marker::ADD) {
      texts.push_back(m.text);
    }
    if (m.ns == "anchors" && m.id == 1) {
      EXPECT_DOUBLE_EQ(m.pose.position.x, 0.2) << "a tracked box sits at its belief";
    }
    if (m.ns == "particles" && m.id == 1) {
      EXPECT_EQ(m.points.size(), 2u);
    }
    if (m.id == 2) {
      EXPECT_EQ(m.action, visualization_msgs::Marker::DELETE) << m.ns;
    }
  }
  EXPECT_EQ(texts, (std::vector<std::string>{"cup-1", "block-1 (tracked)"}));
}

TEST(AnchorMarkers, ParticleCloudRoundTripsAndBadCloudsAreRefusedByName) {
  std_msgs::Header header;
  const pipeline::Snapshot snapshot = twoAnchors();
  const sensor_msgs::PointCloud2 cloud = particleCloud(snapshot, header);
  EXPECT_EQ(cloud.width, 2u);
  pipeline::Snapshot back = twoAnchors();
  back.anchors[1].belief->particles.clear();
  addParticles(back, cloud, "/anchorlab/particles");
  ASSERT_EQ(back.anchors[1].belief->particles.size(), 2u);
  EXPECT_NEAR(back.anchors[1].belief->particles[1].weight, 0.75, 1e-6);
  EXPECT_NEAR(back.anchors[1].belief->particles[0].position_m.x(), 0.19, 1e-6);

  sensor_msgs::PointCloud2 short_data = cloud;
  short_data.data.resize(10);
  EXPECT_THROW(addParticles(back, short_data, "p"), InputError);
  sensor_msgs::PointCloud2 no_anchor = cloud;
  no_anchor.fields.pop_back();
  try {
    addParticles(back, no_anchor, "/anchorlab/particles");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/anchorlab/particles"), std::string::npos);
  }
  pipeline::Snapshot fewer = twoAnchors();
  fewer.anchors.resize(1);
  EXPECT_THROW(addParticles(fewer, cloud, "p"), InputError);
}

}  // namespace
}  // namespace anchorlab::ros
