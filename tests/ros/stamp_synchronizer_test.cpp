#include <boost/make_shared.hpp>
#include <gtest/gtest.h>

#include <anchorlab/ros/stamp_synchronizer.hpp>

namespace anchorlab::ros {
namespace {

template <typename Message>
boost::shared_ptr<const Message> stamped(double t) {
  auto m = boost::make_shared<Message>();
  m->header.stamp = ::ros::Time(1.7e9 + t);
  return m;
}

TEST(StampSynchronizer, AFrameIsCompleteWhenItsFourMessagesCame) {
  StampSynchronizer sync;
  EXPECT_FALSE(sync.add(stamped<sensor_msgs::PointCloud2>(0.1)));
  EXPECT_FALSE(sync.addColor(stamped<sensor_msgs::Image>(0.1)));
  EXPECT_FALSE(sync.add(stamped<sensor_msgs::CameraInfo>(0.1)));
  const auto done = sync.addDepth(stamped<sensor_msgs::Image>(0.1));
  ASSERT_TRUE(done);
  EXPECT_TRUE(done->complete());
  EXPECT_TRUE(sync.takeWarnings().empty());
}

TEST(StampSynchronizer, OlderIncompleteStampsAreDroppedWithAWarning) {
  StampSynchronizer sync;
  sync.add(stamped<sensor_msgs::PointCloud2>(0.1));  // never completed
  sync.add(stamped<sensor_msgs::PointCloud2>(0.2));
  sync.addColor(stamped<sensor_msgs::Image>(0.2));
  sync.addDepth(stamped<sensor_msgs::Image>(0.2));
  ASSERT_TRUE(sync.add(stamped<sensor_msgs::CameraInfo>(0.2)));
  const auto warnings = sync.takeWarnings();
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("lacks some of its four messages"), std::string::npos);
  EXPECT_TRUE(sync.takeWarnings().empty());
}

TEST(StampSynchronizer, HoldsAtMostMaxPendingStamps) {
  StampSynchronizer sync(3);
  for (int i = 0; i < 10; ++i) {
    sync.add(stamped<sensor_msgs::PointCloud2>(0.1 * i));
  }
  EXPECT_EQ(sync.takeWarnings().size(), 7u);
}

}  // namespace
}  // namespace anchorlab::ros
