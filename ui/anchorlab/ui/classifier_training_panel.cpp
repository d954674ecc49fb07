#include <exception>
#include <utility>

#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include <anchorlab/classification/classifier_io.hpp>
#include <anchorlab/learning/label_store.hpp>
#include <anchorlab/pipeline/class_labels.hpp>
#include <anchorlab/ui/classifier_training_panel.hpp>

namespace anchorlab::ui {
namespace {

QPushButton* button(const QString& text, const char* name, const QString& tip) {
  auto* b = new QPushButton(text);
  b->setObjectName(QString::fromLatin1(name));
  b->setToolTip(tip);
  return b;
}

// The seed of the 70/30 split, as train-classifier's default.
constexpr std::uint64_t kSplitSeed = 1;

}  // namespace

ClassifierTrainingPanel::ClassifierTrainingPanel(QWidget* parent)
    : QWidget(parent),
      train_button_(button(tr("Train classifier"), "train_classifier_button",
                           tr("Train the feature classifier from the class labels of the stores "
                              "above (70/30 split, seed 1)"))),
      use_button_(button(tr("Use this classifier"), "use_classifier_button",
                         tr("Classify the percepts with it from the next frame on"))),
      save_button_(button(tr("Save classifier…"), "save_classifier_button",
                          tr("Write it with its sidecar, for --classifier feature:FILE"))),
      status_label_(new QLabel) {
  status_label_->setObjectName(QStringLiteral("classifier_status_label"));
  status_label_->setWordWrap(true);
  status_label_->setText(tr("Set segments' classes in the annotation panel (L), then train"));
  auto* row = new QHBoxLayout;
  row->addWidget(train_button_);
  row->addStretch(1);
  row->addWidget(use_button_);
  row->addWidget(save_button_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(row);
  layout->addWidget(status_label_);

  connect(train_button_, &QPushButton::clicked, this, &ClassifierTrainingPanel::trainRequested);
  connect(use_button_, &QPushButton::clicked, this, [this] {
    if (trained_) {
      emit classifierChosen(trained_->classifier,
                            QString::fromStdString(trained_->classifier->describe()));
    }
  });
  connect(save_button_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Save classifier"), QStringLiteral("classifier.yml"), tr("Models (*.yml)"));
    QString error;
    if (!path.isEmpty() && !save(path, &error)) {
      status_label_->setText(error);
    } else if (!path.isEmpty()) {
      status_label_->setText(tr("Saved %1 (and its .meta.json)").arg(path));
    }
  });
  updateButtons();
}

ClassifierTrainingPanel::~ClassifierTrainingPanel() {
  if (worker_.joinable()) {
    worker_.join();  // a forest of a few hundred segments: a second or two
  }
}

bool ClassifierTrainingPanel::train(const QStringList& store_paths) {
  if (worker_.joinable()) {
    return false;
  }
  std::vector<std::string> paths;
  for (const QString& path : store_paths) {
    paths.push_back(path.toStdString());
  }
  status_label_->setText(tr("Training the classifier…"));
  worker_ = std::thread([this, paths] {
    std::optional<classification::HeldOutTraining> trained;
    QString sources;
    QString error;
    try {
      std::vector<classification::LabelledSegment> segments;
      for (const std::string& path : paths) {
        auto more = pipeline::segmentsOfStore(learning::LabelStore::open(path));
        std::move(more.begin(), more.end(), std::back_inserter(segments));
        sources += QString::fromStdString((sources.isEmpty() ? "" : ", ") + path) +
                   QStringLiteral(" (class labels)");
      }
      if (segments.empty()) {
        throw std::invalid_argument(
            "the stores hold no class labels: set segments' classes in the annotation panel");
      }
      trained = classification::trainWithHeldOut(segments, 0.7, kSplitSeed,
                                                 classification::ForestParams{});
    } catch (const std::exception& e) {
      error = QString::fromUtf8(e.what());
    }
    QMetaObject::invokeMethod(
        this,
        [this, trained = std::move(trained), sources, error]() mutable {
          complete(std::move(trained), sources, error);
        },
        Qt::QueuedConnection);
  });
  updateButtons();
  return true;
}

void ClassifierTrainingPanel::complete(std::optional<classification::HeldOutTraining> trained,
                                       QString sources, QString error) {
  worker_.join();
  if (!trained) {
    status_label_->setText(tr("Could not train the classifier: %1").arg(error));
    updateButtons();
    emit trainingFinished(false);
    return;
  }
  trained_ = std::move(trained);
  sources_ = sources;
  QStringList counts;
  for (const auto& [label, count] : trained_->counts) {
    counts << tr("%1 %2").arg(QString::fromStdString(label)).arg(count);
  }
  status_label_->setText(
      tr("%1 labels (%2): held-out accuracy %3 on %4 segments, %5 with the unknown class")
          .arg(trained_->labels.size())
          .arg(counts.join(QStringLiteral(", ")))
          .arg(trained_->metrics.accuracy, 0, 'f', 3)
          .arg(trained_->metrics.samples)
          .arg(trained_->with_unknown.accuracy, 0, 'f', 3));
  updateButtons();
  emit trainingFinished(true);
}

QString ClassifierTrainingPanel::statusText() const {
  return status_label_->text();
}

std::shared_ptr<const classification::FeatureClassifier> ClassifierTrainingPanel::classifier()
    const {
  return trained_ ? trained_->classifier : nullptr;
}

bool ClassifierTrainingPanel::save(const QString& path, QString* error) const {
  if (!trained_) {
    if (error) {
      *error = tr("Train a classifier first");
    }
    return false;
  }
  const classification::ClassifierMetadata metadata =
      classification::metadataOf(*trained_, sources_.toStdString(), kSplitSeed);
  try {
    classification::saveFeatureClassifier(*trained_->classifier, metadata, path.toStdString());
  } catch (const std::exception& e) {
    if (error) {
      *error = QString::fromUtf8(e.what());
    }
    return false;
  }
  return true;
}

void ClassifierTrainingPanel::updateButtons() {
  train_button_->setEnabled(!worker_.joinable());
  use_button_->setEnabled(trained_.has_value());
  save_button_->setEnabled(trained_.has_value());
}

}  // namespace anchorlab::ui
