#include <exception>

#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

#include <anchorlab/learning/label_store.hpp>
#include <anchorlab/ui/label_store_list.hpp>

namespace anchorlab::ui {

LabelStoreList::LabelStoreList(QWidget* parent) : QWidget(parent) {
  list_ = new QListWidget;
  list_->setObjectName(QStringLiteral("store_list"));
  list_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  // A few stores at a time: three rows, then it scrolls.
  list_->setFixedHeight(list_->fontMetrics().height() * 3 + 4 * list_->frameWidth() + 8);
  auto* add_button = new QPushButton(tr("Add…"));
  add_button->setObjectName(QStringLiteral("add_store_button"));
  add_button->setToolTip(tr("Add label stores (SQLite files written by labelling)"));
  remove_button_ = new QPushButton(tr("Remove"));
  remove_button_->setObjectName(QStringLiteral("remove_store_button"));
  remove_button_->setEnabled(false);
  error_label_ = new QLabel;
  error_label_->setObjectName(QStringLiteral("store_error_label"));
  error_label_->setStyleSheet(QStringLiteral("color: #b00020;"));
  error_label_->setWordWrap(true);
  error_label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  error_label_->hide();

  auto* buttons = new QVBoxLayout;
  buttons->addWidget(add_button);
  buttons->addWidget(remove_button_);
  buttons->addStretch();
  auto* row = new QHBoxLayout;
  row->setContentsMargins(0, 0, 0, 0);
  row->addWidget(list_, 1);
  row->addLayout(buttons);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(row);
  layout->addWidget(error_label_);

  connect(add_button, &QPushButton::clicked, this, &LabelStoreList::chooseStores);
  connect(remove_button_, &QPushButton::clicked, this, &LabelStoreList::removeSelected);
  connect(list_, &QListWidget::itemSelectionChanged, this,
          [this] { remove_button_->setEnabled(!list_->selectedItems().isEmpty()); });
}

bool LabelStoreList::addStore(const QString& path) {
  const QString error = tryAdd(path);
  showError(error);
  return error.isEmpty();
}

QString LabelStoreList::tryAdd(const QString& path) {
  const QFileInfo info(path);
  const QString absolute = info.absoluteFilePath();
  if (paths().contains(absolute)) {
    return {};
  }
  // LabelStore::open creates a missing store and sets up an empty file as a new one; choosing a
  // store to train on must do neither.
  if (!info.isFile()) {
    return tr("%1: no such label store").arg(path);
  }
  if (info.size() == 0) {
    return tr("%1: empty file, not a label store").arg(path);
  }
  QString summary;
  try {
    const learning::LabelStore store = learning::LabelStore::open(absolute.toStdString());
    summary = tr("%1 — %2 pairs in %3 decisions, %4 class labels")
                  .arg(info.fileName())
                  .arg(store.rowCount())
                  .arg(store.decisionCount())
                  .arg(store.classLabelCount());
  } catch (const std::exception& e) {
    return QString::fromUtf8(e.what());
  }
  auto* item = new QListWidgetItem(summary, list_);
  item->setData(Qt::UserRole, absolute);
  item->setToolTip(absolute);
  emit changed();
  return {};
}

QStringList LabelStoreList::paths() const {
  QStringList result;
  for (int i = 0; i < list_->count(); ++i) {
    result << list_->item(i)->data(Qt::UserRole).toString();
  }
  return result;
}

QString LabelStoreList::errorText() const {
  return error_label_->text();
}

void LabelStoreList::chooseStores() {
  const QStringList chosen =
      QFileDialog::getOpenFileNames(this, tr("Add label stores"), QString(),
                                    tr("Label stores (*.sqlite *.sqlite3 *.db);;All files (*)"));
  QStringList errors;
  for (const QString& path : chosen) {
    const QString error = tryAdd(path);
    if (!error.isEmpty()) {
      errors << error;
    }
  }
  showError(errors.join(QLatin1Char('\n')));
}

void LabelStoreList::removeSelected() {
  const QList<QListWidgetItem*> selected = list_->selectedItems();
  for (QListWidgetItem* item : selected) {
    delete item;
  }
  if (!selected.isEmpty()) {
    emit changed();
  }
}

void LabelStoreList::showError(const QString& message) {
  error_label_->setText(message);
  error_label_->setVisible(!message.isEmpty());
}

}  // namespace anchorlab::ui
