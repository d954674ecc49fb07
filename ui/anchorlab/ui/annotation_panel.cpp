#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include <anchorlab/anchoring/similarity.hpp>
#include <anchorlab/ui/anchor_palette.hpp>
#include <anchorlab/ui/anchor_thumbnails.hpp>
#include <anchorlab/ui/annotation_panel.hpp>

namespace anchorlab::ui {
namespace {

/// Slider steps per second of the window.
constexpr int kStepsPerSecond = 10;

QPushButton* button(const QString& text, const char* name, const QString& tip) {
  auto* b = new QPushButton(text);
  b->setObjectName(QString::fromLatin1(name));
  b->setToolTip(tip);
  return b;
}

}  // namespace

AnnotationPanel::AnnotationPanel(QWidget* parent)
    : QWidget(parent),
      store_label_(new QLabel),
      segment_label_(new QLabel),
      message_label_(new QLabel),
      counts_label_(new QLabel),
      window_label_(new QLabel),
      count_box_(new QSpinBox),
      window_slider_(new QSlider(Qt::Horizontal)),
      table_(new QTableWidget(0, 10)),
      new_object_(button(tr("New object (N)"), "new_object_button",
                         tr("The selected segment is none of these: label every pair 0 and "
                            "acquire a new anchor"))),
      undo_(button(tr("Undo"), "undo_button", tr("Undo the last decision (Ctrl+Z)"))),
      redo_(button(tr("Redo"), "redo_button", tr("Redo the last undone decision (Ctrl+Shift+Z)"))),
      next_uncertain_(button(tr("Next uncertain"), "next_uncertain_button",
                             tr("Select the segment of this frame whose matcher score is "
                                "closest to the decision boundary"))),
      stop_uncertain_(new QCheckBox(tr("Stop at uncertain decisions, |score| <"))),
      margin_box_(new QDoubleSpinBox),
      class_box_(new QComboBox),
      set_class_(button(tr("Set class (L)"), "set_class_button",
                        tr("Store what the selected segment is (e.g. mug) as a class label; "
                           "train the classifier from the store to use it"))) {
  store_label_->setWordWrap(true);
  segment_label_->setObjectName(QStringLiteral("segment_label"));
  message_label_->setObjectName(QStringLiteral("annotation_message"));
  message_label_->setWordWrap(true);
  counts_label_->setObjectName(QStringLiteral("counts_label"));
  count_box_->setObjectName(QStringLiteral("count_box"));
  count_box_->setRange(1, 9);  // keys 1–9 choose
  count_box_->setValue(3);
  count_box_->setToolTip(tr("Candidates shown: the best N anchors for the segment"));
  window_slider_->setObjectName(QStringLiteral("window_slider"));
  window_slider_->setRange(0, static_cast<int>(kMaxWindowS * kStepsPerSecond));
  window_slider_->setToolTip(
      tr("Time window k: anchors last seen in [t − k, t] are candidates "
         "(at the right end: every anchor)"));
  setWindowS(10.0);
  stop_uncertain_->setObjectName(QStringLiteral("stop_uncertain_box"));
  stop_uncertain_->setToolTip(
      tr("While playing, freeze at each frame where a pair's matcher "
         "score is this close to the decision boundary"));
  margin_box_->setRange(0.01, 2.0);
  margin_box_->setSingleStep(0.05);
  margin_box_->setValue(0.25);

  class_box_->setObjectName(QStringLiteral("class_box"));
  class_box_->setEditable(true);
  class_box_->setInsertPolicy(QComboBox::NoInsert);
  class_box_->setMinimumContentsLength(12);
  class_box_->setToolTip(tr("The selected segment's class: pick one or type a new name"));
  set_class_->setEnabled(false);
  connect(class_box_->lineEdit(), &QLineEdit::returnPressed, this, [this] {
    if (set_class_->isEnabled()) {
      set_class_->click();
    }
  });
  connect(set_class_, &QPushButton::clicked, this, [this] {
    const QString label = className();
    if (!label.isEmpty()) {
      emit classChosen(label);
    }
  });

  table_->setObjectName(QStringLiteral("candidate_table"));
  // The five similarities of the pair, in the order of anchoring::Feature, then the score.
  table_->setHorizontalHeaderLabels({tr("#"), tr("anchor"), tr("class"), tr("colour"),
                                     tr("s class"), tr("s colour"), tr("s pos"), tr("s size"),
                                     tr("s time"), tr("score")});
  table_->verticalHeader()->setVisible(false);
  table_->verticalHeader()->setDefaultSectionSize(AnchorThumbnails::kSize + 6);
  table_->setIconSize(QSize(AnchorThumbnails::kSize, AnchorThumbnails::kSize));
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setToolTip(tr("Click the anchor the segment is (or press its number)"));
  table_->horizontalHeader()->setStretchLastSection(true);
  // Room for the default three candidates without scrolling.
  table_->setMinimumHeight(table_->horizontalHeader()->sizeHint().height() +
                           3 * (AnchorThumbnails::kSize + 6) + 4);
  connect(table_, &QTableWidget::cellClicked, this, [this](int row, int) {
    if (row >= 0 && row < static_cast<int>(candidates_.size())) {
      emit candidateChosen(
          QString::fromStdString(candidates_[static_cast<std::size_t>(row)].anchor_id));
    }
  });

  connect(new_object_, &QPushButton::clicked, this, &AnnotationPanel::newObjectChosen);
  connect(undo_, &QPushButton::clicked, this, &AnnotationPanel::undoRequested);
  connect(redo_, &QPushButton::clicked, this, &AnnotationPanel::redoRequested);
  connect(next_uncertain_, &QPushButton::clicked, this, &AnnotationPanel::nextUncertainRequested);
  connect(count_box_, qOverload<int>(&QSpinBox::valueChanged), this,
          &AnnotationPanel::candidateQueryChanged);
  connect(window_slider_, &QSlider::valueChanged, this, [this] {
    updateWindowLabel();
    emit candidateQueryChanged();
  });
  const auto stop_changed = [this] {
    emit stopAtUncertainChanged(stop_uncertain_->isChecked(), margin_box_->value());
  };
  connect(stop_uncertain_, &QCheckBox::toggled, this, stop_changed);
  connect(margin_box_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, stop_changed);
  auto* open_store = button(tr("Label store…"), "open_store_button",
                            tr("Open or create the SQLite file the labels go to"));
  connect(open_store, &QPushButton::clicked, this, &AnnotationPanel::openStoreRequested);

  auto* store_row = new QHBoxLayout;
  store_row->addWidget(store_label_, 1);
  store_row->addWidget(open_store);
  auto* query_row = new QHBoxLayout;
  query_row->addWidget(new QLabel(tr("Best")));
  query_row->addWidget(count_box_);
  query_row->addWidget(new QLabel(tr("anchors, window k")));
  query_row->addWidget(window_slider_, 1);
  query_row->addWidget(window_label_);
  auto* choice_row = new QHBoxLayout;
  choice_row->addWidget(new_object_);
  choice_row->addWidget(next_uncertain_);
  choice_row->addStretch(1);
  choice_row->addWidget(undo_);
  choice_row->addWidget(redo_);
  auto* class_row = new QHBoxLayout;
  class_row->addWidget(new QLabel(tr("Class")));
  class_row->addWidget(class_box_, 1);
  class_row->addWidget(set_class_);
  auto* queue_row = new QHBoxLayout;
  queue_row->addWidget(stop_uncertain_);
  queue_row->addWidget(margin_box_);
  queue_row->addStretch(1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(store_row);
  layout->addWidget(segment_label_);
  layout->addLayout(query_row);
  layout->addWidget(table_, 1);
  layout->addLayout(choice_row);
  layout->addLayout(class_row);
  layout->addLayout(queue_row);
  layout->addWidget(counts_label_);
  layout->addWidget(message_label_);

  setStore({}, {});
  setFrozen(false, 0);
  setCounts({}, false, false);
}

int AnnotationPanel::candidateCount() const {
  return count_box_->value();
}

void AnnotationPanel::setCandidateCount(int count) {
  count_box_->setValue(count);
}

double AnnotationPanel::windowS() const {
  return window_slider_->value() >= window_slider_->maximum()
             ? -1.0
             : static_cast<double>(window_slider_->value()) / kStepsPerSecond;
}

void AnnotationPanel::setWindowS(double k_s) {
  window_slider_->setValue(k_s < 0.0 ? window_slider_->maximum()
                                     : static_cast<int>(std::lround(k_s * kStepsPerSecond)));
  updateWindowLabel();
}

void AnnotationPanel::updateWindowLabel() {
  const double k = windowS();
  window_label_->setText(k < 0.0 ? tr("all") : tr("%1 s").arg(k, 0, 'f', 1));
}

void AnnotationPanel::setStore(const QString& path, const QString& annotator) {
  store_label_->setText(path.isEmpty() ? tr("<i>No label store: open one to label decisions</i>")
                                       : tr("Labels go to <b>%1</b> as <b>%2</b>")
                                             .arg(QFileInfo(path).fileName().toHtmlEscaped(),
                                                  annotator.toHtmlEscaped()));
  store_label_->setToolTip(path);
}

void AnnotationPanel::setFrozen(bool frozen, std::size_t frame, std::size_t newest) {
  frozen_ = frozen;
  past_frame_ = frozen && newest > frame;
  if (!frozen) {
    setSegment({});
    segment_label_->setText(tr("Freeze (F) to annotate the frame shown"));
  } else if (past_frame_) {
    segment_label_->setText(tr("Frame %1 (the newest is %2): click a segment. Its labels are "
                               "stored with frame %1's similarities; the anchors since are not "
                               "re-decided")
                                .arg(frame)
                                .arg(newest));
  } else {
    segment_label_->setText(
        tr("Frozen at frame %1: click a segment in the camera view").arg(frame));
  }
  next_uncertain_->setEnabled(frozen);
}

void AnnotationPanel::setKnownClasses(const QStringList& labels) {
  const QString typed = class_box_->currentText();
  class_box_->clear();
  class_box_->addItems(labels);
  class_box_->setCurrentText(typed);
}

QString AnnotationPanel::className() const {
  return class_box_->currentText().trimmed();
}

void AnnotationPanel::setClassName(const QString& label) {
  class_box_->setCurrentText(label);
}

void AnnotationPanel::focusClass() {
  class_box_->setFocus();
  class_box_->lineEdit()->selectAll();
}

void AnnotationPanel::setSegment(const QString& percept_id) {
  segment_ = percept_id;
  candidates_.clear();
  table_->setRowCount(0);
  new_object_->setEnabled(!percept_id.isEmpty());
  set_class_->setEnabled(!percept_id.isEmpty());
  if (!percept_id.isEmpty()) {
    segment_label_->setText(
        (past_frame_ ? tr("Segment <b>%1</b> of an earlier frame: which anchor was it? (or set "
                          "its class)")
                     : tr("Segment <b>%1</b>: which anchor is it? (or set its class)"))
            .arg(percept_id));
  } else if (frozen_) {
    segment_label_->setText(tr("Click a segment in the camera view"));
  }
}

void AnnotationPanel::showCandidates(const CandidateList& candidates,
                                     const pipeline::Snapshot& snapshot,
                                     const AnchorThumbnails& thumbnails) {
  candidates_ = candidates;
  table_->setRowCount(static_cast<int>(candidates.size()));
  for (int row = 0; row < static_cast<int>(candidates.size()); ++row) {
    const anchoring::Candidate& candidate = candidates[static_cast<std::size_t>(row)];
    const QString id = QString::fromStdString(candidate.anchor_id);
    QString class_label;
    QString colour;
    for (const pipeline::AnchorSummary& anchor : snapshot.anchors) {
      if (anchor.id == candidate.anchor_id) {
        class_label = QString::fromStdString(anchor.class_label);
        colour = QString::fromStdString(anchor.color_word);
      }
    }
    auto* number = new QTableWidgetItem(QString::number(row + 1));
    const QImage thumbnail = thumbnails.thumbnail(id);
    if (!thumbnail.isNull()) {
      number->setIcon(QIcon(QPixmap::fromImage(thumbnail)));
    }
    table_->setItem(row, 0, number);
    auto* anchor_item = new QTableWidgetItem(id);
    anchor_item->setForeground(anchorColor(candidate.anchor_id));
    table_->setItem(row, 1, anchor_item);
    table_->setItem(row, 2, new QTableWidgetItem(class_label));
    table_->setItem(row, 3, new QTableWidgetItem(colour));
    for (int f = 0; f < anchoring::kFeatureCount; ++f) {
      table_->setItem(row, 4 + f,
                      new QTableWidgetItem(QString::number(
                          candidate.similarities[static_cast<std::size_t>(f)], 'f', 3)));
    }
    table_->setItem(row, 4 + anchoring::kFeatureCount,
                    new QTableWidgetItem(QString::number(candidate.score, 'f', 3)));
  }
  table_->resizeColumnsToContents();
  if (candidates.empty()) {
    showMessage(tr("No anchor in the window: this segment can only be a new object (N)"));
  }
}

void AnnotationPanel::setCounts(const AnnotationCounts& counts, bool can_undo, bool can_redo) {
  counts_label_->setText(
      tr("This session: %1 decisions, %2 labels (%3 match, %4 no match), %5 class labels")
          .arg(counts.decisions)
          .arg(counts.labels)
          .arg(counts.matches)
          .arg(counts.non_matches)
          .arg(counts.class_labels));
  undo_->setEnabled(can_undo);
  redo_->setEnabled(can_redo);
}

QString AnnotationPanel::countsText() const {
  return counts_label_->text();
}

void AnnotationPanel::showMessage(const QString& message, bool error) {
  message_label_->setStyleSheet(error ? QStringLiteral("color: #b00020;") : QString());
  message_label_->setText(message);
}

QString AnnotationPanel::message() const {
  return message_label_->text();
}

}  // namespace anchorlab::ui
