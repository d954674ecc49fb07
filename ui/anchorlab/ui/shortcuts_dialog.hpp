#pragma once

#include <QDialog>
#include <QList>

class QAction;

namespace anchorlab::ui {

/// Help ▸ Shortcuts: every action that has a shortcut, with its keys and what it does, built
/// from the actions themselves so the list cannot drift from what the keys do.
class ShortcutsDialog : public QDialog {
  Q_OBJECT

 public:
  /// Lists the actions of `actions` that have shortcuts; each row: keys, name, tool tip.
  explicit ShortcutsDialog(const QList<QAction*>& actions, QWidget* parent = nullptr);

  /// The rows shown, each "Keys\tName" (for tests).
  QStringList rows() const { return rows_; }

 private:
  QStringList rows_;
};

}  // namespace anchorlab::ui
