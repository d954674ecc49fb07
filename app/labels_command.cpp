#include "labels_command.hpp"

#include <cstdio>
#include <exception>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <QCommandLineParser>

#include <anchorlab/common/error.hpp>
#include <anchorlab/learning/decision_kind.hpp>
#include <anchorlab/learning/label_store.hpp>

#include "app_options.hpp"

namespace anchorlab::app {
namespace {

/// "ada 12, oracle 300": each name with its decisions.
std::string countsByName(const std::map<std::string, std::size_t>& counts) {
  std::string text;
  for (const auto& [name, count] : counts) {
    text += (text.empty() ? "" : ", ") + (name.empty() ? std::string("(none)") : name) + " " +
            std::to_string(count);
  }
  return text.empty() ? "none" : text;
}

void printSummary(const learning::LabelStore& store) {
  std::map<std::string, std::size_t> annotators;
  std::map<std::string, std::size_t> sessions;
  struct KindCounts {
    std::size_t decisions = 0, labels = 0, matches = 0;
  };
  std::map<std::string, KindCounts> kinds;
  std::size_t matches = 0;
  std::int64_t last_decision = -1;
  const std::vector<learning::LabelRow> rows = store.rows();
  for (const learning::LabelRow& row : rows) {
    matches += row.label == 1 ? 1 : 0;
    KindCounts& kind = kinds[row.kind];
    ++kind.labels;
    kind.matches += row.label == 1 ? 1 : 0;
    if (row.decision_id != last_decision) {
      ++annotators[row.annotator];
      ++sessions[row.session];
      ++kind.decisions;
      last_decision = row.decision_id;
    }
  }
  std::printf("%s: %zu decisions, %zu labels (%zu match, %zu no match)\n", store.path().c_str(),
              store.decisionCount(), rows.size(), matches, rows.size() - matches);
  std::printf("annotators: %s\n", countsByName(annotators).c_str());
  std::printf("sessions: %zu\n", sessions.size());
  // The kinds in precedence order, then any others (unknown: decisions of older stores).
  std::vector<std::string> order;
  for (const learning::DecisionKind kind : learning::kDecisionKinds) {
    order.emplace_back(learning::decisionKindName(kind));
  }
  for (const auto& entry : kinds) {
    if (!learning::decisionKindFromName(entry.first)) {
      order.push_back(entry.first);
    }
  }
  std::printf("%-20s %10s %8s %7s %9s\n", "kind", "decisions", "labels", "match", "no match");
  for (const std::string& name : order) {
    const auto found = kinds.find(name);
    const KindCounts counts = found == kinds.end() ? KindCounts{} : found->second;
    std::printf("%-20s %10zu %8zu %7zu %9zu\n", name.c_str(), counts.decisions, counts.labels,
                counts.matches, counts.labels - counts.matches);
  }
  // What people said segments are, for train-classifier --labels.
  std::map<std::string, std::size_t> classes;
  for (const learning::ClassLabel& label : store.classLabels()) {
    ++classes[label.label];
  }
  std::printf("class labels: %zu (%s)\n", store.classLabelCount(), countsByName(classes).c_str());
}

}  // namespace

int labelsCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Shows what a label store holds, and imports CSV files, merges other stores into it and "
      "exports it as CSV, in that order. Imports and merges are all or nothing; a file that is "
      "not a label store, is corrupt or has a newer schema is refused and left untouched.");
  parser.addHelpOption();
  parser.addPositionalArgument("labels", "The labels verb.");
  parser.addPositionalArgument("STORE", "The label store (SQLite; created when absent).");
  parser.addOption({"import-csv",
                    "Add the decisions of a CSV file written by --export-csv (or label --csv). "
                    "Repeatable.",
                    "FILE"});
  parser.addOption({"merge", "Add every decision of another label store. Repeatable.", "OTHER"});
  parser.addOption({"export-csv", "Write the whole store as CSV to FILE.", "FILE"});
  if (const std::optional<int> exit = parseVerbArguments(parser, arguments, "labels")) {
    return *exit;
  }
  const QStringList positional = parser.positionalArguments();
  if (positional.size() != 2) {
    std::fprintf(stderr, "anchorlab labels: give one label store (see anchorlab labels --help)\n");
    return 2;
  }
  try {
    learning::LabelStore store = learning::LabelStore::open(positional[1].toStdString());
    for (const QString& csv : parser.values("import-csv")) {
      const std::size_t added = store.importCsv(csv.toStdString());
      std::printf("imported %zu decisions from %s\n", added, qPrintable(csv));
    }
    for (const QString& other : parser.values("merge")) {
      const std::size_t added = store.merge(learning::LabelStore::open(other.toStdString()));
      std::printf("merged %zu decisions from %s\n", added, qPrintable(other));
    }
    if (parser.isSet("export-csv")) {
      store.exportCsv(parser.value("export-csv").toStdString());
      std::printf("exported %zu decisions to %s\n", store.decisionCount(),
                  qPrintable(parser.value("export-csv")));
    }
    printSummary(store);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "anchorlab labels: %s\n", e.what());
    return 1;
  }
}

}  // namespace anchorlab::app
