#pragma once

#include <optional>
#include <string>

#include <QStringList>
#include <nlohmann/json.hpp>

#include <anchorlab/pipeline/replay_runner.hpp>

namespace anchorlab::app {

/// `anchorlab run --query GOAL --query-at SECONDS`: asks the reasoner each goal once, at the
/// first frame at or after SECONDS (else after the last frame), prints the answers with their
/// probabilities and keeps them for the report.
class QueryPrinter {
 public:
  QueryPrinter(QStringList goals, std::optional<double> at_s);

  /// Asks, when `time_s` reached the query time and nothing was asked yet.
  void afterFrame(const pipeline::ReplayRunner& runner, double time_s);
  /// Asks, when nothing was asked yet (the query time lies after the input).
  void atEnd(const pipeline::ReplayRunner& runner, double time_s);

  /// The report's "queries": goal, time and answers (or the error) per goal.
  const nlohmann::json& answers() const { return answers_; }
  /// Whether some goal raised an error (did not parse, say).
  bool failed() const { return failed_; }

 private:
  void ask(const pipeline::ReplayRunner& runner, double time_s);

  QStringList goals_;
  std::optional<double> at_s_;
  bool asked_ = false;
  bool failed_ = false;
  nlohmann::json answers_ = nlohmann::json::array();
};

}  // namespace anchorlab::app
