#pragma once

#include <QStringList>
#include <QWidget>

class QLabel;
class QListWidget;
class QPushButton;

namespace anchorlab::ui {

/// The label stores a training run reads: a list with Add… and Remove, and a line that explains
/// why the last store could not be added. A store is checked when added (it must exist, be
/// non-empty and open as a label store of this build's schema) and is never written to.
class LabelStoreList : public QWidget {
  Q_OBJECT

 public:
  explicit LabelStoreList(QWidget* parent = nullptr);

  /// Adds the store at `path`, opened only to check it and count its pairs (nothing is created
  /// or changed). False, with the one-line reason shown and in errorText(), when it does not
  /// open; a path already listed is not added twice (true).
  bool addStore(const QString& path);
  /// The listed stores' paths, in list order.
  QStringList paths() const;
  /// Why the last stores added did not open (one line each), or empty when they all did.
  QString errorText() const;

 signals:
  /// The list gained or lost a store.
  void changed();

 private:
  /// Adds one store; the reason it did not open, or empty.
  QString tryAdd(const QString& path);
  void chooseStores();
  void removeSelected();
  void showError(const QString& message);

  QListWidget* list_;
  QPushButton* remove_button_;
  QLabel* error_label_;
};

}  // namespace anchorlab::ui
