#pragma once

#include <vector>

#include <QtCharts/QChartView>

#include <anchorlab/learning/training_run.hpp>

namespace anchorlab::ui {

/// A grouped bar chart of a training run: one group per kind, and in each group the accuracy
/// and the F1 of the match class with time (column A) and without (column B), on a 0–1 axis.
/// One QBarSeries whose bar sets are "Accuracy A", "Accuracy B", "F1 A", "F1 B" (F1 of the match
/// class; only the feature sets the run had); empty before the first run.
class TrainingChart : public QtCharts::QChartView {
  Q_OBJECT

 public:
  explicit TrainingChart(QWidget* parent = nullptr);

  /// Replaces the bars by those of `results` (an empty vector clears them).
  void setResults(const std::vector<learning::TrainingResult>& results);
};

}  // namespace anchorlab::ui
