#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <anchorlab/ros/kinect2_topics.hpp>

namespace anchorlab::ros {

/// When BagRecorder stops, and how it writes.
struct BagRecorderParams {
  Kinect2Topics topics;
  /// Complete frames to record (0: no limit). The bag then holds exactly these frames.
  std::size_t max_frames = 0;
  /// Seconds to record, counted from the first message on the four topics (≤ 0: no limit).
  double max_duration_s = 0.0;
  /// Seconds without any message (or, before the first, since record() began) that end the
  /// recording (≤ 0: never).
  double timeout_s = 10.0;
  /// LZ4 chunk compression, as bag_export writes.
  bool compress = true;
};

/// What a recording wrote.
struct BagRecording {
  /// The bag; empty when no message came (then no bag was left).
  std::string path;
  /// Complete frames: the four messages of one stamp.
  std::size_t frames = 0;
  /// Messages written, all topics (/tf_static included).
  std::size_t messages = 0;
  /// Size of the closed bag file (bytes).
  std::uintmax_t bytes = 0;
  /// Time spent in rosbag's write (serialising and compressing), all messages (seconds).
  double writing_s = 0.0;
  /// Why it stopped: "6 frames, as asked", "2.5 s, as asked", "stopped", "no message for 10 s
  /// (…)" or "nothing came for 10 s (waiting for /kinect2/qhd/points (no publisher))".
  std::string ended;
  /// Stamps that lacked some of their four messages, and the like.
  std::vector<std::string> warnings;
};

/// Records kinect2_bridge's live topics (Kinect2Topics) and /tf_static from the master of
/// ROS_MASTER_URI to a rosbag, as `rosbag record` would: each message with its receipt time and
/// its connection header (so /tf_static plays back latched). Frames are counted by exact stamp
/// (StampSynchronizer); a stamp's messages are written when its frame completes or once it is
/// given up, so a frame limit leaves no part of a later frame in the bag.
///
/// The bag is written as `path.active` and renamed to `path` when closed, on every way out
/// (a limit, stop(), the timeout, an error, the destructor); without any message no bag is left.
/// Like RosTopicSource it waits for a master, subscribes again when the master restarts (a
/// watchdog twice a second) and says what it waits for in status(). Callbacks and writing run on
/// a thread of the recorder's own, with its own callback queue.
class BagRecorder {
 public:
  /// Opens the bag for writing. Throws InputError naming `path` when it cannot be written, or
  /// for bad topics.
  BagRecorder(std::string path, BagRecorderParams params);
  ~BagRecorder();
  BagRecorder(const BagRecorder&) = delete;
  BagRecorder& operator=(const BagRecorder&) = delete;

  /// Subscribes and records until a limit of the params, the timeout or stop(), then closes the
  /// bag. `on_status` (optional) is called on this thread whenever status() changes. Callable
  /// once. Throws InputError naming the bag when writing fails (what was written is kept).
  BagRecording record(const std::function<void(const std::string&)>& on_status = {});
  /// Ends record() within 0.1 s. Async-signal-safe (it only sets an atomic flag), so a SIGINT
  /// handler may call it.
  void stop();
  /// "waiting for the ROS master at http://…", "waiting for /kinect2/qhd/points (no
  /// publisher)", "waiting for a complete frame on /kinect2/qhd/points", "recording" or
  /// "stopped"; thread-safe.
  std::string status() const;
  /// Times it (re)subscribed: 1 after the first master, +1 per master restart; thread-safe.
  int subscriptions() const;

 private:
  struct Node;

  std::string path_;
  BagRecorderParams params_;
  std::unique_ptr<Node> node_;
};

}  // namespace anchorlab::ros
