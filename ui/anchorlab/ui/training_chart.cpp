#include <algorithm>

#include <QtCharts/QBarCategoryAxis>
#include <QtCharts/QBarSeries>
#include <QtCharts/QBarSet>
#include <QtCharts/QChart>
#include <QtCharts/QValueAxis>

#include <anchorlab/ui/training_chart.hpp>

namespace anchorlab::ui {
namespace {

using anchoring::FeatureSet;
using anchoring::MatcherKind;

// Accuracy blue, F1 orange; column A dark, column B light, so the pairs read as pairs.
QColor barColor(bool f1, FeatureSet set) {
  const QColor dark = f1 ? QColor(0xd9, 0x5f, 0x02) : QColor(0x1f, 0x5f, 0xa8);
  return set == FeatureSet::kWithTime ? dark : dark.lighter(160);
}

}  // namespace

TrainingChart::TrainingChart(QWidget* parent) : QtCharts::QChartView(parent) {
  setRenderHint(QPainter::Antialiasing);
  setMinimumSize(420, 300);
  setResults({});
}

void TrainingChart::setResults(const std::vector<learning::TrainingResult>& results) {
  std::vector<MatcherKind> kinds;
  std::vector<FeatureSet> sets;
  for (const learning::TrainingResult& result : results) {
    if (std::find(kinds.begin(), kinds.end(), result.kind) == kinds.end()) {
      kinds.push_back(result.kind);
    }
    if (std::find(sets.begin(), sets.end(), result.feature_set) == sets.end()) {
      sets.push_back(result.feature_set);
    }
  }
  std::sort(sets.begin(), sets.end());
  auto* series = new QtCharts::QBarSeries;
  for (bool f1 : {false, true}) {
    for (FeatureSet set : sets) {
      auto* bars = new QtCharts::QBarSet((f1 ? tr("F1") : tr("Accuracy")) +
                                         (set == FeatureSet::kWithTime ? tr(" A") : tr(" B")));
      bars->setColor(barColor(f1, set));
      bars->setBorderColor(barColor(f1, set).darker(120));
      for (MatcherKind kind : kinds) {
        const auto found =
            std::find_if(results.begin(), results.end(), [&](const learning::TrainingResult& r) {
              return r.kind == kind && r.feature_set == set;
            });
        bars->append(found == results.end() ? 0.0
                                            : (f1 ? found->metrics.f1 : found->metrics.accuracy));
      }
      series->append(bars);
    }
  }
  // A fresh chart each time: nothing of the old one is worth carrying over, and setChart leaves
  // deleting the old one (with its series and axes) to us.
  auto* chart = new QtCharts::QChart;
  chart->addSeries(series);
  chart->setTitle(results.empty() ? tr("No results yet: choose stores and kinds, then Train")
                                  : tr("Held-out scores (A: with time, B: without time)"));
  auto* kind_axis = new QtCharts::QBarCategoryAxis;
  for (MatcherKind kind : kinds) {
    // "bayes" as on the command line (train --kind bayes): the full "normal_bayes" is cut short
    // under its group at the dialog's default width.
    kind_axis->append(kind == MatcherKind::kNormalBayes
                          ? QStringLiteral("bayes")
                          : QString::fromUtf8(anchoring::matcherKindName(kind)));
  }
  kind_axis->setTitleText(tr("Matcher kind"));
  auto* score_axis = new QtCharts::QValueAxis;
  score_axis->setRange(0.0, 1.0);
  score_axis->setTickCount(6);
  score_axis->setLabelFormat(QStringLiteral("%.1f"));
  score_axis->setTitleText(tr("Score"));
  chart->addAxis(kind_axis, Qt::AlignBottom);
  chart->addAxis(score_axis, Qt::AlignLeft);
  series->attachAxis(kind_axis);
  series->attachAxis(score_axis);
  chart->legend()->setAlignment(Qt::AlignBottom);
  chart->legend()->setVisible(!results.empty());
  chart->setMargins(QMargins(4, 4, 4, 4));
  QtCharts::QChart* old = this->chart();
  setChart(chart);
  delete old;
}

}  // namespace anchorlab::ui
