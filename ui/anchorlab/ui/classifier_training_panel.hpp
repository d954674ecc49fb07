#pragma once

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <QString>
#include <QStringList>
#include <QWidget>

#include <anchorlab/classification/classifier_trainer.hpp>

class QLabel;
class QPushButton;

namespace anchorlab::ui {

/// The training dialog's classifier part: trains the feature classifier from the class labels
/// of the dialog's label stores (segments a person named in the annotation panel), on a
/// stratified 70/30 split, and shows the held-out accuracy with and without the unknown class
/// and the count per class. "Use this classifier" swaps it into the running perception at the
/// next frame; "Save…" writes it with its sidecar, for `--classifier feature:FILE`. Training
/// runs on a worker thread; the GUI thread never waits for it, except to join it when the
/// panel goes. Children are named (train_classifier_button, use_classifier_button,
/// save_classifier_button, classifier_status_label).
class ClassifierTrainingPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ClassifierTrainingPanel(QWidget* parent = nullptr);
  ~ClassifierTrainingPanel() override;

  /// Trains from the class labels of the stores at `store_paths`; false while a run is going.
  bool train(const QStringList& store_paths);
  bool isTraining() const { return worker_.joinable(); }
  /// The status line: counts and accuracy, or why it could not train.
  QString statusText() const;
  /// The last classifier trained, or null.
  std::shared_ptr<const classification::FeatureClassifier> classifier() const;
  /// Saves the last classifier with its sidecar; false with a one-line `error` otherwise.
  bool save(const QString& path, QString* error) const;

 signals:
  /// "Use this classifier": classify from the next frame on with `classifier`.
  void classifierChosen(std::shared_ptr<const anchorlab::classification::Classifier> classifier,
                        QString description);
  /// A run ended (trained, or failed: see statusText()).
  void trainingFinished(bool ok);
  /// The panel wants the dialog's store paths to train on ("Train classifier" was clicked).
  void trainRequested();

 private:
  /// On the GUI thread, once the worker is done.
  void complete(std::optional<classification::HeldOutTraining> trained, QString sources,
                QString error);
  void updateButtons();

  QPushButton* train_button_;
  QPushButton* use_button_;
  QPushButton* save_button_;
  QLabel* status_label_;
  std::thread worker_;
  std::optional<classification::HeldOutTraining> trained_;
  QString sources_;
};

}  // namespace anchorlab::ui
