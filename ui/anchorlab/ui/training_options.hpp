#pragma once

#include <map>

#include <QWidget>

#include <anchorlab/learning/training_run.hpp>

class QCheckBox;
class QRadioButton;
class QSpinBox;

namespace anchorlab::ui {

/// The choices of a training run: which of the four kinds (checkboxes kind_svm, kind_mlp,
/// kind_knn, kind_normal_bayes), which feature sets (with_time_check, without_time_check) and
/// the evaluation (holdout_radio for the 70/30 split, kfold_radio with folds_spin for k-fold,
/// seed_spin for either). Everything is checked at first, with the paper's 70/30 split, seed 1.
class TrainingOptions : public QWidget {
  Q_OBJECT

 public:
  explicit TrainingOptions(QWidget* parent = nullptr);

  /// The plan the widgets describe, with `params` for the kinds.
  learning::TrainingPlan plan(const learning::TrainingParams& params) const;

 signals:
  /// A kind or feature set was checked or unchecked.
  void changed();

 private:
  std::map<anchoring::MatcherKind, QCheckBox*> kind_checks_;
  QCheckBox* with_time_check_;
  QCheckBox* without_time_check_;
  QRadioButton* kfold_radio_;
  QSpinBox* seed_spin_;
  QSpinBox* folds_spin_;
};

}  // namespace anchorlab::ui
