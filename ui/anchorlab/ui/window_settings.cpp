#include <QSettings>

#include <anchorlab/ui/window_settings.hpp>

namespace anchorlab::ui {
namespace {

// Bumped when the dock layout changes incompatibly: an old saved state is then ignored.
constexpr int kDockStateVersion = 2;

}  // namespace

WindowSettings WindowSettings::load() {
  const QSettings settings;
  WindowSettings loaded;
  loaded.geometry = settings.value(QStringLiteral("window/geometry")).toByteArray();
  if (settings.value(QStringLiteral("window/dock_state_version")).toInt() == kDockStateVersion) {
    loaded.dock_state = settings.value(QStringLiteral("window/dock_state")).toByteArray();
  }
  loaded.last_source = settings.value(QStringLiteral("source/last")).toString();
  loaded.show_depth = settings.value(QStringLiteral("view/depth"), loaded.show_depth).toBool();
  loaded.show_particles =
      settings.value(QStringLiteral("view/particles"), loaded.show_particles).toBool();
  loaded.show_trails = settings.value(QStringLiteral("view/trails"), loaded.show_trails).toBool();
  loaded.show_cloud = settings.value(QStringLiteral("view/cloud"), loaded.show_cloud).toBool();
  return loaded;
}

void WindowSettings::save() const {
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), geometry);
  settings.setValue(QStringLiteral("window/dock_state"), dock_state);
  settings.setValue(QStringLiteral("window/dock_state_version"), kDockStateVersion);
  settings.setValue(QStringLiteral("source/last"), last_source);
  settings.setValue(QStringLiteral("view/depth"), show_depth);
  settings.setValue(QStringLiteral("view/particles"), show_particles);
  settings.setValue(QStringLiteral("view/trails"), show_trails);
  settings.setValue(QStringLiteral("view/cloud"), show_cloud);
}

void WindowSettings::saveLastSource(const QString& source) {
  QSettings settings;
  settings.setValue(QStringLiteral("source/last"), source);
}

}  // namespace anchorlab::ui
