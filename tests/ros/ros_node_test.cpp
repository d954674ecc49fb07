// `anchorlab ros` as a separate process against a real roscore on a free loopback port: this
// test is the camera (the simulated shell game in kinect2_bridge layout) and listens to what the
// node publishes; then the master is killed and restarted, and the node goes on.
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include <anchorlab/ros/ros_process.hpp>
#include <anchorlab/sim/builtin_scenarios.hpp>
#include <anchorlab/sim/scenario_frame_source.hpp>

#include "child_process.hpp"
#include "node_test_support.hpp"
#include "ros_master.hpp"

namespace anchorlab::ros {
namespace {

using test::waitFor;

/// Publishes the frame and waits for the node's snapshot of it, so no frame is dropped.
void playAndWait(test::CameraPublisher& camera, const test::NodeListener& listener,
                 const sensing::RgbdFrame& frame, const ::ros::Time& stamp) {
  camera.publish(frame, stamp);
  ASSERT_TRUE(
      waitFor([&] { return listener.hasSnapshot(stamp) && listener.hasMarkers(stamp); }, 60))
      << "no snapshot for stamp " << stamp << " at " << frame.time_s << " s";
}

TEST(AnchorlabNode, MarkersNameTheShellGameAnchorsAndTheNodeOutlivesAMasterRestart) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("anchorlab-ros-node-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const int port = test::useLoopbackMaster(dir);
  const std::string log = (dir / "ros.log").string();
  auto roscore = std::make_unique<test::ChildProcess>(
      std::vector<std::string>{"roscore", "-p", std::to_string(port)}, log);
  initRosOnce();
  ASSERT_TRUE(waitFor([] { return ::ros::master::check(); }, 30)) << "roscore did not start";
  test::ChildProcess node({ANCHORLAB_BINARY, "ros", "--particles", "200"},
                          (dir / "node.log").string());
  ::ros::AsyncSpinner spinner(1);
  spinner.start();
  test::CameraPublisher camera;
  test::NodeListener listener;
  ASSERT_TRUE(waitFor([&] { return camera.connected() && listener.connected(); }, 60))
      << "the node did not subscribe and advertise; see " << dir / "node.log";

  // The shell game to 3.2 s at 15 Hz (every second frame of 30): the cups and the block are
  // seen, then the block goes under cup-b at 2.5 s and the reasoner tracks it.
  sim::ScenarioFrameSource frames(sim::resolveScenario("shell-game"), std::nullopt);
  sensing::RgbdFrame frame;
  ::ros::Time stamp;
  std::size_t index = 0;
  // The camera's pose in the world, latched on /tf_static as a static transform publisher would.
  ASSERT_TRUE(frames.next(frame));
  camera.publishPose(frame);
  frames.rewind();
  while (frames.next(frame) && frame.time_s <= 3.2) {
    if (index++ % 2 == 0) {
      stamp = ::ros::Time(1700000000.0 + frame.time_s);
      playAndWait(camera, listener, frame, stamp);
      if (HasFatalFailure()) {
        return;
      }
    }
  }
  const std::set<std::string> ids = test::shownIds(*listener.markers(stamp));
  for (const char* cup : {"cup-1", "cup-2", "cup-3"}) {
    EXPECT_EQ(ids.count(cup), 1u) << cup;
  }
  EXPECT_EQ(ids.count("block-1 (tracked)"), 1u) << "the block under the cup is tracked";
  const nlohmann::json last = listener.snapshot(stamp);
  // In the world of the camera's /tf_static pose: the block lies on the table (z up, 0 at the
  // table top).
  EXPECT_EQ(last.at("frame_id"), "world");
  for (const nlohmann::json& anchor : last.at("anchors")) {
    if (anchor.at("state") == "observed") {
      EXPECT_NEAR(anchor.at("position").at(2).get<double>(), 0.05, 0.1) << anchor.dump();
    }
  }
  bool block_tracked = false;
  for (const nlohmann::json& anchor : last.at("anchors")) {
    if (anchor.at("id") == "block-1") {
      block_tracked = anchor.at("state") == "tracked" && anchor.at("belief").at("particles") > 0;
    }
  }
  EXPECT_TRUE(block_tracked) << last.at("anchors").dump();
  std::size_t particle_points = 0;
  for (const visualization_msgs::Marker& m : listener.markers(stamp)->markers) {
    particle_points += m.ns == "particles" ? m.points.size() : 0;
  }
  EXPECT_GT(particle_points, 0u);
  const std::size_t frame_before = last.at("frame").get<std::size_t>();

  // Any ROS tool can speak the annotation protocol: freeze, then the candidates of a percept.
  test::AnnotationClient client;
  ASSERT_TRUE(waitFor([&] { return client.connected(); }, 30));
  nlohmann::json request = {{"op", "freeze"},
                            {"client", "test"},
                            {"id", 1},
                            {"frame", 0},
                            {"percept", ""},
                            {"count", 3},
                            {"window_k", nullptr},
                            {"shown", nlohmann::json::array()},
                            {"chosen", nullptr},
                            {"k", 0.0}};
  client.send(request);
  ASSERT_TRUE(waitFor([&] { return client.hasReply(1); }, 20));
  EXPECT_TRUE(client.reply(1).at("frozen").get<bool>());
  request["op"] = "candidates";
  request["id"] = 2;
  request["frame"] = frame_before;
  request["percept"] = last.at("percepts").at(0).at("id");
  client.send(request);
  ASSERT_TRUE(waitFor([&] { return client.hasReply(2); }, 20));
  const nlohmann::json reply = client.reply(2);
  EXPECT_TRUE(reply.at("ok").get<bool>()) << reply.dump();
  EXPECT_FALSE(reply.at("candidates").empty());
  request["op"] = "resume";
  request["id"] = 3;
  client.send(request);
  ASSERT_TRUE(waitFor([&] { return client.hasReply(3); }, 20));
  EXPECT_FALSE(client.reply(3).at("frozen").get<bool>());
  // Hostile requests from the graph: each is refused in one line and the node goes on.
  const auto node_log = [&] {
    std::ifstream in(dir / "node.log", std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  };
  nlohmann::json with_path = request;
  with_path["path"] = "/etc/passwd";  // no request may name a file
  nlohmann::json wrong_types = request;
  wrong_types["id"] = "four";
  const std::pair<std::string, const char*> hostile[] = {
      {with_path.dump(), "not a valid annotation request: the document: Object contains a "
                         "property that could not be validated"},
      {"{\"op\": \"" + std::string(100000, 'x') + "\"}", "more than the 65536 allowed"},
      {std::string(20000, '[') + std::string(20000, ']'), "nested deeper than 8 levels"},
      {"{\"op\": \"\xff\xfe\x1b[2J\"}", "not UTF-8"},
      {wrong_types.dump(), "not a valid annotation request: id:"}};
  for (const auto& [text, said] : hostile) {
    client.sendText(text);
    EXPECT_TRUE(waitFor([&] { return node_log().find(said) != std::string::npos; }, 20))
        << "no '" << said << "'; see " << dir / "node.log";
  }
  // A flood: 2000 requests as fast as they go (roscpp's queues drop some, the gate most).
  nlohmann::json flood = request;
  flood["op"] = "candidates";
  for (int i = 0; i < 2000; ++i) {
    flood["id"] = 1000 + i;
    client.send(flood);
  }
  // Then a window's request is answered again, once the flood's rate allowance refills (sent
  // again until it is, since the flood may also have filled roscpp's queue).
  request["op"] = "freeze";
  request["id"] = 4;
  ASSERT_TRUE(waitFor(
      [&] {
        client.send(request);
        return waitFor([&] { return client.hasReply(4); }, 0.5);
      },
      30))
      << "the node stopped answering after the hostile requests; see " << dir / "node.log";
  EXPECT_TRUE(client.reply(4).at("ok").get<bool>());
  request["op"] = "resume";
  request["id"] = 5;
  client.send(request);
  ASSERT_TRUE(waitFor([&] { return client.hasReply(5); }, 20));
  EXPECT_EQ(node_log().find('\x1b'), std::string::npos) << "a request wrote to the terminal";

  // What crossed the topics matches the documented schemas.
  const auto validate = [&](const char* schema, const nlohmann::json& document) {
    const std::filesystem::path file = dir / (std::string(schema) + ".json");
    std::ofstream(file) << document.dump(1);
    const std::string command = std::string(ANCHORLAB_PYTHON3) + " " + ANCHORLAB_SOURCE_DIR +
                                "/tests/app/validate_json.py " + ANCHORLAB_SOURCE_DIR +
                                "/resources/schemas/" + schema + ".schema.json " + file.string();
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
  };
  validate("live-snapshot", last);
  validate("annotation-request", request);
  validate("annotation-reply", reply);

  // The master goes away and comes back: the node advertises and subscribes again and goes on
  // with the same anchors.
  roscore.reset();
  ASSERT_TRUE(waitFor([] { return !::ros::master::check(); }, 10));
  roscore = std::make_unique<test::ChildProcess>(
      std::vector<std::string>{"roscore", "-p", std::to_string(port)}, log);
  ASSERT_TRUE(waitFor([] { return ::ros::master::check(); }, 30));
  camera.advertise();
  listener.subscribe();
  ASSERT_TRUE(waitFor([&] { return camera.connected() && listener.connected(); }, 60))
      << "the node did not come back; see " << dir / "node.log";
  for (int i = 0; i < 4 && frames.next(frame); ++i) {
    frames.next(frame);
    stamp = ::ros::Time(1700000000.0 + frame.time_s);
    playAndWait(camera, listener, frame, stamp);
    if (HasFatalFailure()) {
      return;
    }
  }
  const nlohmann::json after = listener.snapshot(stamp);
  EXPECT_GT(after.at("frame").get<std::size_t>(), frame_before);
  EXPECT_EQ(test::shownIds(*listener.markers(stamp)).count("cup-1"), 1u);
  spinner.stop();
  node.stop();
  roscore.reset();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace anchorlab::ros
