#pragma once

#include <QStringList>
#include <QWidget>

class QLabel;
class QLineEdit;
class QListWidget;

namespace anchorlab::ui {

/// The reasoner's query box (DESIGN.md §1.6 "queries"): a goal such as `under(block-1, C)`,
/// answered with probabilities after every frame. The line edit is named "query_box" and the
/// answer list "query_answers", so tests and scripts find them with findChild().
class QueryPanel : public QWidget {
  Q_OBJECT

 public:
  explicit QueryPanel(QWidget* parent = nullptr);

  /// Puts `goal` in the box and asks it, as if typed and entered.
  void ask(const QString& goal);
  /// The goal as typed, trimmed.
  QString goal() const;
  /// The answers last shown, each "0.910  under(block-1,cup-2)".
  QStringList answers() const;
  /// The error last shown (a goal that does not parse, no reasoner), empty if none.
  QString error() const;

 public slots:
  /// Shows `answers` or `error` for `goal`; ignored when the box now holds another goal.
  void showAnswers(const QString& goal, const QStringList& answers, const QString& error);

 signals:
  /// The user pressed Enter on `goal` (empty: stop asking).
  void goalEntered(QString goal);

 private:
  QLineEdit* box_;
  QListWidget* answers_;
  QLabel* error_;
};

}  // namespace anchorlab::ui
