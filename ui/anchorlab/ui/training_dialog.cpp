#include <algorithm>
#include <exception>

#include <QDialogButtonBox>
#include <QFileDialog>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>

#include <anchorlab/anchoring/matcher_io.hpp>
#include <anchorlab/ui/confusion_matrix_view.hpp>
#include <anchorlab/ui/label_store_list.hpp>
#include <anchorlab/ui/classifier_training_panel.hpp>
#include <anchorlab/ui/training_chart.hpp>
#include <anchorlab/ui/training_dialog.hpp>
#include <anchorlab/ui/training_job.hpp>
#include <anchorlab/ui/training_options.hpp>
#include <anchorlab/ui/training_results_model.hpp>

namespace anchorlab::ui {
namespace {

// The progress bar's range: fine enough for a smooth bar, coarse enough for an int.
constexpr int kProgressSteps = 1000;

QString qt(const std::string& text) {
  return QString::fromStdString(text);
}

}  // namespace

TrainingDialog::TrainingDialog(QWidget* parent)
    : QDialog(parent), job_(new TrainingJob(this)), results_model_(new TrainingResultsModel(this)) {
  setWindowTitle(tr("Train matcher and classifier"));
  use_button_ = new QPushButton(tr("Use this model"));
  use_button_->setObjectName(QStringLiteral("use_model_button"));
  use_button_->setToolTip(tr("Swap the running matcher for the selected model at the next frame"));
  save_button_ = new QPushButton(tr("Save…"));
  save_button_->setObjectName(QStringLiteral("save_model_button"));
  save_button_->setToolTip(tr("Write the selected model with its metadata sidecar"));
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
  buttons->addButton(use_button_, QDialogButtonBox::ActionRole);
  buttons->addButton(save_button_, QDialogButtonBox::ActionRole);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(buildInputs());
  layout->addWidget(buildResults(), 1);
  layout->addWidget(buttons);

  connect(buttons, &QDialogButtonBox::rejected, this, &TrainingDialog::reject);
  connect(use_button_, &QPushButton::clicked, this, &TrainingDialog::useSelected);
  connect(save_button_, &QPushButton::clicked, this, &TrainingDialog::saveSelected);
  connect(job_, &TrainingJob::progressed, this, &TrainingDialog::showProgress);
  connect(job_, &TrainingJob::finished, this, &TrainingDialog::showResults);
  connect(job_, &TrainingJob::failed, this, &TrainingDialog::showFailure);
  connect(job_, &TrainingJob::cancelled, this, &TrainingDialog::showCancelled);
  connect(results_table_->selectionModel(), &QItemSelectionModel::selectionChanged, this,
          &TrainingDialog::showSelected);
  showSelected();
  resize(1000, 900);
}

TrainingDialog::~TrainingDialog() = default;

QWidget* TrainingDialog::buildInputs() {
  stores_ = new LabelStoreList;
  auto* stores_box = new QGroupBox(tr("Label stores"));
  auto* stores_layout = new QVBoxLayout(stores_box);
  stores_layout->addWidget(stores_);

  options_ = new TrainingOptions;

  train_button_ = new QPushButton(tr("Train"));
  train_button_->setObjectName(QStringLiteral("train_button"));
  train_button_->setDefault(true);
  cancel_button_ = new QPushButton(tr("Cancel"));
  cancel_button_->setObjectName(QStringLiteral("cancel_button"));
  cancel_button_->setToolTip(tr("Stop after the model being trained"));
  progress_bar_ = new QProgressBar;
  progress_bar_->setObjectName(QStringLiteral("progress_bar"));
  progress_bar_->setRange(0, kProgressSteps);
  progress_bar_->setValue(0);
  status_label_ = new QLabel;
  status_label_->setObjectName(QStringLiteral("status_label"));
  status_label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  status_label_->setWordWrap(true);
  auto* run_row = new QHBoxLayout;
  run_row->addWidget(train_button_);
  run_row->addWidget(progress_bar_, 1);
  run_row->addWidget(cancel_button_);

  classifier_panel_ = new ClassifierTrainingPanel;
  classifier_panel_->setObjectName(QStringLiteral("classifier_panel"));
  auto* classifier_box = new QGroupBox(tr("Classifier, from the stores' class labels"));
  auto* classifier_layout = new QVBoxLayout(classifier_box);
  classifier_layout->addWidget(classifier_panel_);

  auto* matcher_box = new QGroupBox(tr("Matcher, from the stores' decisions"));
  auto* matcher_layout = new QVBoxLayout(matcher_box);
  matcher_layout->addWidget(options_);
  matcher_layout->addLayout(run_row);
  matcher_layout->addWidget(status_label_);

  auto* inputs = new QWidget;
  auto* layout = new QVBoxLayout(inputs);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(stores_box, 1);
  layout->addWidget(classifier_box);
  layout->addWidget(matcher_box);

  connect(train_button_, &QPushButton::clicked, this, &TrainingDialog::startTraining);
  connect(classifier_panel_, &ClassifierTrainingPanel::trainRequested, this,
          [this] { classifier_panel_->train(stores_->paths()); });
  connect(classifier_panel_, &ClassifierTrainingPanel::classifierChosen, this,
          &TrainingDialog::classifierChosen);
  connect(cancel_button_, &QPushButton::clicked, this, &TrainingDialog::cancelTraining);
  connect(stores_, &LabelStoreList::changed, this, &TrainingDialog::updateButtons);
  connect(options_, &TrainingOptions::changed, this, &TrainingDialog::updateButtons);
  return inputs;
}

QWidget* TrainingDialog::buildResults() {
  results_table_ = new QTableView;
  results_table_->setObjectName(QStringLiteral("results_table"));
  results_table_->setModel(results_model_);
  results_table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  results_table_->setSelectionMode(QAbstractItemView::SingleSelection);
  results_table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  results_table_->verticalHeader()->setVisible(false);
  results_table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  // Room for the eight rows of four kinds × two feature sets without scrolling.
  results_table_->setMinimumHeight(results_table_->verticalHeader()->defaultSectionSize() * 8 +
                                   results_table_->horizontalHeader()->sizeHint().height() + 4);
  chart_ = new TrainingChart;
  chart_->setObjectName(QStringLiteral("chart_view"));
  confusion_ = new ConfusionMatrixView;
  confusion_->setObjectName(QStringLiteral("confusion_table"));
  confusion_note_ = new QLabel;
  confusion_note_->setObjectName(QStringLiteral("confusion_note"));
  confusion_note_->setWordWrap(true);
  confusion_note_->setAlignment(Qt::AlignLeft | Qt::AlignTop);

  auto* confusion_box = new QGroupBox(tr("Confusion matrix of the selected row"));
  auto* confusion_layout = new QVBoxLayout(confusion_box);
  confusion_layout->addWidget(confusion_);
  confusion_layout->addWidget(confusion_note_, 1);
  // The table over its whole width (seven columns); below it the selected row's confusion
  // matrix beside the chart of every row.
  auto* lower = new QSplitter(Qt::Horizontal);
  lower->addWidget(confusion_box);
  lower->addWidget(chart_);
  lower->setSizes({420, 560});
  lower->setChildrenCollapsible(false);
  auto* splitter = new QSplitter(Qt::Vertical);
  splitter->addWidget(results_table_);
  splitter->addWidget(lower);
  splitter->setStretchFactor(1, 1);
  splitter->setChildrenCollapsible(false);
  return splitter;
}

bool TrainingDialog::addStore(const QString& path) {
  const bool added = stores_->addStore(path);
  updateButtons();
  return added;
}

void TrainingDialog::setTrainingParams(const learning::TrainingParams& params) {
  params_ = params;
}

learning::TrainingPlan TrainingDialog::plan() const {
  return options_->plan(params_);
}

bool TrainingDialog::isTraining() const {
  return job_->isRunning();
}

int TrainingDialog::resultCount() const {
  return results_model_->rowCount();
}

learning::TrainingResult TrainingDialog::result(int row) const {
  return results_model_->results().at(static_cast<std::size_t>(row));
}

QString TrainingDialog::statusText() const {
  return status_label_->text();
}

bool TrainingDialog::saveModel(int row, const QString& path, QString* error) {
  try {
    const learning::TrainingResult chosen = result(row);
    anchoring::saveMatcher(*chosen.matcher, learning::metadataOf(chosen, job_->sources()),
                           path.toStdString());
    return true;
  } catch (const std::exception& e) {
    if (error != nullptr) {
      *error = QString::fromUtf8(e.what());
    }
    return false;
  }
}

void TrainingDialog::reject() {
  job_->cancel();
  QDialog::reject();
}

void TrainingDialog::updateButtons() {
  const learning::TrainingPlan next = plan();
  const bool training = isTraining();
  train_button_->setEnabled(!training && !stores_->paths().isEmpty() && !next.kinds.empty() &&
                            !next.feature_sets.empty());
  cancel_button_->setEnabled(training);
  const bool selected = !training && selectedRow() >= 0;
  use_button_->setEnabled(selected);
  save_button_->setEnabled(selected);
}

void TrainingDialog::startTraining() {
  std::vector<std::string> paths;
  for (const QString& path : stores_->paths()) {
    paths.push_back(path.toStdString());
  }
  if (!job_->start(std::move(paths), plan())) {
    return;
  }
  // The old results go: what is shown always belongs to the last run.
  results_model_->setResults({});
  chart_->setResults({});
  showSelected();
  progress_bar_->setValue(0);
  setStatus(tr("Training…"));
  updateButtons();
}

void TrainingDialog::cancelTraining() {
  job_->cancel();
  cancel_button_->setEnabled(false);
  setStatus(tr("Cancelling after the model being trained…"));
}

void TrainingDialog::showProgress(double fraction, const QString& step) {
  if (!isTraining()) {
    return;
  }
  progress_bar_->setValue(static_cast<int>(fraction * kProgressSteps + 0.5));
  if (cancel_button_->isEnabled()) {
    setStatus(tr("Training: %1").arg(step));
  }
}

void TrainingDialog::showResults() {
  const std::vector<learning::TrainingResult>& results = job_->results();
  results_model_->setResults(results);
  chart_->setResults(results);
  progress_bar_->setValue(kProgressSteps);
  setStatus(results.empty() ? tr("Trained nothing")
                            : tr("Trained %1 models on %2, each kept on %3")
                                  .arg(results.size())
                                  .arg(qt(job_->sources()), qt(results.front().training_note)));
  // The best F1 first in view, so the usual choice is one click away.
  const auto best =
      std::max_element(results.begin(), results.end(),
                       [](const auto& a, const auto& b) { return a.metrics.f1 < b.metrics.f1; });
  if (best != results.end()) {
    results_table_->selectRow(static_cast<int>(best - results.begin()));
  }
  updateButtons();
}

void TrainingDialog::showFailure(const QString& message) {
  progress_bar_->setValue(0);
  setStatus(tr("Training failed: %1").arg(message), true);
  updateButtons();
}

void TrainingDialog::showCancelled() {
  progress_bar_->setValue(0);
  setStatus(tr("Training cancelled; no results"));
  updateButtons();
}

void TrainingDialog::showSelected() {
  const int row = selectedRow();
  if (row < 0) {
    confusion_->clearCounts();
    confusion_note_->setText(tr("Select a row to see its held-out decisions."));
  } else {
    const learning::TrainingResult chosen = result(row);
    confusion_->setCounts(chosen.confusion);
    confusion_note_->setText(tr("%1, %2: %3 held-out pairs. Its model was trained on %4.")
                                 .arg(QString::fromUtf8(anchoring::matcherKindName(chosen.kind)),
                                      TrainingResultsModel::featureSetLabel(chosen.feature_set))
                                 .arg(chosen.confusion.total())
                                 .arg(qt(chosen.training_note)));
  }
  updateButtons();
}

void TrainingDialog::useSelected() {
  const int row = selectedRow();
  if (row < 0) {
    return;
  }
  const learning::TrainingResult chosen = result(row);
  const QString description = qt(chosen.matcher->description());
  emit modelChosen(chosen.matcher, description);
  setStatus(tr("In use from the next frame: %1").arg(description));
}

void TrainingDialog::saveSelected() {
  const int row = selectedRow();
  if (row < 0) {
    return;
  }
  const learning::TrainingResult chosen = result(row);
  const QString suggested =
      QStringLiteral("%1-%2.yml")
          .arg(QString::fromUtf8(anchoring::matcherKindName(chosen.kind)),
               QString::fromUtf8(anchoring::featureSetName(chosen.feature_set)));
  const QString path = QFileDialog::getSaveFileName(this, tr("Save matcher model"), suggested,
                                                    tr("OpenCV models (*.yml *.xml *.json)"));
  if (path.isEmpty()) {
    return;
  }
  QString error;
  if (saveModel(row, path, &error)) {
    setStatus(tr("Saved %1 with its sidecar %2")
                  .arg(path, qt(anchoring::sidecarPath(path.toStdString()))));
  } else {
    setStatus(tr("Not saved: %1").arg(error), true);
  }
}

int TrainingDialog::selectedRow() const {
  const QModelIndexList rows = results_table_->selectionModel()->selectedRows();
  return rows.isEmpty() ? -1 : rows.front().row();
}

void TrainingDialog::setStatus(const QString& text, bool error) {
  status_label_->setStyleSheet(error ? QStringLiteral("color: #b00020;") : QString());
  status_label_->setText(text);
}

}  // namespace anchorlab::ui
