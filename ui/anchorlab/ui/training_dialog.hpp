#pragma once

#include <memory>

#include <QDialog>
#include <QString>

#include <anchorlab/anchoring/matcher.hpp>
#include <anchorlab/classification/classifier.hpp>
#include <anchorlab/learning/training_run.hpp>

class QLabel;
class QProgressBar;
class QPushButton;
class QTableView;

namespace anchorlab::ui {

class ClassifierTrainingPanel;
class ConfusionMatrixView;
class LabelStoreList;
class TrainingChart;
class TrainingJob;
class TrainingOptions;
class TrainingResultsModel;

/// Retrains the matcher from label stores (issue 7) and trains the feature classifier from
/// their class labels (ClassifierTrainingPanel, issue 17): choose stores, kinds and feature sets and
/// the evaluation (the paper's 70/30 split with a seed, or seeded k-fold cross-validation), then
/// Train. Training runs on a worker thread (TrainingJob) with a progress bar and Cancel, which
/// takes effect between two models; the GUI thread never waits for it while the dialog lives. The
/// results show as a table (kind × feature set: accuracy, precision, recall, F1 of the match class,
/// test samples), a grouped bar chart and the confusion matrix of the selected row, whose model can
/// be used
/// ("Use this model" emits modelChosen) or saved with its sidecar. Closing the dialog cancels a
/// run. Every widget a test drives has an object name (train_button, cancel_button,
/// results_table, use_model_button, save_model_button, progress_bar, chart_view,
/// confusion_table, confusion_note, status_label, store_list, add_store_button,
/// remove_store_button, store_error_label, kind_<matcherKindName>, with_time_check,
/// without_time_check, holdout_radio, kfold_radio, seed_spin, folds_spin).
class TrainingDialog : public QDialog {
  Q_OBJECT

 public:
  explicit TrainingDialog(QWidget* parent = nullptr);
  /// Cancels a running run and waits for its current model.
  ~TrainingDialog() override;

  /// Adds a label store to train on (the main window pre-fills the store being annotated).
  /// False when it does not open; its one-line reason is then shown in the dialog, and the file
  /// is left as it was.
  bool addStore(const QString& path);
  /// The parameters of the four kinds for the next run (the configuration's training.* keys);
  /// the defaults are the paper's.
  void setTrainingParams(const learning::TrainingParams& params);
  /// The plan the next Train would run, as the widgets say.
  learning::TrainingPlan plan() const;

  /// True while a run is going.
  bool isTraining() const;
  /// Rows of the results table (0 before the first run, after a failed or cancelled one).
  int resultCount() const;
  /// The result in `row` of the table, in [0, resultCount()).
  learning::TrainingResult result(int row) const;
  /// The text of the status line (progress, "Training cancelled", errors, what was saved).
  QString statusText() const;

  /// Saves the model of `row` to `path` with its metadata sidecar (`path`.meta.json) through
  /// temporary files. False with a one-line `error` (when not null) otherwise.
  bool saveModel(int row, const QString& path, QString* error);

 signals:
  /// "Use this model": the model of the selected row, to be swapped in at the next frame, and a
  /// one-line description for the status bar. Emitted on the GUI thread; the matcher is not
  /// changed afterwards and may be used from any thread.
  void modelChosen(std::shared_ptr<const anchoring::Matcher> matcher, QString description);
  /// "Use this classifier" (the classifier part, ClassifierTrainingPanel): classify the
  /// percepts with it from the next frame on.
  void classifierChosen(std::shared_ptr<const anchorlab::classification::Classifier> classifier,
                        QString description);

 protected:
  void reject() override;

 private:
  QWidget* buildInputs();
  QWidget* buildResults();
  void updateButtons();
  void startTraining();
  void cancelTraining();
  void showProgress(double fraction, const QString& step);
  void showResults();
  void showFailure(const QString& message);
  void showCancelled();
  void showSelected();
  void useSelected();
  void saveSelected();
  /// The selected row of the results table, or -1.
  int selectedRow() const;
  void setStatus(const QString& text, bool error = false);

  learning::TrainingParams params_;
  TrainingJob* job_;
  TrainingResultsModel* results_model_;
  LabelStoreList* stores_;
  ClassifierTrainingPanel* classifier_panel_;
  TrainingOptions* options_;
  QPushButton* train_button_;
  QPushButton* cancel_button_;
  QProgressBar* progress_bar_;
  QLabel* status_label_;
  QTableView* results_table_;
  TrainingChart* chart_;
  ConfusionMatrixView* confusion_;
  QLabel* confusion_note_;
  QPushButton* use_button_;
  QPushButton* save_button_;
};

}  // namespace anchorlab::ui
