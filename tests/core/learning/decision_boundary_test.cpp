#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <unistd.h>

#include <anchorlab/anchoring/rule_matcher.hpp>
#include <anchorlab/common/error.hpp>
#include <anchorlab/learning/decision_boundary.hpp>

namespace anchorlab::learning {
namespace {

// Matches when position similarity > 0.8, whatever the rest: a vertical boundary at x = 0.8.
anchoring::RuleMatcher positionOnly() {
  anchoring::RuleMatcher::Params params;
  params.weights = {0.0, 0.0, 1.0, 0.0, 0.0};
  params.threshold = 0.8;
  return anchoring::RuleMatcher(params);
}

TEST(DecisionBoundaryTest, ScoresFollowTheAxes) {
  DecisionBoundary::Params params;
  params.plot_px = 100;  // position 0.5 … 1.0 over 100 columns: 0.8 lies between 59 and 60
  const DecisionBoundary boundary(params);
  const cv::Mat scores = boundary.scores(positionOnly());
  ASSERT_EQ(scores.rows, 100);
  ASSERT_EQ(scores.cols, 100);
  for (const int row : {0, 50, 99}) {
    EXPECT_LT(scores.at<double>(row, 59), 0.0);
    EXPECT_GT(scores.at<double>(row, 60), 0.0);
    EXPECT_NEAR(scores.at<double>(row, 0), 0.5025 - 0.8, 1e-6);
  }
  // Time runs bottom to top: a rule on time alone matches in the upper rows.
  anchoring::RuleMatcher::Params time_only;
  time_only.weights = {0.0, 0.0, 0.0, 0.0, 1.0};
  time_only.threshold = 0.5;
  const cv::Mat by_time = boundary.scores(anchoring::RuleMatcher(time_only));
  EXPECT_GT(by_time.at<double>(0, 10), 0.0);
  EXPECT_LT(by_time.at<double>(99, 10), 0.0);
}

TEST(DecisionBoundaryTest, DrawsMatchesGreenAndTheContourBlack) {
  DecisionBoundary::Params params;
  params.plot_px = 100;
  const DecisionBoundary boundary(params);
  const cv::Mat image = boundary.draw(positionOnly(), "position only");
  ASSERT_EQ(image.type(), CV_8UC3);
  // The plot's top-left corner is at (70, 50) in the picture (the margins).
  const cv::Vec3b no_match = image.at<cv::Vec3b>(50 + 50, 70 + 10);
  const cv::Vec3b match = image.at<cv::Vec3b>(50 + 50, 70 + 95);
  const cv::Vec3b contour = image.at<cv::Vec3b>(50 + 50, 70 + 59);
  EXPECT_GT(no_match[2], no_match[1]);  // red over green (BGR)
  EXPECT_GT(match[1], match[2]);        // green over red
  EXPECT_EQ(contour, cv::Vec3b(0, 0, 0));

  const std::string path = (std::filesystem::temp_directory_path() /
                            ("anchorlab_boundary_" + std::to_string(::getpid()) + ".png"))
                               .string();
  boundary.writePng(positionOnly(), "position only", path);
  const cv::Mat read = cv::imread(path, cv::IMREAD_COLOR);
  std::filesystem::remove(path);
  ASSERT_FALSE(read.empty());
  EXPECT_EQ(read.size(), image.size());
  EXPECT_THROW(boundary.writePng(positionOnly(), "x", "/no/such/dir/b.png"), InputError);
}

TEST(DecisionBoundaryTest, RejectsBadParameters) {
  DecisionBoundary::Params params;
  params.position_min = 1.0;
  EXPECT_THROW(DecisionBoundary{params}, std::invalid_argument);
  params = {};
  params.fixed_similarity = 1.5;
  EXPECT_THROW(DecisionBoundary{params}, std::invalid_argument);
  params = {};
  params.plot_px = 10;
  EXPECT_THROW(DecisionBoundary{params}, std::invalid_argument);
}

}  // namespace
}  // namespace anchorlab::learning
