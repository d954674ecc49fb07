#include <QBrush>
#include <QColor>
#include <QHeaderView>

#include <anchorlab/ui/confusion_matrix_view.hpp>

namespace anchorlab::ui {

ConfusionMatrixView::ConfusionMatrixView(QWidget* parent) : QTableWidget(2, 2, parent) {
  setHorizontalHeaderLabels({tr("decided:\nmatch"), tr("decided:\nno match")});
  setVerticalHeaderLabels({tr("true: match"), tr("true: no match")});
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  setSelectionMode(QAbstractItemView::NoSelection);
  setFocusPolicy(Qt::NoFocus);
  horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  // Two rows and the header, no more: the note under it needs the room.
  const int rows_height = 2 * verticalHeader()->defaultSectionSize();
  setFixedHeight(rows_height + horizontalHeader()->sizeHint().height() + 2 * frameWidth());
  setMinimumWidth(360);
  for (int row = 0; row < 2; ++row) {
    for (int column = 0; column < 2; ++column) {
      auto* item = new QTableWidgetItem;
      item->setTextAlignment(Qt::AlignCenter);
      // Correct decisions on the diagonal in green, mistakes in red, as the eye expects.
      item->setBackground(row == column ? QColor(0xe3, 0xf2, 0xe1) : QColor(0xfb, 0xe4, 0xe4));
      setItem(row, column, item);
    }
  }
  clearCounts();
}

void ConfusionMatrixView::setCounts(const learning::ConfusionCounts& counts) {
  const std::size_t cells[2][2] = {{counts.true_positives, counts.false_negatives},
                                   {counts.false_positives, counts.true_negatives}};
  for (int row = 0; row < 2; ++row) {
    const std::size_t row_total = cells[row][0] + cells[row][1];
    for (int column = 0; column < 2; ++column) {
      const std::size_t count = cells[row][column];
      const double share = row_total > 0 ? 100.0 * count / row_total : 0.0;
      item(row, column)->setData(Qt::UserRole, static_cast<qulonglong>(count));
      item(row, column)->setText(QStringLiteral("%1  (%2 %)").arg(count).arg(share, 0, 'f', 0));
      item(row, column)
          ->setToolTip(tr("%1 of the %2 pairs in this row (%3 %)")
                           .arg(count)
                           .arg(row_total)
                           .arg(share, 0, 'f', 1));
    }
  }
}

void ConfusionMatrixView::clearCounts() {
  for (int row = 0; row < 2; ++row) {
    for (int column = 0; column < 2; ++column) {
      item(row, column)->setData(Qt::UserRole, QVariant());
      item(row, column)->setText(QStringLiteral("—"));
    }
  }
}

std::size_t ConfusionMatrixView::countAt(int row, int column) const {
  const QTableWidgetItem* cell = item(row, column);
  return cell != nullptr ? cell->data(Qt::UserRole).toULongLong() : 0;
}

}  // namespace anchorlab::ui
