// A process killed with SIGKILL while it saves a matcher leaves a model and sidecar that belong
// together: the previous pair, or the new one (common/model_file).
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <anchorlab/anchoring/matcher_io.hpp>
#include <anchorlab/learning/matcher_trainer.hpp>

#include "support/synthetic_pairs.hpp"

namespace anchorlab::anchoring {
namespace {

namespace fs = std::filesystem;

TEST(MatcherSaveKill, AKillAtAnyMomentOfASaveLeavesAPairThatBelongsTogether) {
  const fs::path dir = fs::temp_directory_path() /
                       ("anchorlab_matcher_kill_" + std::to_string(static_cast<long>(::getpid())));
  fs::create_directories(dir);
  const std::string file = (dir / "model.yml").string();
  // Two different models, told apart by their sidecars' sample counts: a big SVM (slow to
  // write) and a small one.
  const auto big = learning::trainMatcher(MatcherKind::kSvm, FeatureSet::kWithTime,
                                          test::syntheticPairs(3000, 5), {});
  const auto small = learning::trainMatcher(MatcherKind::kSvm, FeatureSet::kWithTime,
                                            test::syntheticPairs(200, 6), {});
  const std::string big_text = [&] {
    MatcherMetadata metadata;
    metadata.training_samples = 3000;
    saveMatcher(*big, metadata, file);
    std::ifstream in(file);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  }();
  int previous_kept = 0;
  int new_taken = 0;
  for (int round = 0; round < 12; ++round) {
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const pid_t child = ::fork();
    if (child == 0) {
      // Saves the small and the big model in turn, without end, saying when it starts.
      ::close(fds[0]);
      for (int i = 0;; ++i) {
        const char started = 's';
        if (::write(fds[1], &started, 1) != 1) {
          ::_exit(3);
        }
        MatcherMetadata metadata;
        metadata.training_samples = i % 2 == 0 ? 200 : 3000;
        saveMatcher(i % 2 == 0 ? *small : *big, metadata, file);
      }
    }
    ::close(fds[1]);
    // Kill after a number of saves that changes each round, as the next one is under way.
    char started = 0;
    for (int saves = 0; saves <= round % 4 + 1; ++saves) {
      ASSERT_EQ(::read(fds[0], &started, 1), 1);
    }
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    ::close(fds[0]);
    ASSERT_TRUE(WIFSIGNALED(status));
    const LoadedMatcher loaded = loadMatcher(file);
    ASSERT_TRUE(loaded.metadata.has_value());
    std::ifstream in(file);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    // The sidecar describes the model in place.
    EXPECT_EQ(loaded.metadata->training_samples == 3000, text == big_text) << "round " << round;
    EXPECT_FALSE(fs::exists(sidecarPath(file) + ".next"));
    (loaded.metadata->training_samples == 3000 ? previous_kept : new_taken) += 1;
    // Put the big model back for the next round.
    MatcherMetadata metadata;
    metadata.training_samples = 3000;
    saveMatcher(*big, metadata, file);
  }
  RecordProperty("rounds_with_the_big_model", previous_kept);
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    // The temporary files of killed saves: dot files, never read.
    EXPECT_TRUE(entry.path().filename().string()[0] == '.' ||
                entry.path().filename() == "model.yml" ||
                entry.path().filename() == "model.yml.meta.json")
        << entry.path();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace anchorlab::anchoring
