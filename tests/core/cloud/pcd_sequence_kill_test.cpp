// A recording killed with SIGKILL, in the middle of writing a frame, leaves complete frames.
#include <csignal>

#include <sys/wait.h>
#include <unistd.h>

#include <anchorlab/cloud/pcd_sequence_source.hpp>
#include <anchorlab/cloud/pcd_sequence_writer.hpp>

#include "sequence_test_support.hpp"

namespace anchorlab::cloud {
namespace {

using test::SequenceTest;

// The child: writes frames for ever, reporting each on the pipe; never returns into gtest.
[[noreturn]] void recordUntilKilled(const std::string& dir,
                                    const std::vector<sensing::RgbdFrame>& frames, int report_fd) {
  try {
    PcdSequenceWriter writer(dir, {"kill test", 30.0, false});
    for (std::int32_t count = 1; count < 100000; ++count) {
      sensing::RgbdFrame frame = frames[static_cast<std::size_t>(count) % frames.size()];
      frame.time_s = count / 30.0;
      writer.write(frame);
      if (::write(report_fd, &count, sizeof count) != sizeof count) {
        ::_exit(3);
      }
    }
  } catch (...) {
    ::_exit(2);
  }
  ::_exit(0);
}

TEST_F(SequenceTest, KilledRecordingLeavesCompleteFrames) {
  const std::vector<sensing::RgbdFrame> frames = test::shellGameFrames(2);
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(fds[0]);
    recordUntilKilled(path("seq"), frames, fds[1]);
  }
  ::close(fds[1]);
  ASSERT_GT(child, 0);
  std::int32_t count = 0;
  while (count < 4 && ::read(fds[0], &count, sizeof count) == sizeof count) {
  }
  // Let it get some way into the next frame's files before the kill.
  ::usleep(7000);
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ::close(fds[0]);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "child status " << status;

  PcdSequenceSource source(path("seq"), {});
  EXPECT_GE(source.frameCount(), 4u);
  sensing::RgbdFrame frame;
  std::size_t played = 0;
  while (source.next(frame)) {
    for (const std::string& warning : source.warnings()) {
      ADD_FAILURE() << warning;
    }
    EXPECT_NEAR(frame.time_s, static_cast<double>(played + 1) / 30.0, 1e-12);
    ++played;
  }
  EXPECT_EQ(played, source.frameCount());
  // A new recording in the same place removes the dead one's leftovers, temporaries included.
  PcdSequenceWriter(path("seq"), {}).write(frames[0]);
  std::size_t files = 0;
  for (const auto& entry : test::fs::directory_iterator(root_ / "seq")) {
    EXPECT_NE(entry.path().filename().string().front(), '.') << entry.path();
    ++files;
  }
  EXPECT_EQ(files, 5u);
}

}  // namespace
}  // namespace anchorlab::cloud
