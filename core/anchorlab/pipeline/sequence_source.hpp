#pragma once

#include <anchorlab/pipeline/percept_source.hpp>

namespace anchorlab::pipeline {

/// Plays a percept sequence that is held in memory (a `--percepts` file, the built-in one).
class SequenceSource : public PerceptSource {
 public:
  explicit SequenceSource(PerceptSequence sequence) : sequence_(std::move(sequence)) {}

  std::string kind() const override { return "percepts"; }
  std::string perception() const override { return "recorded"; }
  std::string name() const override { return sequence_.source; }
  std::size_t frameCount() const override { return sequence_.frames.size(); }
  const std::vector<std::string>& truthIds() const override { return sequence_.truth_ids; }
  bool next(PerceptFrame& frame) override;
  void rewind() override { next_ = 0; }

 private:
  PerceptSequence sequence_;
  std::size_t next_ = 0;
};

}  // namespace anchorlab::pipeline
