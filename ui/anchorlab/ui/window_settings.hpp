#pragma once

#include <QByteArray>
#include <QString>

namespace anchorlab::ui {

/// What the window keeps between sessions (QSettings, organisation and application name of
/// the QCoreApplication): the dock layout and geometry, the last source opened from the menu,
/// and the view options.
struct WindowSettings {
  QByteArray geometry;
  QByteArray dock_state;
  /// SourceRequest::toString() of the last source opened, empty if none.
  QString last_source;
  bool show_depth = false;
  bool show_particles = true;
  bool show_trails = true;
  bool show_cloud = true;

  /// Reads the saved settings; defaults where none are saved.
  static WindowSettings load();
  /// Writes every field.
  void save() const;
  /// Writes only `last_source` (opening a source must not wait for the window to close).
  static void saveLastSource(const QString& source);
};

}  // namespace anchorlab::ui
