// The main window's files and sources: File ▸ Open and the source it plays, screenshots, the
// anchors export and the settings kept between sessions (construction is in main_window.cpp,
// playback in main_window_playback.cpp, annotation in main_window_annotation.cpp).

#include <exception>
#include <fstream>

#include <QCloseEvent>
#include <QFileDialog>
#include <QLabel>
#include <QMenu>
#include <QStatusBar>
#include <QTimer>

#include <anchorlab/pipeline/anchor_json.hpp>
#include <anchorlab/ui/main_window.hpp>
#include <anchorlab/ui/replay_controller.hpp>
#include <anchorlab/ui/scene_view.hpp>
#include <anchorlab/ui/window_settings.hpp>

namespace anchorlab::ui {

void MainWindow::setSourceFactory(SourceFactory factory, const QStringList& scenario_names) {
  source_factory_ = std::move(factory);
  open_menu_->clear();
  open_menu_->setEnabled(static_cast<bool>(source_factory_) && !controller_->isRemote());
  SourceRequest last;
  if (lastSource(last)) {
    open_menu_->addAction(tr("Reopen %1").arg(last.value), this,
                          [this, last] { openSource(last); });
    open_menu_->addSeparator();
  }
  for (const QString& name : scenario_names) {
    open_menu_->addAction(tr("Scenario %1").arg(name), this, [this, name] {
      openSource({SourceRequest::Kind::kScenario, name});
    });
  }
  open_menu_->addSeparator();
  const auto pick = [this](SourceRequest::Kind kind, const QString& title, const QString& filter) {
    const QString path = kind == SourceRequest::Kind::kSequence
                             ? QFileDialog::getExistingDirectory(this, title)
                             : QFileDialog::getOpenFileName(this, title, QString(), filter);
    if (!path.isEmpty()) {
      openSource({kind, path});
    }
  };
  open_menu_->addAction(tr("Scenario file…"), this, [pick, this] {
    pick(SourceRequest::Kind::kScenarioFile, tr("Open a scenario"), tr("Scenarios (*.json)"));
  });
  open_menu_->addAction(tr("Recorded sequence…"), this, [pick, this] {
    pick(SourceRequest::Kind::kSequence, tr("Open a recorded sequence directory"), {});
  });
  open_menu_->addAction(tr("Rosbag (kinect2_bridge)…"), this, [pick, this] {
    pick(SourceRequest::Kind::kBag, tr("Open a rosbag"), tr("Rosbags (*.bag)"));
  });
  open_menu_->addAction(tr("Percept file…"), this, [pick, this] {
    pick(SourceRequest::Kind::kPercepts, tr("Open a percept file"),
         tr("Percepts (*.jsonl *.json)"));
  });
}

bool MainWindow::openSource(const SourceRequest& request) {
  if (!source_factory_) {
    return false;
  }
  std::unique_ptr<pipeline::PerceptSource> source;
  try {
    source = source_factory_(request);
  } catch (const std::exception& e) {
    // The current source goes on; the reason stays visible without a dialog.
    showError(tr("Could not open %1: %2").arg(request.value, QString::fromUtf8(e.what())));
    return false;
  }
  controller_->setSource(std::move(source));
  clearViews();
  setWindowTitle(tr("anchorlab — %1").arg(QString::fromStdString(controller_->sourceName())));
  WindowSettings::saveLastSource(request.toString());
  return true;
}

bool MainWindow::lastSource(SourceRequest& request) {
  return SourceRequest::fromString(WindowSettings::load().last_source, request);
}

void MainWindow::scheduleScreenshot(const QString& path, double after_s) {
  screenshot_path_ = path;
  screenshot_after_s_ = after_s;
}

void MainWindow::takeScheduledScreenshot() {
  if (screenshot_path_.isEmpty()) {
    return;
  }
  const QString path = screenshot_path_;
  screenshot_path_.clear();
  controller_->pause();
  const bool ok = grab().save(path, "PNG");
  emit screenshotTaken(path, ok);
}

void MainWindow::saveViewImage(QWidget* view, const QString& what) {
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Save the %1 as").arg(what),
                                   QStringLiteral("anchorlab.png"), tr("PNG images (*.png)"));
  if (path.isEmpty()) {
    return;
  }
  const QImage image = view == scene_view_ ? scene_view_->grabImage() : view->grab().toImage();
  if (!image.save(path, "PNG")) {
    showError(tr("Could not write %1").arg(path));
  } else {
    statusBar()->showMessage(tr("Saved %1").arg(path), 5000);
  }
}

bool MainWindow::exportAnchors(const QString& path) {
  if (!shown_) {
    showError(tr("Nothing to export yet: no frame has been processed"));
    return false;
  }
  const std::string text = pipeline::snapshotAnchorsJson(*shown_).dump(2) + "\n";
  std::ofstream out(path.toStdString(), std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) {
    showError(tr("Could not write %1").arg(path));
    return false;
  }
  statusBar()->showMessage(tr("Exported %1 anchors to %2").arg(shown_->anchors.size()).arg(path),
                           5000);
  return true;
}

void MainWindow::chooseExportFile() {
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Export the anchors as"), QStringLiteral("anchors.json"), tr("JSON (*.json)"));
  if (!path.isEmpty()) {
    exportAnchors(path);
  }
}

void MainWindow::restoreSettings() {
  const WindowSettings settings = WindowSettings::load();
  if (!settings.geometry.isEmpty()) {
    restoreGeometry(settings.geometry);
  }
  if (!settings.dock_state.isEmpty()) {
    restoreState(settings.dock_state);
  }
  depth_action_->setChecked(settings.show_depth);
  particles_action_->setChecked(settings.show_particles);
  trails_action_->setChecked(settings.show_trails);
  cloud_action_->setChecked(settings.show_cloud);
}

void MainWindow::saveSettings() const {
  WindowSettings settings = WindowSettings::load();
  settings.geometry = saveGeometry();
  settings.dock_state = saveState();
  settings.show_depth = depth_action_->isChecked();
  settings.show_particles = particles_action_->isChecked();
  settings.show_trails = trails_action_->isChecked();
  settings.show_cloud = cloud_action_->isChecked();
  settings.save();
}

void MainWindow::closeEvent(QCloseEvent* event) {
  saveSettings();
  QMainWindow::closeEvent(event);
}

}  // namespace anchorlab::ui
