#include <algorithm>

#include <gtest/gtest.h>

#include <anchorlab/cloud/frame_file_names.hpp>

namespace anchorlab::cloud {
namespace {

TEST(FrameFileNames, NaturalOrderComparesNumbersByValue) {
  std::vector<std::string> names = {"frame_10.pcd",  "frame_9.pcd",  "frame_009.pcd", "a.pcd",
                                    "frame_100.pcd", "frame_1b.pcd", "frame_1a.pcd"};
  std::sort(names.begin(), names.end(), naturalLess);
  EXPECT_EQ(names, (std::vector<std::string>{"a.pcd", "frame_1a.pcd", "frame_1b.pcd", "frame_9.pcd",
                                             "frame_009.pcd", "frame_10.pcd", "frame_100.pcd"}));
  EXPECT_FALSE(naturalLess("x", "x"));
}

TEST(FrameFileNames, TimesFromDateTimes) {
  const FileNameTimes t = timesFromFileNames(
      {"frame_20121231T235959.500000.pcd", "frame_20130101T000000.250000.pcd"}, 30.0);
  EXPECT_EQ(t.rule, "date-time in the file names");
  ASSERT_EQ(t.time_s.size(), 2u);
  EXPECT_DOUBLE_EQ(t.time_s[1], 0.75);
}

TEST(FrameFileNames, TimesFromStamps) {
  const auto times = [](std::vector<std::string> names) { return timesFromFileNames(names, 30.0); };
  FileNameTimes t = times({"cloud_1350000000.100000000.pcd", "cloud_1350000000.200000000.pcd"});
  EXPECT_EQ(t.rule, "seconds in the file names");
  EXPECT_NEAR(t.time_s[1], 0.1, 1e-12);
  t = times({"1350000000100000000.pcd", "1350000000133333333.pcd"});
  EXPECT_EQ(t.rule, "nanosecond stamps in the file names");
  EXPECT_DOUBLE_EQ(t.time_s[1], 0.033333333);
  t = times({"1350000000100000.pcd", "1350000000133333.pcd"});
  EXPECT_EQ(t.rule, "microsecond stamps in the file names");
  EXPECT_DOUBLE_EQ(t.time_s[1], 0.033333);
  t = times({"rgbd_1350000000100.pcd", "rgbd_1350000000133.pcd"});
  EXPECT_EQ(t.rule, "millisecond stamps in the file names");
  EXPECT_DOUBLE_EQ(t.time_s[1], 0.033);
  t = times({"1350000000.pcd", "1350000002.pcd"});
  EXPECT_EQ(t.rule, "second stamps in the file names");
  EXPECT_DOUBLE_EQ(t.time_s[1], 2.0);
}

TEST(FrameFileNames, FrameNumbersAndFileOrderUseTheFrameRate) {
  FileNameTimes t =
      timesFromFileNames({"frame_000003.pcd", "frame_000004.pcd", "frame_000007.pcd"}, 10.0);
  EXPECT_EQ(t.rule, "frame numbers in the file names at 10 fps");
  EXPECT_EQ(t.time_s, (std::vector<double>{0.0, 0.1, 0.4}));
  t = timesFromFileNames({"left.pcd", "right.pcd"}, 4.0);
  EXPECT_EQ(t.rule, "file order at 4 fps");
  EXPECT_EQ(t.time_s, (std::vector<double>{0.0, 0.25}));
  // Numbers that do not increase (two cameras' frame 1) are no times either.
  t = timesFromFileNames({"cam1_frame1.pcd", "cam2_frame1.pcd"}, 2.0);
  EXPECT_EQ(t.rule, "file order at 2 fps");
  EXPECT_TRUE(timesFromFileNames({}, 30.0).time_s.empty());
}

}  // namespace
}  // namespace anchorlab::cloud
