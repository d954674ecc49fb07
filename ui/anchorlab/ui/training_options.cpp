#include <QCheckBox>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QRadioButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <anchorlab/ui/training_options.hpp>
#include <anchorlab/ui/training_results_model.hpp>

namespace anchorlab::ui {
namespace {

using anchoring::FeatureSet;
using anchoring::MatcherKind;

// What each kind is, as DESIGN.md §1.4 has it.
QString kindToolTip(MatcherKind kind) {
  switch (kind) {
    case MatcherKind::kSvm:
      return QObject::tr("ν-SVM (ν 0.1, histogram-intersection kernel)");
    case MatcherKind::kMlp:
      return QObject::tr("MLP x-10-15-2, back-propagation");
    case MatcherKind::kKnn:
      return QObject::tr("k-nearest neighbours (k 3)");
    default:
      return QObject::tr("Normal Bayes classifier");
  }
}

}  // namespace

TrainingOptions::TrainingOptions(QWidget* parent) : QWidget(parent) {
  auto* kinds_box = new QGroupBox(tr("Kinds"));
  auto* kinds_layout = new QHBoxLayout(kinds_box);
  for (MatcherKind kind :
       {MatcherKind::kSvm, MatcherKind::kMlp, MatcherKind::kKnn, MatcherKind::kNormalBayes}) {
    const QString name = QString::fromUtf8(anchoring::matcherKindName(kind));
    auto* check = new QCheckBox(name);
    check->setObjectName(QStringLiteral("kind_") + name);
    check->setToolTip(kindToolTip(kind));
    check->setChecked(true);
    kinds_layout->addWidget(check);
    kind_checks_[kind] = check;
    connect(check, &QCheckBox::toggled, this, &TrainingOptions::changed);
  }
  kinds_layout->addStretch();

  auto* sets_box = new QGroupBox(tr("Features"));
  auto* sets_layout = new QHBoxLayout(sets_box);
  with_time_check_ = new QCheckBox(TrainingResultsModel::featureSetLabel(FeatureSet::kWithTime));
  with_time_check_->setObjectName(QStringLiteral("with_time_check"));
  with_time_check_->setToolTip(tr("All five similarities (the paper's column A)"));
  without_time_check_ =
      new QCheckBox(TrainingResultsModel::featureSetLabel(FeatureSet::kWithoutTime));
  without_time_check_->setObjectName(QStringLiteral("without_time_check"));
  without_time_check_->setToolTip(tr("Class, colour, position and size only (column B)"));
  for (QCheckBox* check : {with_time_check_, without_time_check_}) {
    check->setChecked(true);
    sets_layout->addWidget(check);
    connect(check, &QCheckBox::toggled, this, &TrainingOptions::changed);
  }
  sets_layout->addStretch();

  auto* evaluation_box = new QGroupBox(tr("Evaluation"));
  auto* holdout_radio = new QRadioButton(tr("70/30 split"));
  holdout_radio->setObjectName(QStringLiteral("holdout_radio"));
  holdout_radio->setToolTip(tr("Train on 70 % of the pairs, test on the other 30 % (the paper)"));
  holdout_radio->setChecked(true);
  kfold_radio_ = new QRadioButton(tr("k-fold cross-validation, k ="));
  kfold_radio_->setObjectName(QStringLiteral("kfold_radio"));
  kfold_radio_->setToolTip(
      tr("Every pair is tested once; the model kept is then trained on all pairs"));
  folds_spin_ = new QSpinBox;
  folds_spin_->setObjectName(QStringLiteral("folds_spin"));
  folds_spin_->setRange(2, 20);
  folds_spin_->setValue(5);
  folds_spin_->setEnabled(false);
  seed_spin_ = new QSpinBox;
  seed_spin_->setObjectName(QStringLiteral("seed_spin"));
  seed_spin_->setRange(0, 999999);
  seed_spin_->setValue(1);
  seed_spin_->setToolTip(tr("Seed of the shuffle behind the split or the folds"));
  auto* evaluation_layout = new QHBoxLayout(evaluation_box);
  evaluation_layout->addWidget(holdout_radio);
  evaluation_layout->addSpacing(12);
  evaluation_layout->addWidget(kfold_radio_);
  evaluation_layout->addWidget(folds_spin_);
  evaluation_layout->addSpacing(24);
  evaluation_layout->addWidget(new QLabel(tr("Seed")));
  evaluation_layout->addWidget(seed_spin_);
  evaluation_layout->addStretch();
  connect(kfold_radio_, &QRadioButton::toggled, folds_spin_, &QSpinBox::setEnabled);

  auto* choices_row = new QHBoxLayout;
  choices_row->addWidget(kinds_box, 3);
  choices_row->addWidget(sets_box, 2);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(choices_row);
  layout->addWidget(evaluation_box);
}

learning::TrainingPlan TrainingOptions::plan(const learning::TrainingParams& params) const {
  learning::TrainingPlan plan;
  plan.kinds.clear();
  for (const auto& [kind, check] : kind_checks_) {
    if (check->isChecked()) {
      plan.kinds.push_back(kind);
    }
  }
  plan.feature_sets.clear();
  if (with_time_check_->isChecked()) {
    plan.feature_sets.push_back(FeatureSet::kWithTime);
  }
  if (without_time_check_->isChecked()) {
    plan.feature_sets.push_back(FeatureSet::kWithoutTime);
  }
  plan.evaluation.method = kfold_radio_->isChecked() ? learning::Evaluation::Method::kKFold
                                                     : learning::Evaluation::Method::kHoldout;
  plan.evaluation.folds = folds_spin_->value();
  plan.evaluation.seed = static_cast<std::uint64_t>(seed_spin_->value());
  plan.params = params;
  return plan;
}

}  // namespace anchorlab::ui
