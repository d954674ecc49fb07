#include "query_printer.hpp"

#include <cstdio>
#include <stdexcept>

namespace anchorlab::app {

QueryPrinter::QueryPrinter(QStringList goals, std::optional<double> at_s)
    : goals_(std::move(goals)), at_s_(at_s) {}

void QueryPrinter::afterFrame(const pipeline::ReplayRunner& runner, double time_s) {
  if (!asked_ && at_s_ && time_s >= *at_s_) {
    ask(runner, time_s);
  }
}

void QueryPrinter::atEnd(const pipeline::ReplayRunner& runner, double time_s) {
  if (!asked_) {
    ask(runner, time_s);
  }
}

void QueryPrinter::ask(const pipeline::ReplayRunner& runner, double time_s) {
  asked_ = true;
  for (const QString& goal_text : goals_) {
    const std::string goal = goal_text.toStdString();
    nlohmann::json entry = {{"goal", goal}, {"time", time_s}, {"answers", nlohmann::json::array()}};
    std::printf("query %s at %.3f s:\n", goal.c_str(), time_s);
    if (!runner.reasoner()) {
      std::printf("  (the reasoner is disabled)\n");
      entry["error"] = "the reasoner is disabled";
      answers_.push_back(std::move(entry));
      continue;
    }
    try {
      const std::vector<pipeline::ReasonerAnswer> answers = runner.reasoner()->query(goal);
      for (const pipeline::ReasonerAnswer& answer : answers) {
        std::printf("  %-40s %.3f\n", answer.instance.c_str(), answer.probability);
        entry["answers"].push_back(
            {{"instance", answer.instance}, {"probability", answer.probability}});
      }
      if (answers.empty()) {
        std::printf("  (no answer: probability 0)\n");
      }
    } catch (const std::runtime_error& e) {
      std::fprintf(stderr, "anchorlab run: --query '%s': %s\n", goal.c_str(), e.what());
      entry["error"] = e.what();
      failed_ = true;
    }
    answers_.push_back(std::move(entry));
  }
}

}  // namespace anchorlab::app
