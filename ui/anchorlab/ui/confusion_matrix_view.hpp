#pragma once

#include <QTableWidget>

#include <anchorlab/learning/matcher_trainer.hpp>

namespace anchorlab::ui {

/// A 2 × 2 confusion matrix of the match class: rows the true label (match, no match), columns
/// the decision (match, no match), each cell a count of held-out pairs with its share of the
/// row. Read-only; blank until setCounts().
class ConfusionMatrixView : public QTableWidget {
  Q_OBJECT

 public:
  explicit ConfusionMatrixView(QWidget* parent = nullptr);

  /// Shows `counts`.
  void setCounts(const learning::ConfusionCounts& counts);
  /// Blanks every cell.
  void clearCounts();
  /// The count in a cell as shown (row 0 true match, column 0 decided match); 0 when blank.
  std::size_t countAt(int row, int column) const;
};

}  // namespace anchorlab::ui
