// A process killed with SIGKILL keeps every decision it committed.
#include <csignal>

#include <sys/wait.h>
#include <unistd.h>

#include "label_store_test_support.hpp"

namespace anchorlab::learning {
namespace {

using namespace test;

bool readCount(int fd, std::int32_t& count) {
  char* at = reinterpret_cast<char*>(&count);
  std::size_t left = sizeof count;
  while (left > 0) {
    const ssize_t got = ::read(fd, at, left);
    if (got <= 0) {
      return false;
    }
    at += got;
    left -= static_cast<std::size_t>(got);
  }
  return true;
}

// The child: adds numbered decisions, reporting each commit on the pipe. With `stop_after` it
// then waits to be killed; without, it keeps writing so the kill lands amid a transaction. It
// never returns into gtest.
[[noreturn]] void labelUntilKilled(const std::string& file, int report_fd, int stop_after) {
  try {
    LabelStore store = LabelStore::open(file);
    for (std::int32_t count = 1; count <= 100000; ++count) {
      store.addDecision(numberedDecision(count - 1));
      if (::write(report_fd, &count, sizeof count) != sizeof count) {
        ::_exit(3);
      }
      while (count == stop_after) {
        ::pause();
      }
    }
  } catch (...) {
    ::_exit(2);
  }
  ::_exit(0);
}

// Kills a labelling child with SIGKILL after it reported `n` commits; returns the last count it
// reported before dying.
std::int32_t killAfter(const std::string& file, std::int32_t n, bool stop_at_n) {
  int fds[2];
  if (::pipe(fds) != 0) {
    ADD_FAILURE() << "pipe failed";
    return -1;
  }
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(fds[0]);
    labelUntilKilled(file, fds[1], stop_at_n ? n : 0);
  }
  ::close(fds[1]);
  if (child < 0) {
    ::close(fds[0]);
    ADD_FAILURE() << "fork failed";
    return -1;
  }
  std::int32_t last = 0;
  std::int32_t count = 0;
  while (last < n && readCount(fds[0], count)) {
    last = count;
  }
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "child status " << status;
  // Reports written before the kill are still in the pipe.
  while (readCount(fds[0], count)) {
    last = count;
  }
  ::close(fds[0]);
  return last;
}

TEST_F(LabelStoreTest, KilledProcessKeepsEveryDecisionItAdded) {
  const std::string file = path("killed.sqlite");
  constexpr std::int32_t kN = 25;
  ASSERT_EQ(killAfter(file, kN, true), kN);
  const LabelStore store = LabelStore::open(file);
  ASSERT_EQ(store.decisionCount(), static_cast<std::size_t>(kN));
  expectNumberedDecisions(store, kN);
}

TEST_F(LabelStoreTest, KillAmidWritesKeepsEveryCommittedDecision) {
  const std::string file = path("killed.sqlite");
  const std::int32_t reported = killAfter(file, 25, false);
  ASSERT_GE(reported, 25);
  const LabelStore store = LabelStore::open(file);
  // The child may have committed one more decision than it lived to report.
  const std::size_t count = store.decisionCount();
  EXPECT_GE(count, static_cast<std::size_t>(reported));
  EXPECT_LE(count, static_cast<std::size_t>(reported) + 1);
  expectNumberedDecisions(store, count);
}

}  // namespace
}  // namespace anchorlab::learning
