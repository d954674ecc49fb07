// The monitoring window over the shipped shell game (simulator, true masks, the shipped matcher
// and the DDC reasoner): what the views and the anchor table show against the core's snapshot,
// the history, selection, export, settings, shortcuts and the event loop's latency.

#include <algorithm>
#include <cmath>
#include <ctime>
#include <fstream>
#include <memory>
#include <vector>

#include <QAction>
#include <QDockWidget>
#include <QEventLoop>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <anchorlab/pipeline/ddc_reasoner.hpp>
#include <anchorlab/pipeline/matcher_choice.hpp>
#include <anchorlab/pipeline/scenario_source.hpp>
#include <anchorlab/sim/builtin_scenarios.hpp>
#include <anchorlab/ui/anchor_table_model.hpp>
#include <anchorlab/ui/camera_view.hpp>
#include <anchorlab/ui/event_log_model.hpp>
#include <anchorlab/ui/main_window.hpp>
#include <anchorlab/ui/map_view.hpp>
#include <anchorlab/ui/replay_controller.hpp>
#include <anchorlab/ui/scene_view.hpp>
#include <anchorlab/ui/shortcuts_dialog.hpp>
#include <anchorlab/ui/timeline_widget.hpp>

#include "replay_test_support.hpp"
#include "shell_game_support.hpp"

namespace anchorlab::ui {
namespace {

using test::kTimeoutMs;

std::shared_ptr<pipeline::Reasoner> smallReasoner() {
  pipeline::DdcReasoner::Params params;
  params.filter.particles = 60;
  params.filter.seed = 7;
  return std::make_shared<pipeline::DdcReasoner>(params);
}

/// The window on the shell game with the shipped matcher and a reasoner, at `speed`.
struct ShellGameWindow {
  explicit ShellGameWindow(double speed = 0.0)
      : controller(test::shellGameSource(), {}, pipeline::chooseMatcher("default", {}), speed),
        window(&controller) {
    controller.setReasonerFactory(smallReasoner);
    window.show();
  }

  QAction* action(const char* name) { return window.findChild<QAction*>(QString(name)); }

  /// Plays until the window shows a frame at or after `time_s`, then pauses.
  void playUntil(double time_s) {
    controller.play();
    ASSERT_TRUE(QTest::qWaitFor(
        [&] { return window.shownSnapshot() && window.shownSnapshot()->time_s >= time_s; },
        kTimeoutMs * 6));
    controller.pause();
    ASSERT_TRUE(QTest::qWaitFor([&] { return !controller.isPlaying(); }, kTimeoutMs));
    // Snapshots still queued when the pause arrived: let them in and render.
    QTest::qWait(3 * MainWindow::kRenderIntervalMs);
  }

  const pipeline::AnchorSummary* tracked() const {
    for (const pipeline::AnchorSummary& anchor : window.shownSnapshot()->anchors) {
      if (anchor.state == anchoring::AnchorState::kTracked) {
        return &anchor;
      }
    }
    return nullptr;
  }

  ReplayController controller;
  MainWindow window;
};

QString cell(const AnchorTableModel& model, int row, int column) {
  return model.data(model.index(row, column)).toString();
}

TEST(MonitoringWindow, TheAnchorTableShowsTheSnapshotWithTheHiddenBlockTracked) {
  ShellGameWindow f;
  f.playUntil(4.0);  // the block is under cup-b and the shuffle has begun
  const SnapshotPtr shown = f.window.shownSnapshot();
  ASSERT_NE(shown, nullptr);
  ASSERT_NE(shown->view, nullptr) << "the window's source makes frame views";
  const AnchorTableModel& model = *f.window.anchorTableModel();
  ASSERT_EQ(model.rowCount(), static_cast<int>(shown->anchors.size()));
  for (int row = 0; row < model.rowCount(); ++row) {
    const pipeline::AnchorSummary& anchor = shown->anchors[static_cast<std::size_t>(row)];
    EXPECT_EQ(cell(model, row, AnchorTableModel::kId), QString::fromStdString(anchor.id));
    EXPECT_EQ(cell(model, row, AnchorTableModel::kState),
              QString::fromLatin1(anchoring::anchorStateName(anchor.state)));
  }
  const pipeline::AnchorSummary* block = f.tracked();
  ASSERT_NE(block, nullptr) << "the block under the cup is tracked";
  EXPECT_EQ(block->class_label, "block");
  const int row = static_cast<int>(block - shown->anchors.data());
  EXPECT_EQ(cell(model, row, AnchorTableModel::kParticles),
            QString::number(block->belief->particle_count));
  EXPECT_TRUE(cell(model, row, AnchorTableModel::kRelation)
                  .contains(QStringLiteral("%1 under cup-").arg(block->id.c_str())))
      << cell(model, row, AnchorTableModel::kRelation).toStdString();
  // The map shows the same belief as text.
  const QStringList relations = f.window.mapView()->relationTexts();
  EXPECT_TRUE(std::any_of(relations.begin(), relations.end(), [](const QString& text) {
    return text.contains(QStringLiteral(" under cup-"));
  })) << relations.join(" | ").toStdString();
  // The status bar shows every stage's time.
  for (const char* stage : {"render", "oracle", "anchoring", "reasoning"}) {
    EXPECT_TRUE(f.window.paceLabelText().contains(QLatin1String(stage)))
        << f.window.paceLabelText().toStdString();
  }
}

TEST(MonitoringWindow, AnEventJumpsBackToItsFrameAndLiveReturns) {
  ShellGameWindow f;
  f.playUntil(3.0);
  const std::size_t head = f.window.latestSnapshot()->frame;
  const EventLogModel& log = *f.window.eventLogModel();
  ASSERT_GT(log.rowCount(), 0);
  const anchoring::AnchoringEvent first = log.eventAt(0);
  ASSERT_LT(first.frame, head);

  f.window.showFrame(first.frame);
  EXPECT_FALSE(f.window.followsLive());
  EXPECT_EQ(f.window.shownSnapshot()->frame, first.frame);
  EXPECT_EQ(f.window.frameLabelText().section(' ', 1, 1), QString::number(first.frame + 1));
  EXPECT_FALSE(f.controller.isPlaying());

  f.action("step_action")->trigger();  // forward through the history, not the source
  EXPECT_EQ(f.window.shownSnapshot()->frame, first.frame + 1);
  EXPECT_EQ(f.window.latestSnapshot()->frame, head);
  f.action("step_back_action")->trigger();
  f.action("step_back_action")->trigger();
  EXPECT_EQ(f.window.shownSnapshot()->frame, first.frame == 0 ? 0 : first.frame - 1);

  // The timeline asks for frames the same way.
  emit f.window.timeline()->frameRequested(head - 5);
  EXPECT_EQ(f.window.shownSnapshot()->frame, head - 5);

  f.action("live_action")->trigger();
  EXPECT_TRUE(f.window.followsLive());
  EXPECT_EQ(f.window.shownSnapshot(), f.window.latestSnapshot());
}

TEST(MonitoringWindow, SelectingAnAnchorHighlightsItInEveryView) {
  ShellGameWindow f;
  f.playUntil(1.0);
  const pipeline::AnchorSummary& anchor = f.window.shownSnapshot()->anchors.front();
  const QString id = QString::fromStdString(anchor.id);
  f.window.selectAnchor(id);
  EXPECT_EQ(f.window.selectedAnchor(), id);
  // A click on the anchor in the map selects it too (and its table row).
  f.window.selectAnchor(QString());
  const Eigen::Vector2d xy = anchor.position_m.head<2>();
  const QPoint at = f.window.mapView()->worldToWidget(xy).toPoint();
  ASSERT_EQ(f.window.mapView()->anchorAt(at), id);
  QTest::mouseClick(f.window.mapView(), Qt::LeftButton, Qt::NoModifier, at);
  EXPECT_EQ(f.window.selectedAnchor(), id);
}

TEST(MonitoringWindow, ExportWritesTheShownAnchorsAsJson) {
  ShellGameWindow f;
  f.playUntil(4.0);
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("anchors.json"));
  ASSERT_TRUE(f.window.exportAnchors(path));
  std::ifstream in(path.toStdString());
  const nlohmann::json exported = nlohmann::json::parse(in);
  const SnapshotPtr shown = f.window.shownSnapshot();
  EXPECT_EQ(exported["frame"], shown->frame);
  ASSERT_EQ(exported["anchors"].size(), shown->anchors.size());
  bool tracked_with_belief = false;
  for (const nlohmann::json& anchor : exported["anchors"]) {
    tracked_with_belief |= anchor["state"] == "tracked" && anchor["belief"].is_object();
  }
  EXPECT_TRUE(tracked_with_belief);
  EXPECT_FALSE(f.window.exportAnchors(dir.filePath(QStringLiteral("no/such/dir/a.json"))));
  EXPECT_TRUE(f.window.errorText().contains(QStringLiteral("Could not write")));
}

TEST(MonitoringWindow, ASourceThatDoesNotOpenKeepsTheCurrentOne) {
  ShellGameWindow f;
  int made = 0;
  f.window.setSourceFactory(
      [&made](const SourceRequest& request) -> std::unique_ptr<pipeline::PerceptSource> {
        if (request.value == "broken.json") {
          throw std::runtime_error("broken.json: line 3: objects: expected an array");
        }
        ++made;
        return test::shellGameSource();
      },
      {QStringLiteral("shell-game")});
  EXPECT_FALSE(f.window.openSource({SourceRequest::Kind::kScenarioFile, "broken.json"}));
  EXPECT_TRUE(f.window.errorText().contains(QStringLiteral("broken.json: line 3")));
  EXPECT_EQ(made, 0);

  ASSERT_TRUE(f.window.openSource({SourceRequest::Kind::kScenario, "shell-game"}));
  EXPECT_EQ(made, 1);
  EXPECT_TRUE(f.window.errorText().isEmpty());
  SourceRequest last;
  ASSERT_TRUE(MainWindow::lastSource(last));
  EXPECT_EQ(last.toString(), QStringLiteral("scenario:shell-game"));
  f.playUntil(0.5);
  EXPECT_EQ(f.window.history().firstFrame(), 0u);
}

TEST(MonitoringWindow, ViewOptionsAndLayoutPersist) {
  {
    ShellGameWindow f;
    f.action("depth_action")->setChecked(true);
    f.action("trails_action")->setChecked(false);
    f.window.findChild<QDockWidget*>(QStringLiteral("query_dock"))->hide();
    f.window.saveSettings();
  }
  ShellGameWindow g;
  EXPECT_FALSE(g.action("depth_action")->isChecked());
  g.window.restoreSettings();
  EXPECT_TRUE(g.action("depth_action")->isChecked());
  EXPECT_FALSE(g.action("trails_action")->isChecked());
  EXPECT_FALSE(g.window.findChild<QDockWidget*>(QStringLiteral("query_dock"))->isVisible());
  g.playUntil(0.2);
  EXPECT_TRUE(g.window.cameraView()->showDepth());
  // Back to the defaults for the other tests.
  g.action("depth_action")->setChecked(false);
  g.action("trails_action")->setChecked(true);
  g.window.findChild<QDockWidget*>(QStringLiteral("query_dock"))->show();
  g.window.saveSettings();
}

TEST(MonitoringWindow, HelpListsTheShortcuts) {
  ShellGameWindow f;
  const ShortcutsDialog dialog(f.window.findChildren<QAction*>());
  const QString rows = dialog.rows().join('\n');
  for (const char* expected : {"Space\tPlay", "Right, .\tStep", "Left, ,\tStep back",
                               "Home, R\tReset views", "F\tFreeze", "Ctrl+E\tExport anchors…"}) {
    EXPECT_TRUE(rows.contains(QString::fromUtf8(expected))) << expected << "\n"
                                                            << rows.toStdString();
  }
  f.action("freeze_action")->trigger();
  EXPECT_TRUE(QTest::qWaitFor([&] { return !f.controller.isPlaying(); }, kTimeoutMs));
}

TEST(MonitoringWindow, OffscreenThe3dViewIsAnExplainedStandIn) {
  ShellGameWindow f;
  f.playUntil(0.5);
  ASSERT_FALSE(f.window.sceneView()->hasOpenGl());
  const auto* stand_in = f.window.sceneView()->findChild<QLabel*>(QStringLiteral("scene_standin"));
  ASSERT_NE(stand_in, nullptr);
  EXPECT_TRUE(stand_in->isVisible());
  EXPECT_TRUE(stand_in->text().contains(QStringLiteral("OpenGL")));
}

TEST(MonitoringWindow, AScheduledScreenshotSavesTheWholeWindow) {
  ShellGameWindow f;
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("window.png"));
  QSignalSpy taken(&f.window, &MainWindow::screenshotTaken);
  f.window.scheduleScreenshot(path, 2.0);
  f.controller.play();
  ASSERT_TRUE(taken.wait(kTimeoutMs * 6));
  EXPECT_TRUE(taken.at(0).at(1).toBool());
  const QImage image(path);
  EXPECT_EQ(image.size(), f.window.size());
  EXPECT_GE(f.window.shownSnapshot()->time_s, 2.0);
  if (const QString grab = qEnvironmentVariable("ANCHORLAB_UI_GRAB"); !grab.isEmpty()) {
    image.save(grab);
  }
}

// CPU time the calling thread has used, in ms.
double guiThreadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

// DESIGN.md §2: the GUI renders the newest snapshot and never waits on the worker. A 5 ms timer
// measures how long the GUI thread works between its ticks while the shell game plays as fast as
// it can.
TEST(MonitoringWindow, TheEventLoopStaysResponsiveAtFullSpeed) {
  ShellGameWindow f(0.0);
  // What blocks the loop is work done on the GUI thread, so the probe measures that thread's own
  // CPU time between two ticks of a 5 ms timer. Wall-clock lateness would also count the time
  // other processes take the core, and fails on a loaded machine for no fault of the window.
  std::vector<double> busy_ms;
  QTimer probe;
  probe.setTimerType(Qt::PreciseTimer);
  probe.setInterval(5);
  double last = -1.0;
  QObject::connect(&probe, &QTimer::timeout, [&] {
    const double now = guiThreadCpuMs();
    if (last >= 0.0) {
      busy_ms.push_back(now - last);
    }
    last = now;
  });
  // A real event loop, as the application runs (QTest's waits sleep between their polls).
  QEventLoop loop;
  QObject::connect(&f.controller, &ReplayController::snapshotReady, &loop,
                   [&loop](const SnapshotPtr& s) {
                     if (s->time_s >= 8.0) {
                       loop.quit();
                     }
                   });
  QTimer::singleShot(kTimeoutMs * 6, &loop, &QEventLoop::quit);
  probe.start();
  f.controller.play();
  loop.exec();
  probe.stop();
  f.controller.pause();
  ASSERT_GT(f.window.latestSnapshot()->frame, 200u);
  ASSERT_GT(busy_ms.size(), 100u);
  std::sort(busy_ms.begin(), busy_ms.end());
  const double p99 = busy_ms[busy_ms.size() * 99 / 100];
  std::printf(
      "GUI-thread CPU between probes over %zu probes: median %.2f ms, p99 %.2f ms, "
      "max %.2f ms\n",
      busy_ms.size(), busy_ms[busy_ms.size() / 2], p99, busy_ms.back());
  EXPECT_LT(p99, 50.0);
}

}  // namespace
}  // namespace anchorlab::ui

namespace anchorlab::ui {
namespace {

// The views' one-letter keys must not steal letters typed into the query box.
TEST(MonitoringWindow, TypingAGoalDoesNotTriggerOneLetterShortcuts) {
  ShellGameWindow f;
  auto* box = f.window.findChild<QLineEdit*>(QStringLiteral("query_box"));
  ASSERT_NE(box, nullptr);
  f.window.activateWindow();
  box->setFocus();
  const bool depth = f.action("depth_action")->isChecked();
  const bool particles = f.action("particles_action")->isChecked();
  QTest::keyClicks(box, QStringLiteral("depth(frozen, cup) trails"));
  EXPECT_EQ(box->text(), QStringLiteral("depth(frozen, cup) trails"));
  EXPECT_EQ(f.action("depth_action")->isChecked(), depth);
  EXPECT_EQ(f.action("particles_action")->isChecked(), particles);
  EXPECT_FALSE(f.action("freeze_action")->isChecked());
  QTest::qWait(100);  // a Space taken as play/pause would have started the worker by now
  EXPECT_FALSE(f.controller.isPlaying());
}

}  // namespace
}  // namespace anchorlab::ui
