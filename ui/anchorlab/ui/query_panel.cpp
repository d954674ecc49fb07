#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QVBoxLayout>

#include <anchorlab/ui/query_panel.hpp>

namespace anchorlab::ui {

QueryPanel::QueryPanel(QWidget* parent)
    : QWidget(parent), box_(new QLineEdit), answers_(new QListWidget), error_(new QLabel) {
  box_->setObjectName(QStringLiteral("query_box"));
  box_->setPlaceholderText(tr("Ask the reasoner, e.g. under(block-1, C), then Enter"));
  box_->setClearButtonEnabled(true);
  answers_->setObjectName(QStringLiteral("query_answers"));
  error_->setStyleSheet(QStringLiteral("color: #b00020;"));
  error_->setWordWrap(true);
  error_->hide();
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(box_);
  layout->addWidget(answers_, 1);
  layout->addWidget(error_);
  connect(box_, &QLineEdit::returnPressed, this, [this] { emit goalEntered(goal()); });
}

void QueryPanel::ask(const QString& goal) {
  box_->setText(goal);
  emit goalEntered(this->goal());
}

QString QueryPanel::goal() const {
  return box_->text().trimmed();
}

void QueryPanel::showAnswers(const QString& goal, const QStringList& answers,
                             const QString& error) {
  if (goal != this->goal()) {
    return;  // an answer to a goal the user has since changed
  }
  answers_->clear();
  answers_->addItems(answers);
  if (answers.isEmpty() && error.isEmpty()) {
    answers_->addItem(tr("(no answer: probability 0)"));
  }
  error_->setText(error);
  error_->setVisible(!error.isEmpty());
}

QStringList QueryPanel::answers() const {
  QStringList result;
  for (int i = 0; i < answers_->count(); ++i) {
    result << answers_->item(i)->text();
  }
  return result;
}

QString QueryPanel::error() const {
  return error_->text();
}

}  // namespace anchorlab::ui
