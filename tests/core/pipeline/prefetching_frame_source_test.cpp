#include <stdexcept>

#include <gtest/gtest.h>

#include <anchorlab/pipeline/prefetching_frame_source.hpp>

namespace anchorlab::pipeline {
namespace {

// Frames 0 … count - 1 (time i s, a warning per frame), throwing at frame `throw_at`.
class CountingSource : public sensing::FrameSource {
 public:
  CountingSource(int count, int throw_at) : count_(count), throw_at_(throw_at) {}
  std::string kind() const override { return "sequence"; }
  std::string name() const override { return "counting"; }
  std::size_t frameCount() const override { return static_cast<std::size_t>(count_); }
  std::vector<std::string> truthIds() const override { return {"a", "b"}; }
  bool next(sensing::RgbdFrame& frame) override {
    warnings_.clear();
    if (next_ == throw_at_) {
      ++next_;
      throw std::runtime_error("frame " + std::to_string(throw_at_) + " is unreadable");
    }
    if (next_ >= count_) {
      return false;
    }
    frame.time_s = next_;
    warnings_.push_back("read " + std::to_string(next_));
    ++next_;
    return true;
  }
  void rewind() override { next_ = 0; }
  const std::vector<std::string>& warnings() const override { return warnings_; }

 private:
  int count_, throw_at_, next_ = 0;
  std::vector<std::string> warnings_;
};

TEST(PrefetchingFrameSource, GivesTheWrappedFramesInOrderWithTheirWarnings) {
  PrefetchingFrameSource source(std::make_unique<CountingSource>(5, -1));
  EXPECT_EQ(source.name(), "counting");
  EXPECT_EQ(source.frameCount(), 5u);
  EXPECT_EQ(source.truthIds(), (std::vector<std::string>{"a", "b"}));
  sensing::RgbdFrame frame;
  for (int round = 0; round < 2; ++round) {
    for (int i = 0; i < 5; ++i) {
      ASSERT_TRUE(source.next(frame)) << i;
      EXPECT_EQ(frame.time_s, i);
      EXPECT_EQ(source.warnings(), (std::vector<std::string>{"read " + std::to_string(i)}));
      EXPECT_GE(source.lastReadMs(), 0.0);
    }
    EXPECT_FALSE(source.next(frame));
    EXPECT_FALSE(source.next(frame));  // the end stays the end
    source.rewind();
  }
}

TEST(PrefetchingFrameSource, AnErrorOfTheWrappedSourceComesOutOfNext) {
  PrefetchingFrameSource source(std::make_unique<CountingSource>(5, 2));
  sensing::RgbdFrame frame;
  ASSERT_TRUE(source.next(frame));
  ASSERT_TRUE(source.next(frame));
  EXPECT_THROW(source.next(frame), std::runtime_error);
  EXPECT_FALSE(source.next(frame));
  // A rewind reads from the start again.
  source.rewind();
  ASSERT_TRUE(source.next(frame));
  EXPECT_EQ(frame.time_s, 0.0);
}

}  // namespace
}  // namespace anchorlab::pipeline
