// A recorded sequence whose files disappear while it plays (a disk unmounted, a folder moved
// or deleted by another program): each missing frame is a warning naming its file, the frames
// still there play, and a pass with no frame left is one error naming the folder. Also through
// the read-ahead thread the window and the node play sequences with.
#include <anchorlab/cloud/pcd_sequence_source.hpp>
#include <anchorlab/cloud/pcd_sequence_writer.hpp>
#include <anchorlab/common/error.hpp>
#include <anchorlab/pipeline/prefetching_frame_source.hpp>

#include "sequence_test_support.hpp"

namespace anchorlab::cloud {
namespace {

using test::SequenceTest;

TEST_F(SequenceTest, FilesThatVanishWhileItPlaysAreSkippedAndThenSaid) {
  const std::vector<sensing::RgbdFrame> frames = test::shellGameFrames(5);
  {
    PcdSequenceWriter writer(path("seq"), {});
    for (const sensing::RgbdFrame& frame : frames) {
      writer.write(frame);
    }
  }
  PcdSequenceSource source(path("seq"), {});
  sensing::RgbdFrame frame;
  ASSERT_TRUE(source.next(frame));
  // Frame 1 goes while frame 0 is shown; frames 2 to 4 stay.
  test::fs::remove(path("seq/frame_000001.pcd"));
  ASSERT_TRUE(source.next(frame));
  EXPECT_EQ(frame.time_s, frames[2].time_s);
  ASSERT_EQ(source.warnings().size(), 1u);
  EXPECT_NE(source.warnings()[0].find(path("seq/frame_000001.pcd") + ": "), std::string::npos)
      << source.warnings()[0];
  // Then the whole folder goes.
  test::fs::remove_all(path("seq"));
  EXPECT_FALSE(source.next(frame));
  EXPECT_EQ(source.warnings().size(), 2u);  // frames 3 and 4, each named
  // Played again (the window's loop), nothing is left: one line naming the folder.
  source.rewind();
  try {
    source.next(frame);
    FAIL() << "played a folder that is gone";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path("seq") + ": no playable frame"), std::string::npos)
        << e.what();
  }
}

TEST_F(SequenceTest, AFolderThatVanishesUnderTheReadAheadThreadEndsThePlayCleanly) {
  const std::vector<sensing::RgbdFrame> frames = test::shellGameFrames(6);
  {
    PcdSequenceWriter writer(path("seq"), {});
    for (const sensing::RgbdFrame& frame : frames) {
      writer.write(frame);
    }
  }
  pipeline::PrefetchingFrameSource ahead(std::make_unique<PcdSequenceSource>(path("seq")));
  sensing::RgbdFrame frame;
  ASSERT_TRUE(ahead.next(frame));
  test::fs::remove_all(path("seq"));
  // The frame read ahead before the folder went may still come; then the play ends.
  std::size_t played = 1;
  while (ahead.next(frame)) {
    ++played;
  }
  EXPECT_LE(played, 2u);
  ahead.rewind();
  EXPECT_THROW(ahead.next(frame), InputError);
}

}  // namespace
}  // namespace anchorlab::cloud
