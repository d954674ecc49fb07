#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <anchorlab/classification/classifier.hpp>
#include <anchorlab/pipeline/percept_sequence.hpp>

namespace anchorlab::pipeline {

/// Where percept frames come from: a recorded percept file, or the simulator with its oracle
/// segmentation, or perception over RGB-D frames. Consumed one frame at a time, from the
/// thread that owns it.
class PerceptSource {
 public:
  virtual ~PerceptSource() = default;

  /// "percepts", "scenario" or "sequence": the report's input kind.
  virtual std::string kind() const = 0;
  /// How the percepts were made: "recorded" (read from a file), "oracle" (the simulator's
  /// truth) or the segmenter's name (e.g. "organized").
  virtual std::string perception() const = 0;
  /// Path or name of the input, for messages and the report.
  virtual std::string name() const = 0;
  /// Frames in the whole input (0 when unknown).
  virtual std::size_t frameCount() const = 0;
  /// Every ground-truth object id of the input, sorted (empty without ground truth).
  virtual const std::vector<std::string>& truthIds() const = 0;
  /// The next frame into `frame`; false (and `frame` untouched) at the end.
  virtual bool next(PerceptFrame& frame) = 0;
  /// Back to the first frame.
  virtual void rewind() = 0;
  /// Whether next() also fills PerceptFrame::view (images, cloud, outlines) for views. Off by
  /// default, so headless runs pay nothing for it; sources without images ignore it.
  virtual void setFrameViews(bool on) { (void)on; }
  /// Whether next() also fills PerceptFrame::truth_regions and truth_merged from the
  /// simulator's instance image (for --mot-truth and labelling). Off by default: a pass over
  /// the image per frame that runs, the window and the node do not need.
  virtual void setTruthDetail(bool on) { (void)on; }
  /// Classifies the percepts of the frames from the next one on with `classifier` (a model a
  /// person just trained). False, and nothing changed, for a source whose percepts are not
  /// classified here (recorded percepts, the simulator's oracle).
  virtual bool setClassifier(std::shared_ptr<const classification::Classifier> classifier) {
    (void)classifier;
    return false;
  }
};

}  // namespace anchorlab::pipeline
