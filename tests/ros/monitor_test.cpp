// Monitor mode across two processes on one real roscore: `anchorlab ros` runs as a child process;
// this test is the camera (the shell game in kinect2_bridge layout) and the window in monitor
// mode. The window shows the node's snapshots with the camera's images and the node's particles,
// and annotation through its widgets is decided by the node and stored here.
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <optional>
#include <string>

#include <QAction>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <boost/function.hpp>
#include <gtest/gtest.h>
#include <tf2_msgs/TFMessage.h>

#include <anchorlab/learning/label_store.hpp>
#include <anchorlab/ros/monitor_link.hpp>
#include <anchorlab/ros/ros_process.hpp>
#include <anchorlab/sim/builtin_scenarios.hpp>
#include <anchorlab/sim/scenario_frame_source.hpp>
#include <anchorlab/ui/annotation_panel.hpp>
#include <anchorlab/ui/camera_view.hpp>
#include <anchorlab/ui/main_window.hpp>
#include <anchorlab/ui/replay_controller.hpp>

#include "child_process.hpp"
#include "node_test_support.hpp"
#include "ros_master.hpp"

namespace anchorlab::ros {
namespace {

constexpr int kFrameTimeoutMs = 60000;

bool logSays(const std::filesystem::path& log, const std::string& text) {
  std::ifstream in(log);
  const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return all.find(text) != std::string::npos;
}

TEST(MonitorMode, ShowsTheNodeLiveAndAnnotatesAgainstIt) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("anchorlab-ros-monitor-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const int port = test::useLoopbackMaster(dir);
  test::ChildProcess roscore({"roscore", "-p", std::to_string(port)}, (dir / "ros.log").string());
  initRosOnce();
  ASSERT_TRUE(test::waitFor([] { return ::ros::master::check(); }, 30)) << "no roscore";
  test::ChildProcess node({ANCHORLAB_BINARY, "ros", "--particles", "100"},
                          (dir / "node.log").string());

  // The window in monitor mode, with a label store of this process.
  ui::ReplayController controller(
      std::make_unique<MonitorLink>(AnchorlabTopics{}, Kinect2Topics{}));
  ui::MainWindow window(&controller);
  window.show();
  QTemporaryDir labels_dir;
  const QString store_path = labels_dir.filePath(QStringLiteral("labels.sqlite"));
  QSignalSpy opened(&controller, &ui::ReplayController::labelStoreOpened);
  window.openLabelStore(store_path, QStringLiteral("ada"));
  ASSERT_TRUE(opened.wait(10000));

  // The camera publishes no pose: the node finds the table and puts its frame on /tf.
  std::mutex tf_mutex;
  std::optional<geometry_msgs::TransformStamped> table_transform;
  const boost::function<void(const tf2_msgs::TFMessage::ConstPtr&)> on_tf =
      [&](const tf2_msgs::TFMessage::ConstPtr& message) {
        const std::lock_guard<std::mutex> lock(tf_mutex);
        for (const geometry_msgs::TransformStamped& t : message->transforms) {
          if (t.child_frame_id == "table") {
            table_transform = t;
          }
        }
      };
  ::ros::NodeHandle tf_handle;
  const ::ros::Subscriber tf_sub = tf_handle.subscribe<tf2_msgs::TFMessage>("/tf", 16, on_tf);

  // Both the node and the window listen to the camera before it plays.
  test::CameraPublisher camera;
  ASSERT_TRUE(test::waitFor([&] { return camera.subscribers() >= 2; }, 60))
      << "see " << dir / "node.log";
  QTest::qWait(1000);  // the window's subscriptions to the node connect meanwhile

  sim::ScenarioFrameSource frames(sim::resolveScenario("shell-game"), std::nullopt);
  sensing::RgbdFrame frame;
  std::size_t index = 0;
  const auto playUntil = [&](double until_s) {
    while (frames.next(frame) && frame.time_s <= until_s) {
      if (index++ % 2 != 0) {
        continue;
      }
      camera.publish(frame, ::ros::Time(1700000000.0 + frame.time_s));
      ASSERT_TRUE(QTest::qWaitFor(
          [&] {
            return window.latestSnapshot() &&
                   window.latestSnapshot()->time_s >= frame.time_s - 1e-6;
          },
          kFrameTimeoutMs))
          << "the window did not show the frame at " << frame.time_s << " s";
    }
  };
  playUntil(3.2);
  if (HasFatalFailure()) {
    return;
  }
  // What belongs to the node is not offered here.
  EXPECT_TRUE(window.windowTitle().contains("monitoring ros:/anchorlab"));
  EXPECT_FALSE(window.findChild<QAction*>(QStringLiteral("restart_action"))->isEnabled());
  EXPECT_FALSE(window.findChild<QAction*>(QStringLiteral("step_action"))->isEnabled());
  // The node's snapshot, the camera's images of its stamp and the node's particles.
  const ui::SnapshotPtr live = window.latestSnapshot();
  ASSERT_TRUE(live->view);
  // Positions are in the table's frame, which /tf hangs below the camera's: the camera is 0.6 m
  // above the simulated table.
  EXPECT_EQ(live->view->target_frame, "table");
  ASSERT_TRUE(test::waitFor(
      [&] {
        const std::lock_guard<std::mutex> lock(tf_mutex);
        return table_transform.has_value();
      },
      30))
      << "no /tf transform of the table frame";
  {
    const std::lock_guard<std::mutex> lock(tf_mutex);
    EXPECT_FALSE(table_transform->header.frame_id.empty());
    EXPECT_NE(table_transform->header.frame_id, "table");
    const auto& r = table_transform->transform.rotation;
    const auto& t = table_transform->transform.translation;
    Eigen::Isometry3d table_in_camera = Eigen::Isometry3d::Identity();
    table_in_camera.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).toRotationMatrix();
    table_in_camera.translation() = Eigen::Vector3d(t.x, t.y, t.z);
    EXPECT_NEAR((table_in_camera.inverse() * Eigen::Vector3d::Zero()).z(), 0.6, 0.03);
  }
  EXPECT_EQ(live->view->bgr.cols, 960);
  EXPECT_FALSE(live->view->cloud_points.empty());
  EXPECT_EQ(live->view->outlines.size(), live->percepts.size());
  bool block_particles = false;
  for (const pipeline::AnchorSummary& anchor : live->anchors) {
    if (anchor.id == "block-1") {
      block_particles = anchor.belief && !anchor.belief->particles.empty();
    }
  }
  EXPECT_TRUE(block_particles) << "the tracked block's particles came from /anchorlab/particles";

  // Freeze: the node holds its newest frame for annotation.
  window.findChild<QAction*>(QStringLiteral("freeze_action"))->trigger();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !controller.isPlaying(); }, 10000));
  QTest::qWait(3 * ui::MainWindow::kRenderIntervalMs);
  const ui::SnapshotPtr frozen = window.latestSnapshot();
  std::size_t percept = 0;
  while (percept < frozen->percepts.size() &&
         frozen->percepts[percept].action != anchoring::AnchoringAction::kReacquire) {
    ++percept;
  }
  ASSERT_LT(percept, frozen->percepts.size());
  const pipeline::PerceptOutline& outline = frozen->view->outlines.at(percept);
  ui::CameraView& view = *window.cameraView();
  const QPoint at = view.imageToWidget(QPointF((outline.box.x + outline.box.br().x) / 2.0,
                                               (outline.box.y + outline.box.br().y) / 2.0))
                        .toPoint();
  ASSERT_EQ(view.perceptAt(at).toStdString(), outline.percept_id);
  QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, at);
  auto& table = *window.annotationPanel()->findChild<QTableWidget*>("candidate_table");
  ASSERT_TRUE(QTest::qWaitFor([&] { return table.rowCount() > 1; }, 20000))
      << "the node's candidates did not come";
  const ui::CandidateList shown = window.annotationPanel()->candidates();
  const std::string chosen = shown[1].anchor_id;
  QSignalSpy annotated(&controller, &ui::ReplayController::frameAnnotated);
  QTest::mouseClick(table.viewport(), Qt::LeftButton, Qt::NoModifier,
                    table.visualItemRect(table.item(1, 1)).center());
  ASSERT_TRUE(annotated.wait(20000));
  const ui::SnapshotPtr redecided = window.latestSnapshot();
  EXPECT_EQ(redecided->frame, frozen->frame);
  EXPECT_EQ(redecided->percepts.at(percept).anchor_id, chosen) << "the node re-decided the frame";
  EXPECT_TRUE(redecided->view) << "with the frame's images";

  // The labels are stored here: one row per candidate shown, the chosen one 1.
  std::vector<learning::LabelRow> rows =
      learning::LabelStore::open(store_path.toStdString()).rows();
  ASSERT_EQ(rows.size(), shown.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].anchor_id, shown[i].anchor_id);
    EXPECT_EQ(rows[i].similarities, shown[i].similarities);
    EXPECT_EQ(rows[i].label, shown[i].anchor_id == chosen ? 1 : 0);
    EXPECT_EQ(rows[i].annotator, "ada");
    EXPECT_EQ(rows[i].percept_id, outline.percept_id);
  }

  // Undo: the node reverts its frame and the rows go from the store here.
  controller.undoAnnotation();
  EXPECT_TRUE(QTest::qWaitFor(
      [&] { return learning::LabelStore::open(store_path.toStdString()).rows().empty(); }, 20000));
  EXPECT_TRUE(QTest::qWaitFor(
      [&] {
        return window.latestSnapshot()->percepts.at(percept).anchor_id ==
               frozen->percepts.at(percept).anchor_id;
      },
      20000))
      << "the node reverted its frame";

  // Unfreeze: the node takes frames again.
  window.findChild<QAction*>(QStringLiteral("freeze_action"))->trigger();
  ASSERT_TRUE(QTest::qWaitFor([&] { return controller.isPlaying(); }, 10000));
  playUntil(3.6);
  EXPECT_GT(window.latestSnapshot()->frame, frozen->frame);
  if (HasFatalFailure()) {
    return;
  }

  // The master dies during annotation. ROS 1 connects publishers and subscribers directly, so
  // the node and the window go on talking without it: the window says the master is gone, and
  // a decision made meanwhile is decided by the node and stored here.
  QSignalSpy status(&controller, &ui::ReplayController::sourceStatus);
  window.findChild<QAction*>(QStringLiteral("freeze_action"))->trigger();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !controller.isPlaying(); }, 10000));
  // roslaunch runs the master in a session of its own: it is the master's process that dies.
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ::ros::this_node::getName();
  ASSERT_TRUE(::ros::master::execute("getPid", args, result, payload, false));
  ASSERT_EQ(::kill(static_cast<int>(payload), SIGKILL), 0);
  const auto statusSays = [&](const char* text) {
    for (const QList<QVariant>& change : status) {
      if (change.at(0).toString().contains(QLatin1String(text))) {
        return true;
      }
    }
    return false;
  };
  const auto statuses = [&] {
    std::string all;
    for (const QList<QVariant>& change : status) {
      all += " '" + change.at(0).toString().toStdString() + "'";
    }
    return all;
  };
  ASSERT_TRUE(QTest::qWaitFor([&] { return statusSays("waiting for the ROS master"); }, 20000))
      << "the window did not say the master is gone; it said" << statuses();
  const ui::SnapshotPtr orphaned = window.latestSnapshot();
  std::optional<std::size_t> target;
  for (std::size_t i = 0; i < orphaned->percepts.size() && !target; ++i) {
    if (orphaned->percepts[i].action == anchoring::AnchoringAction::kReacquire) {
      target = i;
    }
  }
  ASSERT_TRUE(target.has_value());
  const QString percept_id = QString::fromStdString(orphaned->percepts[*target].percept_id);
  QSignalSpy candidates(&controller, &ui::ReplayController::candidatesReady);
  controller.requestCandidates(orphaned->frame, percept_id, 3, -1.0);
  ASSERT_TRUE(candidates.wait(20000)) << "no candidates from the node without a master";
  const auto offered = candidates.takeFirst().at(1).value<ui::CandidateList>();
  ASSERT_FALSE(offered.empty());
  QSignalSpy redecided_spy(&controller, &ui::ReplayController::frameAnnotated);
  controller.annotate(orphaned->frame, percept_id, offered,
                      QString::fromStdString(offered.front().anchor_id), 1.0);
  ASSERT_TRUE(redecided_spy.wait(20000)) << "the node did not decide without a master";
  EXPECT_EQ(learning::LabelStore::open(store_path.toStdString()).rows().size(), offered.size())
      << "the decision's labels are stored here";

  // The master comes back on its port: the window sees it, and the node plays on.
  status.clear();
  roscore.stop();  // roslaunch and rosout, left without their master
  test::ChildProcess roscore_again({"roscore", "-p", std::to_string(port)},
                                   (dir / "ros-again.log").string());
  ASSERT_TRUE(QTest::qWaitFor([&] { return statusSays("receiving"); }, 30000))
      << "the window did not see the master come back; it said" << statuses();
  // roscpp does not tell a new master what it published; a camera driver restarted with the
  // master would, and the node and the window find it again.
  camera.advertise();
  ASSERT_TRUE(test::waitFor([&] { return camera.subscribers() >= 2; }, 60))
      << "the node and the window did not find the camera again; see " << dir / "node.log";
  // A request the node takes while it advertises again may be lost (the window would say so);
  // a person would try again, the test waits for the node.
  ASSERT_TRUE(test::waitFor([&] { return logSays(dir / "node.log", "advertised again"); }, 30));
  window.findChild<QAction*>(QStringLiteral("freeze_action"))->trigger();
  ASSERT_TRUE(QTest::qWaitFor([&] { return controller.isPlaying(); }, 10000));
  playUntil(4.0);
  EXPECT_GT(window.latestSnapshot()->frame, orphaned->frame);
  EXPECT_EQ(learning::LabelStore::open(store_path.toStdString()).rows().size(), offered.size())
      << "the labels given while the master was gone are kept";
  if (!HasFailure()) {
    std::filesystem::remove_all(dir);  // kept otherwise, for the node's and roscore's logs
  }
}

}  // namespace
}  // namespace anchorlab::ros
