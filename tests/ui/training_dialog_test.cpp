#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include <QCheckBox>
#include <QFileInfo>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QtCharts/QBarSeries>
#include <QtCharts/QBarSet>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <gtest/gtest.h>

#include <anchorlab/anchoring/matcher_io.hpp>
#include <anchorlab/learning/label_store.hpp>
#include <anchorlab/ui/confusion_matrix_view.hpp>
#include <anchorlab/ui/training_dialog.hpp>

#include "label_store_support.hpp"
#include "support/synthetic_pairs.hpp"

namespace anchorlab::ui {
namespace {

using anchoring::FeatureSet;
using anchoring::MatcherKind;

std::string readBytes(const QString& path) {
  std::ifstream in(path.toStdString(), std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

template <typename T>
T* child(const QWidget& parent, const char* name) {
  T* found = parent.findChild<T*>(QString::fromUtf8(name));
  EXPECT_NE(found, nullptr) << name;
  return found;
}

class TrainingDialogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    dialog_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&dialog_));
  }

  QString path(const char* name) const { return dir_.filePath(QString::fromUtf8(name)); }

  void click(const char* name) {
    auto* button = child<QPushButton>(dialog_, name);
    ASSERT_TRUE(button->isEnabled()) << name;
    QTest::mouseClick(button, Qt::LeftButton);
  }

  // Trains and waits (the GUI thread keeps processing events) until the run is over.
  void trainAndWait() {
    click("train_button");
    ASSERT_TRUE(dialog_.isTraining());
    ASSERT_TRUE(QTest::qWaitFor([this] { return !dialog_.isTraining(); }, 120000));
  }

  void selectRow(int row) { child<QTableView>(dialog_, "results_table")->selectRow(row); }

  QTemporaryDir dir_;
  TrainingDialog dialog_;
};

TEST_F(TrainingDialogTest, ShowsTheMetricsRunTrainingGivesAsTableChartAndConfusion) {
  const auto pairs = test::syntheticPairs(400, 21);
  test::writeStore(path("labels.sqlite"), pairs);
  ASSERT_TRUE(dialog_.addStore(path("labels.sqlite")));
  const learning::TrainingPlan plan = dialog_.plan();
  ASSERT_EQ(plan.kinds.size(), 4u);
  ASSERT_EQ(plan.feature_sets.size(), 2u);
  EXPECT_EQ(plan.evaluation.method, learning::Evaluation::Method::kHoldout);
  trainAndWait();

  // The same plan on the same pairs, without the dialog.
  const auto expected = learning::runTraining(pairs, plan, nullptr);
  ASSERT_EQ(dialog_.resultCount(), 8);
  auto* table = child<QTableView>(dialog_, "results_table");
  const QAbstractItemModel* model = table->model();
  ASSERT_EQ(model->rowCount(), 8);
  for (int row = 0; row < 8; ++row) {
    const learning::TrainingResult& want = expected[static_cast<std::size_t>(row)];
    const learning::TrainingResult got = dialog_.result(row);
    EXPECT_EQ(got.kind, want.kind);
    EXPECT_EQ(got.feature_set, want.feature_set);
    EXPECT_EQ(model->index(row, 0).data().toString(),
              QString::fromUtf8(anchoring::matcherKindName(want.kind)));
    const double metrics[] = {want.metrics.accuracy, want.metrics.precision, want.metrics.recall,
                              want.metrics.f1};
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(model->index(row, 2 + i).data(Qt::UserRole).toDouble(), metrics[i]) << row;
      EXPECT_EQ(model->index(row, 2 + i).data().toString(), QString::number(metrics[i], 'f', 4));
    }
    EXPECT_EQ(model->index(row, 6).data().toString(), QStringLiteral("120"));
  }
  EXPECT_EQ(model->index(1, 1).data().toString(), QStringLiteral("B: without time"));
  EXPECT_EQ(child<QProgressBar>(dialog_, "progress_bar")->value(),
            child<QProgressBar>(dialog_, "progress_bar")->maximum());

  // The chart: one bar series, accuracy and F1 for A and B, one bar per kind.
  auto* chart_view = child<QtCharts::QChartView>(dialog_, "chart_view");
  const auto series = chart_view->chart()->series();
  ASSERT_EQ(series.size(), 1);
  auto* bars = qobject_cast<QtCharts::QBarSeries*>(series.front());
  ASSERT_NE(bars, nullptr);
  ASSERT_EQ(bars->count(), 4);
  EXPECT_EQ(bars->barSets()[0]->label(), QStringLiteral("Accuracy A"));
  EXPECT_EQ(bars->barSets()[3]->label(), QStringLiteral("F1 B"));
  for (QtCharts::QBarSet* set : bars->barSets()) {
    EXPECT_EQ(set->count(), 4);
  }
  EXPECT_EQ(bars->barSets()[1]->at(2), expected[5].metrics.accuracy);  // knn, without time
  EXPECT_EQ(bars->barSets()[2]->at(0), expected[0].metrics.f1);        // svm, with time

  // A selected row fills the confusion matrix with its held-out counts.
  selectRow(5);
  auto* confusion = child<ConfusionMatrixView>(dialog_, "confusion_table");
  const learning::ConfusionCounts& counts = expected[5].confusion;
  EXPECT_EQ(confusion->countAt(0, 0), counts.true_positives);
  EXPECT_EQ(confusion->countAt(0, 1), counts.false_negatives);
  EXPECT_EQ(confusion->countAt(1, 0), counts.false_positives);
  EXPECT_EQ(confusion->countAt(1, 1), counts.true_negatives);
  EXPECT_EQ(confusion->countAt(0, 0) + confusion->countAt(0, 1) + confusion->countAt(1, 0) +
                confusion->countAt(1, 1),
            120u);
  EXPECT_TRUE(child<QPushButton>(dialog_, "use_model_button")->isEnabled());
}

TEST_F(TrainingDialogTest, UseThisModelHandsOverTheSelectedModel) {
  const auto pairs = test::syntheticPairs(300, 22);
  test::writeStore(path("labels.sqlite"), pairs);
  ASSERT_TRUE(dialog_.addStore(path("labels.sqlite")));
  trainAndWait();
  ASSERT_EQ(dialog_.resultCount(), 8);
  std::shared_ptr<const anchoring::Matcher> chosen;
  QString description;
  QObject::connect(&dialog_, &TrainingDialog::modelChosen,
                   [&](std::shared_ptr<const anchoring::Matcher> matcher, QString text) {
                     chosen = std::move(matcher);
                     description = std::move(text);
                   });
  selectRow(4);  // knn, with time
  click("use_model_button");
  ASSERT_NE(chosen, nullptr);
  EXPECT_EQ(chosen->kind(), MatcherKind::kKnn);
  EXPECT_EQ(chosen->featureSet(), FeatureSet::kWithTime);
  EXPECT_TRUE(description.contains(path("labels.sqlite"))) << description.toStdString();
  EXPECT_TRUE(dialog_.statusText().contains(QStringLiteral("next frame")));
  // It decides as a k-NN trained on the same 70 % does, on every held-out pair.
  const learning::Split split = learning::splitPairs(pairs, 0.7, 1);
  const auto knn =
      learning::trainMatcher(MatcherKind::kKnn, FeatureSet::kWithTime, split.train, {});
  for (const auto& pair : split.test) {
    EXPECT_EQ(chosen->score(pair.similarities), knn->score(pair.similarities));
  }
  // And a plain match is a match: the same object seen again at once.
  EXPECT_GT(chosen->score({1.0, 0.98, 0.99, 0.97, 1.0}), 0.0);
  EXPECT_LE(chosen->score({0.0, 0.5, 0.2, 0.3, 1.0}), 0.0);
}

TEST_F(TrainingDialogTest, SaveWritesTheModelWithItsSidecar) {
  const auto pairs = test::syntheticPairs(300, 23);
  test::writeStore(path("labels.sqlite"), pairs);
  ASSERT_TRUE(dialog_.addStore(path("labels.sqlite")));
  child<QRadioButton>(dialog_, "kfold_radio")->setChecked(true);
  child<QSpinBox>(dialog_, "folds_spin")->setValue(3);
  trainAndWait();
  ASSERT_EQ(dialog_.resultCount(), 8);
  const learning::TrainingResult saved = dialog_.result(7);  // normal_bayes, without time
  QString error;
  ASSERT_TRUE(dialog_.saveModel(7, path("bayes.yml"), &error)) << error.toStdString();
  const anchoring::LoadedMatcher loaded = anchoring::loadMatcher(path("bayes.yml").toStdString());
  ASSERT_TRUE(loaded.metadata.has_value());
  EXPECT_EQ(loaded.metadata->kind, MatcherKind::kNormalBayes);
  EXPECT_EQ(loaded.metadata->feature_set, FeatureSet::kWithoutTime);
  EXPECT_EQ(loaded.metadata->training_samples, 300u);  // k-fold keeps a model of all pairs
  EXPECT_EQ(loaded.metadata->training_data_hash, learning::hashLabelledPairs(pairs));
  EXPECT_NE(loaded.metadata->training_source.find("3-fold"), std::string::npos);
  EXPECT_NE(loaded.metadata->training_source.find(path("labels.sqlite").toStdString()),
            std::string::npos);
  ASSERT_TRUE(loaded.metadata->metrics.has_value());
  EXPECT_DOUBLE_EQ(loaded.metadata->metrics->f1, saved.metrics.f1);
  EXPECT_EQ(loaded.metadata->metrics->samples, 300u);
  for (const auto& pair : pairs) {
    EXPECT_NEAR(loaded.matcher->score(pair.similarities), saved.matcher->score(pair.similarities),
                1e-9);
  }
  EXPECT_FALSE(dialog_.saveModel(7, path("no/such/folder/bayes.yml"), &error));
  EXPECT_FALSE(error.isEmpty());
}

TEST_F(TrainingDialogTest, CancelStopsALongKFoldRunWithoutResults) {
  test::writeStore(path("labels.sqlite"), test::syntheticPairs(1500, 24, 0.3, 0.1));
  ASSERT_TRUE(dialog_.addStore(path("labels.sqlite")));
  for (const char* kind : {"kind_svm", "kind_knn", "kind_normal_bayes"}) {
    child<QCheckBox>(dialog_, kind)->setChecked(false);
  }
  child<QRadioButton>(dialog_, "kfold_radio")->setChecked(true);
  child<QSpinBox>(dialog_, "folds_spin")->setValue(10);
  click("train_button");
  ASSERT_TRUE(dialog_.isTraining());
  EXPECT_FALSE(child<QPushButton>(dialog_, "train_button")->isEnabled());
  // Cancel once the first MLP is under way: the run stops before the next of its 22 models.
  ASSERT_TRUE(QTest::qWaitFor(
      [this] { return dialog_.statusText().startsWith(QStringLiteral("Training: ")); }, 20000));
  click("cancel_button");
  ASSERT_TRUE(QTest::qWaitFor([this] { return !dialog_.isTraining(); }, 60000));
  EXPECT_TRUE(dialog_.statusText().contains(QStringLiteral("cancelled")))
      << dialog_.statusText().toStdString();
  EXPECT_EQ(dialog_.resultCount(), 0);
  EXPECT_EQ(child<QProgressBar>(dialog_, "progress_bar")->value(), 0);
  EXPECT_TRUE(child<QPushButton>(dialog_, "train_button")->isEnabled());
  EXPECT_FALSE(child<QPushButton>(dialog_, "use_model_button")->isEnabled());
}

TEST_F(TrainingDialogTest, ACorruptStoreIsShownAndLeftUntouched) {
  const QString junk = path("junk.sqlite");
  {
    std::ofstream out(junk.toStdString(), std::ios::binary);
    out << "not sqlite at all, just text\x01\x02\x03";
  }
  const std::string before = readBytes(junk);
  EXPECT_FALSE(dialog_.addStore(junk));
  auto* error = child<QLabel>(dialog_, "store_error_label");
  EXPECT_TRUE(error->isVisible());
  EXPECT_TRUE(error->text().contains(junk)) << error->text().toStdString();
  EXPECT_FALSE(error->text().contains(QLatin1Char('\n')));
  EXPECT_FALSE(child<QPushButton>(dialog_, "train_button")->isEnabled());
  EXPECT_FALSE(dialog_.addStore(path("missing.sqlite")));
  EXPECT_FALSE(QFileInfo::exists(path("missing.sqlite")));
  EXPECT_EQ(readBytes(junk), before);
}

TEST_F(TrainingDialogTest, ASingleClassIsAMessageNotACrash) {
  auto pairs = test::syntheticPairs(60, 25);
  for (auto& pair : pairs) {
    pair.label = 0;
  }
  test::writeStore(path("labels.sqlite"), pairs);
  ASSERT_TRUE(dialog_.addStore(path("labels.sqlite")));
  trainAndWait();
  EXPECT_TRUE(dialog_.statusText().startsWith(QStringLiteral("Training failed: ")))
      << dialog_.statusText().toStdString();
  EXPECT_TRUE(dialog_.statusText().contains(QStringLiteral("both")));
  EXPECT_EQ(dialog_.resultCount(), 0);
  EXPECT_TRUE(child<QPushButton>(dialog_, "train_button")->isEnabled());
}

}  // namespace
}  // namespace anchorlab::ui
