// The main window's behaviour as snapshots arrive and the user navigates: the history, the
// views, play, step and freeze (construction is in main_window.cpp, sources, files and
// settings in main_window_io.cpp).

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QItemSelectionModel>
#include <QLabel>
#include <QSignalBlocker>
#include <QSortFilterProxyModel>
#include <QStatusBar>
#include <QStyle>
#include <QTableView>
#include <QTimer>

#include <anchorlab/ui/anchor_table_model.hpp>
#include <anchorlab/ui/anchor_trails.hpp>
#include <anchorlab/ui/annotation_panel.hpp>
#include <anchorlab/ui/camera_view.hpp>
#include <anchorlab/ui/elided_label.hpp>
#include <anchorlab/ui/event_log_model.hpp>
#include <anchorlab/ui/main_window.hpp>
#include <anchorlab/ui/map_view.hpp>
#include <anchorlab/ui/replay_controller.hpp>
#include <anchorlab/ui/scene_builder.hpp>
#include <anchorlab/ui/scene_view.hpp>
#include <anchorlab/ui/timeline_widget.hpp>

namespace anchorlab::ui {

void MainWindow::onSnapshot(const SnapshotPtr& snapshot) {
  if (!snapshot) {
    return;
  }
  // Events and history of every frame; the views only for the newest, on the render timer.
  history_.add(snapshot);
  thumbnails_.add(snapshot);
  event_model_->appendEvents(snapshot->events);
  timeline_->addEvents(snapshot->events);
  timeline_->setHeadFrame(snapshot->frame);
  timeline_->setAvailableFrames(history_.firstFrame(), history_.lastFrame());
  pace_.frameArrived(wall_clock_.elapsed());
  if (stats_) {
    stats_->add(*snapshot, {{"history_snapshots", static_cast<double>(history_.size())},
                            {"history_view_mb", static_cast<double>(history_.viewBytes()) / (1 << 20)},
                            {"history_mb", static_cast<double>(history_.bytes()) / (1 << 20)}});
  }
  if (isFrozen() && (!latest_ || latest_->frame != snapshot->frame)) {
    // A frame still in flight when the freeze came in: annotation moves to it.
    camera_view_->setSelectedPercept({});
    annotation_frame_.reset();
  }
  latest_ = snapshot;
  rendered_latest_ = false;
  if (seek_target_ && snapshot->frame >= *seek_target_) {
    // Arrived: pause here, back at the speed chosen.
    seek_target_.reset();
    controller_->pause();
    controller_->setSpeed(speed_box_->currentData().toDouble());
    statusBar()->showMessage(tr("Sought to frame %1").arg(snapshot->frame + 1));
  }
  if (!render_timer_.isActive()) {
    render_timer_.start();
  }
}

void MainWindow::writeStatsTo(const QString& path) {
  stats_ = std::make_unique<pipeline::RunStatsLog>(path.toStdString(), 60.0);
}

void MainWindow::render() {
  if (follow_log_) {
    event_view_->scrollToBottom();
  }
  if (!latest_ || rendered_latest_) {
    return;
  }
  rendered_latest_ = true;
  if (following_) {
    showInViews(latest_);
  }
  if (!screenshot_path_.isEmpty() && (latest_->time_s >= screenshot_after_s_ || finished_)) {
    // After this render has painted: a zero timer runs once the event loop has drawn it.
    QTimer::singleShot(0, this, &MainWindow::takeScheduledScreenshot);
  }
}

void MainWindow::showInViews(const SnapshotPtr& snapshot) {
  shown_ = snapshot;
  if (!snapshot) {
    return;
  }
  const pipeline::Snapshot& s = *snapshot;
  // Trails of the frames up to the shown one, so stepping back shows where anchors were then.
  AnchorTrails trails;
  const std::size_t first =
      s.frame >= AnchorTrails::kDefaultLength ? s.frame - AnchorTrails::kDefaultLength + 1 : 0;
  for (std::size_t frame = first; frame < s.frame; ++frame) {
    if (const SnapshotPtr earlier = history_.find(frame)) {
      trails.add(*earlier);
    }
  }
  trails.add(s);

  anchor_model_->setSnapshot(s);
  anchor_view_->resizeColumnsToContents();
  camera_view_->setShowDepth(depth_action_->isChecked());
  camera_view_->showSnapshot(snapshot);
  map_view_->setShowParticles(particles_action_->isChecked());
  map_view_->setShowTrails(trails_action_->isChecked());
  map_view_->showSnapshot(snapshot, trails);
  SceneBuilder::Options options;
  options.show_cloud = cloud_action_->isChecked();
  options.show_particles = particles_action_->isChecked();
  options.show_trails = trails_action_->isChecked();
  scene_view_->setOptions(options);
  scene_view_->showSnapshot(snapshot, trails);
  timeline_->setCurrentFrame(s.frame);
  if (isFrozen()) {
    onFrozenFrameShown();
  }

  matcher_label_->setFullText(tr("Matcher: %1").arg(QString::fromStdString(s.matcher)));
  const std::size_t total = s.frame_total > 0 ? s.frame_total : controller_->frameCount();
  // A live input has no total.
  frame_label_->setText(total > 0 ? tr("Frame %1 / %2").arg(s.frame + 1).arg(total)
                                  : tr("Frame %1").arg(s.frame + 1));
  time_label_->setText(tr("t = %1 s").arg(s.time_s, 0, 'f', 3));
  QString pace = PipelineStatus::stageTimesText(s);
  if (following_ && pace_.framesPerSecond() > 0.0) {
    pace += tr(" · %1 fps").arg(pace_.framesPerSecond(), 0, 'f', 1);
  } else if (!following_) {
    pace += tr(" · history");
  }
  pace_label_->setText(pace);
  live_action_->setEnabled(!following_);
  // At the end of the input, stepping forward only makes sense through the history.
  // Nor live (monitor mode), where the camera sets the pace.
  step_action_->setEnabled(!((finished_ || controller_->isRemote()) && following_) &&
                           error_text_.isEmpty());
}

void MainWindow::showFrame(std::size_t frame) {
  if (history_.empty()) {
    return;
  }
  controller_->pause();
  following_ = false;
  SnapshotPtr snapshot = history_.atOrBefore(frame);
  if (!snapshot) {
    snapshot = history_.find(history_.firstFrame());
  }
  showInViews(snapshot);
  statusBar()->showMessage(
      tr("Showing frame %1 from the history (End or Play returns to the newest)")
          .arg(snapshot->frame + 1));
}

void MainWindow::seekAhead(std::size_t frame) {
  if (controller_->isRemote() || frame >= controller_->frameCount()) {
    return;
  }
  seek_target_ = frame;
  showLive();
  statusBar()->showMessage(tr("Seeking to frame %1…").arg(frame + 1));
  controller_->setSpeed(0.0);
  controller_->play();
}

void MainWindow::stepBack() {
  if (!shown_ || shown_->frame <= history_.firstFrame()) {
    return;
  }
  showFrame(shown_->frame - 1);
}

void MainWindow::showLive() {
  following_ = true;
  statusBar()->clearMessage();
  showInViews(latest_);
}

void MainWindow::onStep() {
  if (!following_ && shown_ && latest_ && shown_->frame < latest_->frame) {
    // Forward through the history first; at its newest frame, the views follow the run again.
    const SnapshotPtr next = history_.find(shown_->frame + 1);
    if (next && next->frame < latest_->frame) {
      showFrame(next->frame);
      return;
    }
    showLive();
    return;
  }
  following_ = true;
  controller_->step();
}

void MainWindow::selectAnchor(const QString& anchor_id) {
  selected_anchor_ = anchor_id;
  camera_view_->setHighlightedAnchor(anchor_id);
  map_view_->setHighlightedAnchor(anchor_id);
  scene_view_->setHighlightedAnchor(anchor_id);
  for (int row = 0; row < anchor_model_->rowCount(); ++row) {
    if (QString::fromStdString(anchor_model_->anchorAt(row).id) == anchor_id) {
      const QModelIndex index = anchor_proxy_->mapFromSource(anchor_model_->index(row, 0));
      const QSignalBlocker blocker(anchor_view_->selectionModel());
      anchor_view_->selectionModel()->setCurrentIndex(
          index, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
      anchor_view_->scrollTo(index);
      return;
    }
  }
  anchor_view_->clearSelection();
}

void MainWindow::onPlayingChanged(bool playing) {
  const QSignalBlocker blocker(play_action_);
  play_action_->setChecked(playing);
  play_action_->setText(playing ? tr("Pause") : tr("Play"));
  play_action_->setIcon(
      style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
}

void MainWindow::togglePlay() {
  // The check mark follows the controller's report (onPlayingChanged), not the click.
  const bool playing = controller_->isPlaying();
  {
    const QSignalBlocker blocker(play_action_);
    play_action_->setChecked(playing);
  }
  if (playing) {
    controller_->pause();
    return;
  }
  if (freeze_action_->isChecked()) {
    freeze_action_->setChecked(false);
    toggleFreeze();  // unfreezes and plays
    return;
  }
  showLive();
  controller_->play();
}

void MainWindow::toggleFreeze() {
  if (freeze_action_->isChecked()) {
    controller_->pause();
    // Annotation works on the newest frame, the one the system just decided.
    showLive();
    statusBar()->showMessage(tr("Frozen (Esc resumes)"));
    annotation_frame_.reset();
    onFrozenFrameShown();
    findChild<QDockWidget*>(QStringLiteral("annotation_dock"))->raise();
  } else {
    statusBar()->clearMessage();
    camera_view_->setSelectedPercept({});
    annotation_panel_->setFrozen(false, 0);
    annotation_frame_.reset();
    showLive();
    controller_->play();
  }
}

void MainWindow::resetViews() {
  map_view_->resetView();
  scene_view_->resetView();
}

void MainWindow::onFinished() {
  finished_ = true;
  play_action_->setEnabled(false);
  step_action_->setEnabled(!following_);
  statusBar()->showMessage(tr("End of the sequence (Ctrl+R restarts)"));
  if (!screenshot_path_.isEmpty()) {
    rendered_latest_ = false;
    render();
  }
}

void MainWindow::showError(const QString& message) {
  error_text_ = message;
  error_label_->setText(message);
  error_label_->show();
}

void MainWindow::onFailed(const QString& message) {
  // Never a modal dialog: the failure stays visible without blocking anything (or any test).
  play_action_->setEnabled(false);
  step_action_->setEnabled(false);
  statusBar()->showMessage(tr("Replay failed: %1").arg(message));
  showError(tr("Replay failed: %1 (Restart with Ctrl+R)").arg(message));
  error_text_ = message;
}

void MainWindow::clearViews() {
  // The controller drops the old run's pending snapshots, so the views can start empty now.
  render_timer_.stop();
  latest_.reset();
  shown_.reset();
  following_ = true;
  finished_ = false;
  rendered_latest_ = true;
  history_.clear();
  thumbnails_.clear();
  pace_.clear();
  anchor_model_->clear();
  event_model_->clear();
  timeline_->clear();
  timeline_->setFrameCount(controller_->frameCount());
  camera_view_->showSnapshot(nullptr);
  map_view_->showSnapshot(nullptr, AnchorTrails());
  scene_view_->showSnapshot(nullptr, AnchorTrails());
  error_text_.clear();
  error_label_->hide();
  statusBar()->clearMessage();
  play_action_->setEnabled(true);
  step_action_->setEnabled(true);
  frame_label_->setText(tr("Frame 0 / %1").arg(controller_->frameCount()));
  time_label_->setText(tr("t = %1 s").arg(0.0, 0, 'f', 3));
  pace_label_->clear();
}

void MainWindow::onRestart() {
  controller_->restart();
  clearViews();
}

}  // namespace anchorlab::ui
