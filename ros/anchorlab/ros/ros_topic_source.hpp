#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <ros/time.h>

#include <anchorlab/ros/kinect2_topics.hpp>
#include <anchorlab/sensing/frame_source.hpp>

namespace anchorlab::ros {

/// Live frames from kinect2_bridge's topics (Kinect2Topics) on the ROS master of
/// ROS_MASTER_URI: the four messages of a stamp make a frame (StampSynchronizer); stream time is
/// the stamp relative to the first frame's. The node ("anchorlab", anonymous) starts with the
/// first source of the process. Callbacks run on a thread of the source's own, which serves the
/// process's global callback queue: other subscriptions of the process are served there too.
///
/// Without a master it waits for one, and when the master restarts it subscribes again: a
/// watchdog checks the master twice a second. While nothing comes, status() says what it waits
/// for ("waiting for the ROS master at http://…", "waiting for /kinect2/qhd/points (no
/// publisher)"). Frames that cannot be read are skipped with a warning; when frames come faster
/// than next() takes them, only the newest two are kept.
class RosTopicSource : public sensing::FrameSource {
 public:
  explicit RosTopicSource(Kinect2Topics topics);
  ~RosTopicSource() override;

  std::string kind() const override { return "ros"; }
  std::string name() const override { return "ros:" + topics_.points(); }
  std::size_t frameCount() const override { return 0; }
  /// Blocks until the next frame, or until stop() or `timeout_s` of waiting (then false).
  bool next(sensing::RgbdFrame& frame) override;
  /// Live: nothing to rewind; the next frame is the next to arrive.
  void rewind() override {}
  const std::vector<std::string>& warnings() const override { return warnings_; }

  /// How long next() waits before giving up (seconds; ≤ 0: forever). Default: forever.
  void setTimeout(double timeout_s) { timeout_s_ = timeout_s; }
  /// Makes a waiting next() return false; thread-safe.
  void stop();
  /// What the source is waiting for, or "receiving"; thread-safe.
  std::string status() const;
  /// Times it (re)subscribed: 1 after the first master, +1 per master restart; thread-safe.
  /// Whoever publishes or subscribes beside the source advertises again when this changes.
  int subscriptions() const;
  /// Waits up to `wait_s` for a complete frame; true when next() has one at once.
  bool waitForFrame(double wait_s);
  /// How many complete frames wait for next() at most (default 2, at least 1); older ones are
  /// dropped with a warning. One keeps the latency of a slow consumer lowest.
  void setKeptFrames(std::size_t count);
  /// Forgets the frames received and not yet taken (while a monitor froze the node).
  void dropPending();
  /// Frames dropped so far because newer ones came before next() took them; thread-safe.
  std::size_t skippedFrames() const override;
  /// Stamp and frame id of the frame the last next() returned (the next() thread only).
  std::optional<::ros::Time> lastStamp() const;
  const std::string& lastFrameId() const;

 private:
  struct Node;

  Kinect2Topics topics_;
  double timeout_s_ = 0.0;
  std::unique_ptr<Node> node_;
  std::vector<std::string> warnings_;
  std::string last_frame_id_;
};

}  // namespace anchorlab::ros
