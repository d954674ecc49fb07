#include <vector>

#include <gtest/gtest.h>
#include <ros/serialization.h>

#include <anchorlab/ros/kinect2_messages.hpp>
#include <anchorlab/ros/message_layout.hpp>

#include "ros_test_support.hpp"

namespace anchorlab::ros {
namespace {

template <typename Message>
std::vector<std::uint8_t> serialized(const Message& message) {
  std::vector<std::uint8_t> bytes(::ros::serialization::serializationLength(message));
  ::ros::serialization::OStream stream(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  ::ros::serialization::serialize(stream, message);
  return bytes;
}

TEST(MessageLayout, RealMessagesPassAndALengthPastTheEndIsRefused) {
  auto frames = test::shellGameFrames(1);
  sensing::RgbdFrame frame;
  ASSERT_TRUE(frames->next(frame));
  const Kinect2Messages m = toMessages(frame, ::ros::Time(1.0), "camera");
  const auto points = serialized(m.points);
  const auto color = serialized(m.color);
  const auto info = serialized(m.info);
  EXPECT_EQ(messageLayoutProblem(MessageLayout::kPointCloud2, points.data(), points.size()), "");
  EXPECT_EQ(messageLayoutProblem(MessageLayout::kImage, color.data(), color.size()), "");
  EXPECT_EQ(messageLayoutProblem(MessageLayout::kCameraInfo, info.data(), info.size()), "");
  // The fields array's length, after the header (12 bytes, frame id) and height, width.
  std::vector<std::uint8_t> damaged = points;
  const std::size_t at = 12 + 4 + std::string("camera").size() + 8;
  damaged[at + 3] = 0x7f;  // 2 billion fields
  EXPECT_EQ(messageLayoutProblem(MessageLayout::kPointCloud2, damaged.data(), damaged.size()),
            "a length longer than the message");
  std::vector<std::uint8_t> longer = color;
  longer.push_back(0);
  EXPECT_EQ(messageLayoutProblem(MessageLayout::kImage, longer.data(), longer.size()),
            "bytes after the message's last field");
  EXPECT_NE(messageLayoutProblem(MessageLayout::kCameraInfo, info.data(), info.size() - 1), "");
}

}  // namespace
}  // namespace anchorlab::ros
