#include <memory>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QLineEdit>
#include <QPixmap>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTest>
#include <gtest/gtest.h>

#include <anchorlab/pipeline/builtin_sequence.hpp>
#include <anchorlab/pipeline/ddc_reasoner.hpp>
#include <anchorlab/ui/anchor_table_model.hpp>
#include <anchorlab/ui/event_log_model.hpp>
#include <anchorlab/ui/main_window.hpp>
#include <anchorlab/ui/replay_controller.hpp>
#include <anchorlab/ui/timeline_widget.hpp>

#include "replay_test_support.hpp"

namespace anchorlab::ui {
namespace {

using test::kTimeoutMs;
using test::SnapshotCollector;

/// A window over the built-in sequence at full speed, with every snapshot collected.
struct WindowFixture {
  explicit WindowFixture(double speed = 0.0)
      : controller(test::builtinSource(), {}, test::ruleMatcher(), speed),
        window(&controller),
        collector(&controller),
        finished(&controller, &ReplayController::finished) {
    window.show();
  }

  QAction* action(const char* name) { return window.findChild<QAction*>(QString(name)); }

  /// Plays to the end and waits until the window rendered the final snapshot.
  void playToTheEnd() {
    const int finished_before = finished.count();
    controller.play();
    ASSERT_TRUE(QTest::qWaitFor([&] { return finished.count() > finished_before; }, kTimeoutMs));
    const std::size_t anchors = collector.snapshots.back()->anchors.size();
    ASSERT_TRUE(QTest::qWaitFor(
        [&] {
          return window.anchorTableModel()->rowCount() == static_cast<int>(anchors) &&
                 window.latestSnapshot() == collector.snapshots.back() &&
                 window.frameLabelText().startsWith(
                     QStringLiteral("Frame %1 ").arg(controller.frameCount()));
        },
        kTimeoutMs));
  }

  ReplayController controller;
  MainWindow window;
  SnapshotCollector collector;
  QSignalSpy finished;
};

TEST(MainWindow, ShowsTheMatcherAndAnEmptyStartBeforePlaying) {
  WindowFixture f;
  EXPECT_EQ(f.window.windowTitle(), "anchorlab");
  EXPECT_TRUE(f.window.matcherLabelText().contains(
      QString::fromStdString(anchoring::RuleMatcher().description())));
  EXPECT_EQ(f.window.frameLabelText(),
            QStringLiteral("Frame 0 / %1").arg(f.controller.frameCount()));
  EXPECT_EQ(f.window.timeLabelText(), "t = 0.000 s");
  EXPECT_EQ(f.window.anchorTableModel()->rowCount(), 0);
  EXPECT_EQ(f.window.eventLogModel()->rowCount(), 0);
  ASSERT_NE(f.action("play_action"), nullptr);
  EXPECT_EQ(f.action("play_action")->shortcut(), QKeySequence(Qt::Key_Space));
  EXPECT_EQ(f.action("restart_action")->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_R));
}

TEST(MainWindow, RendersTheFinalSnapshotAndLogsEveryEvent) {
  WindowFixture f;
  f.playToTheEnd();

  const auto& last = *f.collector.snapshots.back();
  ASSERT_FALSE(last.anchors.empty());
  EXPECT_EQ(f.window.anchorTableModel()->rowCount(), static_cast<int>(last.anchors.size()));
  EXPECT_EQ(f.window.eventLogModel()->rowCount(), static_cast<int>(f.collector.eventCount()));
  EXPECT_TRUE(f.window.matcherLabelText().contains(QString::fromStdString(last.matcher)));
  EXPECT_EQ(f.window.frameLabelText(),
            QStringLiteral("Frame %1 / %1").arg(f.controller.frameCount()));
  EXPECT_EQ(f.window.timeLabelText(), QStringLiteral("t = %1 s").arg(last.time_s, 0, 'f', 3));
  EXPECT_FALSE(f.action("play_action")->isChecked());
  EXPECT_FALSE(f.action("play_action")->isEnabled());

  const QPixmap pixmap = f.window.grab();
  EXPECT_FALSE(pixmap.isNull());
  EXPECT_GT(pixmap.width(), 0);
  EXPECT_GT(pixmap.height(), 0);
  // For looking at the window by hand: ANCHORLAB_UI_GRAB=/tmp/window.png.
  if (const QString path = qEnvironmentVariable("ANCHORLAB_UI_GRAB"); !path.isEmpty()) {
    EXPECT_TRUE(pixmap.save(path));
  }
}

TEST(MainWindow, PlayActionTogglesThePlayback) {
  WindowFixture f(0.0001);  // the second frame is minutes away
  f.action("play_action")->trigger();
  ASSERT_TRUE(QTest::qWaitFor([&] { return f.controller.isPlaying(); }, kTimeoutMs));
  EXPECT_TRUE(f.action("play_action")->isChecked());

  f.action("play_action")->trigger();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !f.controller.isPlaying(); }, kTimeoutMs));
  EXPECT_FALSE(f.action("play_action")->isChecked());
}

TEST(MainWindow, StepActionShowsOneFrame) {
  WindowFixture f;
  f.action("step_action")->trigger();
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return f.window.frameLabelText().startsWith(QStringLiteral("Frame 1 /")); },
      kTimeoutMs));
  ASSERT_EQ(f.collector.snapshots.size(), 1u);
  EXPECT_EQ(f.window.anchorTableModel()->rowCount(),
            static_cast<int>(f.collector.snapshots[0]->anchors.size()));
  EXPECT_EQ(f.window.eventLogModel()->rowCount(),
            static_cast<int>(f.collector.snapshots[0]->events.size()));
}

TEST(MainWindow, AClickAheadOfTheHeadSeeksThereAndPauses) {
  WindowFixture f(1.0);
  f.action("step_action")->trigger();
  ASSERT_TRUE(QTest::qWaitFor([&] { return f.window.latestSnapshot() != nullptr; }, kTimeoutMs));
  auto* timeline = f.window.findChild<TimelineWidget*>();
  ASSERT_NE(timeline, nullptr);
  const std::size_t target = f.controller.frameCount() / 2;
  QTest::mouseClick(timeline, Qt::LeftButton, Qt::NoModifier,
                    QPoint(timeline->xForFrame(target), timeline->height() / 2));
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return f.window.latestSnapshot()->frame >= target && !f.controller.isPlaying(); },
      kTimeoutMs));
  EXPECT_EQ(f.controller.speed(), 1.0) << "back at the speed chosen";
}

TEST(MainWindow, SpeedBoxSetsTheControllerSpeed) {
  WindowFixture f(1.0);
  auto* box = f.window.findChild<QComboBox*>(QStringLiteral("speed_box"));
  ASSERT_NE(box, nullptr);
  EXPECT_EQ(box->currentText(), QStringLiteral("1×"));
  box->setCurrentIndex(box->findText(QStringLiteral("4×")));
  EXPECT_EQ(f.controller.speed(), 4.0);
  box->setCurrentIndex(box->findText(QStringLiteral("max")));
  EXPECT_EQ(f.controller.speed(), 0.0);
}

TEST(MainWindow, RestartActionClearsTheViewsAndPlaysAgain) {
  WindowFixture f;
  f.playToTheEnd();
  const int events_per_run = f.window.eventLogModel()->rowCount();

  f.action("restart_action")->trigger();
  EXPECT_EQ(f.window.anchorTableModel()->rowCount(), 0);
  EXPECT_EQ(f.window.eventLogModel()->rowCount(), 0);
  EXPECT_TRUE(f.window.frameLabelText().startsWith(QStringLiteral("Frame 0 /")));
  EXPECT_TRUE(f.action("play_action")->isEnabled());

  f.collector.snapshots.clear();
  f.playToTheEnd();
  EXPECT_EQ(f.window.eventLogModel()->rowCount(), events_per_run);
}

TEST(MainWindow, ShowsAFailureWithoutADialog) {
  const auto sequence =
      test::sequenceOf({{0.0, {test::cupPercept(0.0, 0.5)}}, {0.1, {test::invalidPercept(0.1)}}});
  ReplayController controller(test::sourceOf(sequence), {}, test::ruleMatcher(), 0.0);
  MainWindow window(&controller);
  window.show();
  QSignalSpy failed(&controller, &ReplayController::failed);
  controller.play();
  ASSERT_TRUE(failed.wait(kTimeoutMs));
  const QString message = failed.at(0).at(0).toString();
  EXPECT_FALSE(message.isEmpty());
  EXPECT_EQ(window.errorText(), message);
  EXPECT_TRUE(window.statusBar()->currentMessage().contains(message));
  EXPECT_EQ(QApplication::activeModalWidget(), nullptr);
  EXPECT_FALSE(window.findChild<QAction*>(QStringLiteral("play_action"))->isEnabled());
}

}  // namespace
}  // namespace anchorlab::ui

namespace anchorlab::ui {
namespace {

// A block vanishes under a cup: the query box asks the reasoner after every frame and shows
// the answer with its probability; a goal that does not parse shows the reasoner's error.
TEST(MainWindow, TheQueryBoxAsksTheReasonerAfterEveryFrame) {
  std::vector<std::pair<double, std::vector<anchoring::Percept>>> frames;
  for (int i = 0; i < 12; ++i) {
    std::vector<anchoring::Percept> percepts = {test::cupPercept(0.0, 0.0)};
    percepts[0].position_m.z() = 0.05;
    if (i < 4) {
      anchoring::Percept block = test::cupPercept(0.0, 0.0);
      block.id = "p1";
      block.class_label = "block";
      block.size_m = {0.04, 0.04, 0.04};
      block.position_m.z() = 0.02;
      percepts.push_back(block);
    }
    frames.emplace_back(0.1 * i, percepts);
  }
  ReplayController controller(test::sourceOf(test::sequenceOf(frames)), {}, test::ruleMatcher(),
                              0.0);
  controller.setReasonerFactory([] {
    pipeline::DdcReasoner::Params params;
    params.filter.particles = 50;
    return std::make_shared<pipeline::DdcReasoner>(params);
  });
  MainWindow window(&controller);
  auto* box = window.findChild<QLineEdit*>(QStringLiteral("query_box"));
  ASSERT_NE(box, nullptr);
  box->setText(QStringLiteral("under(block-1, C)"));
  QTest::keyClick(box, Qt::Key_Return);
  QSignalSpy finished(&controller, &ReplayController::finished);
  controller.play();
  ASSERT_TRUE(QTest::qWaitFor([&] { return finished.count() > 0; }, test::kTimeoutMs));
  ASSERT_TRUE(QTest::qWaitFor(
      [&] {
        return window.queryAnswers() == QStringList{QStringLiteral("1.000  under(block-1,cup-1)")};
      },
      test::kTimeoutMs))
      << window.queryAnswers().join(QStringLiteral("; ")).toStdString();
  EXPECT_TRUE(window.queryError().isEmpty());
  box->setText(QStringLiteral("under(("));
  QTest::keyClick(box, Qt::Key_Return);
  ASSERT_TRUE(QTest::qWaitFor([&] { return !window.queryError().isEmpty(); }, test::kTimeoutMs));
  EXPECT_TRUE(window.queryAnswers().isEmpty());
}

}  // namespace
}  // namespace anchorlab::ui
