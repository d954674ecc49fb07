// Faults of the file system under a label store: the disk fills while labels are written, and
// the store is read-only. Each runs in a child process (the file-size limit and the lost
// privileges must not reach the rest of the suite) that reports on a pipe.
#include <functional>

#include <sys/resource.h>

#include "label_store_test_support.hpp"

namespace anchorlab::learning {
namespace {

using namespace test;

// Runs `body` in a child process and returns what it returned (at most 4 KB), or "child
// failed" when it crashed.
std::string inChild(const std::function<std::string()>& body) {
  int fds[2];
  if (::pipe(fds) != 0) {
    return "pipe failed";
  }
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(fds[0]);
    std::string said;
    try {
      said = body();
    } catch (const std::exception& e) {
      said = std::string("escaped: ") + e.what();
    }
    const ssize_t written = ::write(fds[1], said.data(), std::min<std::size_t>(said.size(), 4096));
    ::_exit(written < 0 ? 3 : 0);
  }
  ::close(fds[1]);
  std::string said(4096, '\0');
  std::size_t got = 0;
  ssize_t n = 0;
  while ((n = ::read(fds[0], said.data() + got, said.size() - got)) > 0) {
    got += static_cast<std::size_t>(n);
  }
  ::close(fds[0]);
  int status = 0;
  ::waitpid(child, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return "child failed";
  }
  said.resize(got);
  return said;
}

TEST_F(LabelStoreTest, ADiskThatFillsUpIsSaidAndEveryCommittedLabelKept) {
  const std::string file = makeStore("labels.sqlite", 2);
  // The child may grow files by 48 KB more, then every write fails as on a full disk (EFBIG,
  // which SQLite reports as it reports ENOSPC).
  const std::string said = inChild([&] {
    LabelStore store = LabelStore::open(file);
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{static_cast<rlim_t>(fs::file_size(file) + 48 * 1024),
                       static_cast<rlim_t>(fs::file_size(file) + 48 * 1024)};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    int committed = 2;
    try {
      for (int i = 2; i < 100000; ++i) {
        store.addDecision(numberedDecision(i));
        committed = i + 1;
      }
    } catch (const InputError& e) {
      return std::to_string(committed) + "\n" + e.what();
    }
    return std::string("never filled");
  });
  const std::size_t line_end = said.find('\n');
  ASSERT_NE(line_end, std::string::npos) << said;
  const int committed = std::stoi(said.substr(0, line_end));
  const std::string message = said.substr(line_end + 1);
  EXPECT_GT(committed, 2);
  EXPECT_NE(message.find(file), std::string::npos) << message;
  EXPECT_NE(message.find(": cannot add the decision (disk full, or the file may not grow: "), std::string::npos) << message;
  EXPECT_NE(message.find("what was stored before is kept"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  // With room again, the store opens whole, with every decision committed before the failure.
  LabelStore store = LabelStore::open(file);
  EXPECT_EQ(queryText(file, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(store.decisionCount(), static_cast<std::size_t>(committed));
  expectNumberedDecisions(store, static_cast<std::size_t>(committed));
  store.addDecision(numberedDecision(committed));
  EXPECT_EQ(store.decisionCount(), static_cast<std::size_t>(committed) + 1);
}

TEST_F(LabelStoreTest, AReadOnlyStoreIsSaidAtOnceAndLosesNothing) {
  const std::string file = makeStore("shared.sqlite", 3);
  fs::permissions(file, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  fs::permissions(dir_, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                            fs::perms::others_read | fs::perms::others_exec);
  const std::string said = inChild([&] {
    // root writes where permissions say no: the child gives up root first.
    if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) {
      return std::string("could not drop root");
    }
    try {
      LabelStore store = LabelStore::open(file);
      store.addDecision(numberedDecision(3));
      return std::string("wrote to a read-only store");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
  });
  EXPECT_NE(said.find(file), std::string::npos) << said;
  EXPECT_NE(said.find(": read-only; a label store must be one you may write"), std::string::npos) << said;
  fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write);
  const LabelStore store = LabelStore::open(file);
  expectNumberedDecisions(store, 3);
}

}  // namespace
}  // namespace anchorlab::learning
