// Writes the seeds of the fuzz corpora that no shipped file provides: live snapshots, annotation
// requests and replies (made by the writers these readers read), and small label stores.
// Usage: anchorlab_fuzz_seeds CORPUS_DIR (tests/fuzz/corpus). Run by hand when a format changes.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>
#include <memory>
#include <string>

#include <opencv2/imgproc.hpp>

#include <anchorlab/anchoring/anchoring_system.hpp>
#include <anchorlab/anchoring/rule_matcher.hpp>
#include <anchorlab/classification/classifier_io.hpp>
#include <anchorlab/classification/classifier_trainer.hpp>
#include <anchorlab/learning/label_store.hpp>
#include <anchorlab/pipeline/annotation_protocol.hpp>
#include <anchorlab/pipeline/builtin_sequence.hpp>
#include <anchorlab/pipeline/class_labels.hpp>
#include <anchorlab/pipeline/snapshot_json.hpp>

using namespace anchorlab;
namespace fs = std::filesystem;

namespace {

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: anchorlab_fuzz_seeds CORPUS_DIR\n");
    return 2;
  }
  const fs::path corpus = argv[1];
  // Snapshots of the built-in sequence, a few frames apart.
  const pipeline::PerceptSequence sequence = pipeline::builtinSequence();
  anchoring::AnchoringSystem system({}, std::make_shared<anchoring::RuleMatcher>());
  pipeline::AnnotationServer server;
  std::size_t written = 0;
  for (std::size_t i = 0; i < sequence.frames.size(); ++i) {
    const pipeline::PerceptFrame& frame = sequence.frames[i];
    server.beforeFrame(system);
    const anchoring::FrameDecision decision = system.process(frame.percepts, frame.time_s);
    auto snapshot = std::make_shared<pipeline::Snapshot>(
        pipeline::makeSnapshot(system, frame.percepts, decision, sequence.frames.size()));
    server.afterFrame(frame.percepts, decision, snapshot);
    if (i % 10 == 0 && written < 4) {
      write(corpus / "live_snapshot" / ("frame-" + std::to_string(i) + ".json"),
            pipeline::liveSnapshotJson(*snapshot).dump());
      ++written;
    }
    if (i == 12 && !frame.percepts.empty()) {
      // Requests as the monitor sends them, and the node's replies.
      pipeline::AnnotationRequest request;
      request.client = "seed";
      request.frame = snapshot->frame;
      request.percept = frame.percepts[0].id;
      request.count = 3;
      for (const char* op : {"freeze", "candidates", "decide", "undo", "redo", "resume"}) {
        request.op = op;
        ++request.id;
        if (request.op == "decide") {
          request.shown = server.handle([&] {
            pipeline::AnnotationRequest ask = request;
            ask.op = "candidates";
            return ask;
          }(), system).candidates;
          request.chosen = request.shown.empty()
                               ? std::nullopt
                               : std::optional<std::string>(request.shown[0].anchor_id);
          request.k_s = 5.0;
        }
        write(corpus / "annotation_request" / (std::string(op) + ".json"),
              pipeline::requestJson(request).dump());
        const pipeline::AnnotationReply reply = server.handle(request, system);
        write(corpus / "annotation_request" / (std::string(op) + "-reply.json"),
              pipeline::replyJson(reply).dump());
      }
    }
  }
  // A label store with a decision and a class label, as bytes.
  const fs::path store_path = fs::temp_directory_path() / "anchorlab-fuzz-seed.sqlite";
  fs::remove(store_path);
  {
    learning::LabelStore store = learning::LabelStore::open(store_path.string());
    learning::Decision decision;
    decision.annotator = "seed";
    decision.percept_id = "p0";
    decision.candidates = {{"cup-1", {1.0, 0.9, 0.8, 0.95, 0.7}, 1},
                           {"ball-1", {0.0, 0.2, 0.3, 0.5, 0.7}, 0}};
    store.addDecision(decision);
    classification::LabelledSegment segment;
    segment.bgr_patch = cv::Mat(6, 5, CV_8UC3, cv::Scalar(20, 40, 200));
    segment.mask_patch = cv::Mat(6, 5, CV_8UC1, cv::Scalar(255));
    segment.attributes.size_m = {0.07, 0.07, 0.06};
    segment.label = "tomato";
    store.addClassLabel(pipeline::classLabelOf(segment, "p0", 1.0, "seed", "seed"));
    store.exportCsv((corpus / "label_csv" / "exported.csv").string());
  }
  // Checkpointed into the main file, so the bytes are the whole store.
  for (const char* suffix : {"-wal", "-shm"}) {
    fs::remove(store_path.string() + suffix);
  }
  fs::create_directories(corpus / "label_store");
  fs::copy_file(store_path, corpus / "label_store" / "store.sqlite",
                fs::copy_options::overwrite_existing);
  fs::remove(store_path);
  // A small feature classifier (two trees) and its sidecar, as one two-part input.
  {
    std::vector<classification::LabelledSegment> segments;
    for (int i = 0; i < 8; ++i) {
      classification::LabelledSegment segment;
      const bool red = i % 2 == 0;
      segment.bgr_patch = cv::Mat(8 + i, 8, CV_8UC3,
                                  red ? cv::Scalar(20, 20, 200) : cv::Scalar(200, 20, 20));
      segment.mask_patch = cv::Mat(segment.bgr_patch.size(), CV_8UC1, cv::Scalar(255));
      segment.attributes.size_m = {0.05 + 0.01 * i, 0.05, 0.05};
      segment.label = red ? "red" : "blue";
      segments.push_back(std::move(segment));
    }
    classification::ForestParams forest;
    forest.tree_count = 2;
    forest.max_depth = 3;
    const auto classifier = classification::trainFeatureClassifier(segments, {}, {}, forest);
    classifier->setNovelty(classification::fitNoveltyModel(*classifier, segments, {0, 1, 2, 3},
                                                           {4, 5, 6, 7}));
    classification::ClassifierMetadata metadata;
    metadata.training_source = "anchorlab_fuzz_seeds";
    metadata.training_samples = segments.size();
    metadata.novelty = classifier->novelty();
    metadata.created = "2026-12-17T00:00:00Z";
    const fs::path model = fs::temp_directory_path() / "anchorlab-fuzz-seed-classifier.yml";
    classification::saveFeatureClassifier(*classifier, metadata, model.string());
    const auto slurp = [](const fs::path& path) {
      std::ifstream in(path, std::ios::binary);
      return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    };
    write(corpus / "classifier_model" / "two-trees.txt",
          slurp(model) + "\n%%%%\n" + slurp(model.string() + ".meta.json"));
    fs::remove(model);
    fs::remove(model.string() + ".meta.json");
  }
  std::printf("seeds written under %s\n", corpus.string().c_str());
  return 0;
}
