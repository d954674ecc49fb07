// A user with a camera names the objects of one recording in the window, trains the feature
// classifier from those class labels, and gets the names in another recording of the same
// objects. No second real recording exists, so both recordings are the simulator's, the second
// with new colours, poses and light (sim::scenarioVariant), as issue 17 allows.
#include <cstdio>
#include <filesystem>
#include <map>
#include <numeric>

#include <gtest/gtest.h>
#include <unistd.h>

#include <anchorlab/classification/classifier_trainer.hpp>
#include <anchorlab/classification/simulated_segments.hpp>
#include <anchorlab/cloud/organized_segmenter.hpp>
#include <anchorlab/config/stage_params.hpp>
#include <anchorlab/learning/label_store.hpp>
#include <anchorlab/pipeline/class_labels.hpp>
#include <anchorlab/sim/builtin_scenarios.hpp>
#include <anchorlab/sim/scenario_variants.hpp>

namespace anchorlab {
namespace {

using classification::LabelledSegment;

// The user's own names: none of them is a shipped class but "hand".
const std::map<std::string, std::string>& userNames() {
  static const std::map<std::string, std::string> names = {
      {"apple", "fruit"}, {"ball", "tennis-ball"}, {"block", "brick"},
      {"box", "carton"},  {"cup", "mug"},          {"hand", "hand"}};
  return names;
}

// Every segment PCL finds of every shipped scene in variant `variant`, every 10th frame, with
// the user's names.
std::vector<LabelledSegment> recording(std::uint64_t variant) {
  const config::StageParams params;
  const cloud::OrganizedSegmenter segmenter(params.segmentation);
  classification::SimulatedSegmentParams simulated;
  simulated.attributes = params.oracle.attributes;
  simulated.segmenter = &segmenter;
  simulated.frame_stride = 10;
  std::vector<LabelledSegment> segments;
  for (const std::string& name : sim::builtinScenarioNames()) {
    for (LabelledSegment& segment : classification::simulatedSegments(
             sim::scenarioVariant(sim::builtinScenario(name), variant), simulated)) {
      segment.label = userNames().at(segment.label);
      segments.push_back(std::move(segment));
    }
  }
  return segments;
}

// What a person labels in a few minutes: at most `per_class` segments of each class, spread
// over the recording.
std::vector<LabelledSegment> labelledByHand(const std::vector<LabelledSegment>& all,
                                            std::size_t per_class) {
  std::map<std::string, std::vector<const LabelledSegment*>> by_class;
  for (const LabelledSegment& segment : all) {
    by_class[segment.label].push_back(&segment);
  }
  std::vector<LabelledSegment> chosen;
  for (const auto& [label, members] : by_class) {
    const std::size_t take = std::min(per_class, members.size());
    for (std::size_t i = 0; i < take; ++i) {
      chosen.push_back(*members[i * members.size() / take]);
    }
  }
  return chosen;
}

struct Figures {
  double accuracy = 0.0;
  double unknown = 0.0;
  std::size_t labelled = 0;
  std::size_t tested = 0;
};

// Trains from a label store holding the class labels of `first`, scores on `second`.
Figures trainOnOneScoreOnAnother(std::uint64_t first, std::uint64_t second,
                                 std::size_t per_class) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("anchorlab-own-classes-" + std::to_string(::getpid()) + ".sqlite"))
                               .string();
  std::filesystem::remove(path);
  {
    learning::LabelStore store = learning::LabelStore::open(path);
    for (const LabelledSegment& segment : labelledByHand(recording(first), per_class)) {
      store.addClassLabel(pipeline::classLabelOf(segment, "p0", 0.0, "ada", "recording A"));
    }
  }
  // As train-classifier --labels STORE does: the store alone is the training data.
  const std::vector<LabelledSegment> labelled =
      pipeline::segmentsOfStore(learning::LabelStore::open(path));
  for (const char* suffix : {"", "-wal", "-shm"}) {
    std::filesystem::remove(path + suffix);
  }
  const classification::HeldOutTraining trained =
      classification::trainWithHeldOut(labelled, 0.7, 1, classification::ForestParams{});
  const std::vector<LabelledSegment> other = recording(second);
  std::vector<std::size_t> all(other.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  const classification::ClassifierMetrics metrics =
      classification::evaluateClassifier(*trained.classifier, other, all, trained.labels);
  std::size_t unknown = 0;
  for (const LabelledSegment& segment : other) {
    unknown += classification::topLabel(trained.classifier->classify(segment.input())) ==
                       classification::kUnknownLabel
                   ? 1
                   : 0;
  }
  Figures figures;
  figures.accuracy = metrics.accuracy;
  figures.unknown = static_cast<double>(unknown) / static_cast<double>(other.size());
  figures.labelled = labelled.size();
  figures.tested = other.size();
  std::printf("recording %llu → %llu: %zu class labels (≤ %zu per class), %zu segments scored: "
              "accuracy %.4f, unknown %.4f\n",
              static_cast<unsigned long long>(first), static_cast<unsigned long long>(second),
              figures.labelled, per_class, figures.tested, figures.accuracy, figures.unknown);
  return figures;
}

TEST(OwnClasses, TrainedOnOneRecordingsLabelsNamesAnother) {
  const Figures figures = trainOnOneScoreOnAnother(21, 22, 20);
  EXPECT_GE(figures.accuracy, 0.9);
}

}  // namespace
}  // namespace anchorlab
