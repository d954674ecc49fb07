#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <tf2_msgs/TFMessage.h>

#include <anchorlab/common/error.hpp>
#include <anchorlab/ros/bag_recorder.hpp>
#include <anchorlab/ros/ros_process.hpp>
#include <anchorlab/ros/stamp_synchronizer.hpp>

namespace anchorlab::ros {
namespace {

using Clock = std::chrono::steady_clock;

/// Stamps held back while their frame is incomplete: kinect2_bridge sends the four of a stamp
/// together, so an older stamp that is still incomplete will not complete. At qHD a stamp is
/// about 25 MB, so this bounds the memory to about 250 MB.
constexpr std::size_t kHeldStamps = 10;
/// Messages roscpp queues per topic while the recorder thread is writing.
constexpr std::uint32_t kQueueSize = 8;

std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", s);
  return text;
}

static_assert(std::atomic<bool>::is_always_lock_free, "stop() must be async-signal-safe");

}  // namespace

struct BagRecorder::Node {
  explicit Node(const BagRecorderParams& params)
      : topics(params.topics), max_frames(params.max_frames), sync(kHeldStamps) {}

  Kinect2Topics topics;
  std::size_t max_frames;
  std::string active_path;
  /// Written on the spinner thread while recording; by record() before and after.
  rosbag::Bag bag;
  ::ros::CallbackQueue queue;
  std::unique_ptr<::ros::NodeHandle> handle;
  /// Touched by the watchdog thread, then by finish() once it has ended.
  std::vector<::ros::Subscriber> subscribers;
  std::thread spinner;
  std::thread watchdog;
  std::atomic<bool> stopping{false};
  std::atomic<bool> stop_requested{false};
  bool started = false;
  bool finished = false;

  mutable std::mutex mutex;
  StampSynchronizer sync;
  /// The writes of each stamp whose frame is not complete yet.
  std::map<::ros::Time, std::vector<std::function<void()>>> held;
  std::optional<::ros::Time> last_frame;
  std::size_t frames = 0;
  std::size_t messages = 0;
  Clock::duration write_time{};
  std::optional<Clock::time_point> first_frame_message;
  std::optional<Clock::time_point> last_message;
  /// No more messages are taken (a limit was reached, or the recording ends).
  bool closing = false;
  /// max_frames complete frames came.
  bool enough = false;
  std::string error;
  std::vector<std::string> warnings;
  std::string status = "starting";
  int subscriptions = 0;

  /// With `mutex` held (or the threads ended).
  void write(const std::function<void()>& writing) {
    if (!error.empty()) {
      return;
    }
    try {
      const Clock::time_point start = Clock::now();
      writing();
      write_time += Clock::now() - start;
      ++messages;
    } catch (const rosbag::BagException& e) {
      error = e.what();
      closing = true;
    }
  }

  void writeHeld(const ::ros::Time& up_to) {
    while (!held.empty() && held.begin()->first <= up_to) {
      for (const auto& writing : held.begin()->second) {
        write(writing);
      }
      held.erase(held.begin());
    }
  }

  /// On the spinner thread.
  template <typename M, typename Add>
  void onFrameMessage(const std::string& topic, const ::ros::MessageEvent<M const>& event,
                      const Add& add) {
    const std::lock_guard<std::mutex> lock(mutex);
    if (closing) {
      return;
    }
    last_message = Clock::now();
    if (!first_frame_message) {
      first_frame_message = last_message;
    }
    const ::ros::Time stamp = event.getConstMessage()->header.stamp;
    // Receipt time and connection header as `rosbag record` writes them.
    std::function<void()> writing = [this, topic, event] { bag.write(topic, event); };
    if (last_frame && stamp <= *last_frame) {
      // Late, or a replay starting over: written, but its frame is past.
      write(writing);
      return;
    }
    held[stamp].push_back(std::move(writing));
    const std::optional<Kinect2Set> done = add(sync, event.getConstMessage());
    for (const std::string& w : sync.takeWarnings()) {
      warnings.push_back(topics.points() + ": " + w + " (its messages are in the bag)");
    }
    if (!done) {
      // The synchronizer gives up on the same stamps (it holds as many).
      while (held.size() > kHeldStamps) {
        writeHeld(held.begin()->first);
      }
      return;
    }
    writeHeld(stamp);
    last_frame = stamp;
    ++frames;
    status = "recording";
    if (max_frames > 0 && frames >= max_frames) {
      enough = true;
      closing = true;
    }
  }

  /// On the spinner thread; /tf_static is latched, so it comes on every (re)connection.
  void onTfStatic(const ::ros::MessageEvent<tf2_msgs::TFMessage const>& event) {
    const std::lock_guard<std::mutex> lock(mutex);
    if (closing) {
      return;
    }
    last_message = Clock::now();
    write([this, &event] { bag.write(Kinect2Topics::kTfStatic, event); });
  }

  template <typename M, typename Add>
  ::ros::Subscriber subscribeFrameTopic(const std::string& topic, Add add) {
    // An explicit boost::function: given lambdas, roscpp's subscribe overloads registered but
    // delivered nothing (RosTopicSource).
    const boost::function<void(const ::ros::MessageEvent<M const>&)> callback =
        [this, topic, add](const ::ros::MessageEvent<M const>& event) {
          onFrameMessage<M>(topic, event, add);
        };
    ::ros::SubscribeOptions options;
    options.initByFullCallbackType<const ::ros::MessageEvent<M const>&>(topic, kQueueSize,
                                                                        callback);
    return handle->subscribe(options);
  }

  void subscribe() {
    subscribers.clear();
    using Cloud = sensor_msgs::PointCloud2;
    using Image = sensor_msgs::Image;
    using Info = sensor_msgs::CameraInfo;
    subscribers.push_back(subscribeFrameTopic<Cloud>(
        topics.points(), [](StampSynchronizer& s, const Cloud::ConstPtr& m) { return s.add(m); }));
    subscribers.push_back(subscribeFrameTopic<Image>(
        topics.color(),
        [](StampSynchronizer& s, const Image::ConstPtr& m) { return s.addColor(m); }));
    subscribers.push_back(subscribeFrameTopic<Image>(
        topics.depth(),
        [](StampSynchronizer& s, const Image::ConstPtr& m) { return s.addDepth(m); }));
    subscribers.push_back(subscribeFrameTopic<Info>(
        topics.cameraInfo(),
        [](StampSynchronizer& s, const Info::ConstPtr& m) { return s.add(m); }));
    const boost::function<void(const ::ros::MessageEvent<tf2_msgs::TFMessage const>&)> on_tf =
        [this](const ::ros::MessageEvent<tf2_msgs::TFMessage const>& event) { onTfStatic(event); };
    ::ros::SubscribeOptions options;
    options.initByFullCallbackType<const ::ros::MessageEvent<tf2_msgs::TFMessage const>&>(
        Kinect2Topics::kTfStatic, 10, on_tf);
    subscribers.push_back(handle->subscribe(options));
    const std::lock_guard<std::mutex> lock(mutex);
    ++subscriptions;
  }

  /// Twice a second: is the master there? Subscribes when it (re)appears; says what is missing.
  void watch() {
    watchMaster(
        stopping, [this] { subscribe(); },
        [this](bool up) {
          const std::lock_guard<std::mutex> lock(mutex);
          if (closing) {
            return;
          }
          if (!up) {
            status = "waiting for the ROS master at " + ::ros::master::getURI();
          } else if (subscribers.empty() || subscribers.front().getNumPublishers() == 0) {
            status = "waiting for " + topics.points() + " (no publisher)";
          } else {
            status =
                frames == 0 ? "waiting for a complete frame on " + topics.points() : "recording";
          }
        });
  }

  /// Ends the threads and closes the bag: writes what is held unless a frame limit ended it,
  /// and renames the bag into place (or removes it when it holds nothing). Idempotent.
  void finish(const std::string& path) {
    if (finished) {
      return;
    }
    finished = true;
    {
      const std::lock_guard<std::mutex> lock(mutex);
      closing = true;
    }
    stopping = true;
    if (watchdog.joinable()) {
      watchdog.join();
    }
    subscribers.clear();
    if (spinner.joinable()) {
      spinner.join();
    }
    queue.clear();
    const std::lock_guard<std::mutex> lock(mutex);
    status = "stopped";
    if (!enough) {
      for (const auto& [stamp, writings] : held) {
        warnings.push_back(topics.points() + ": stamp " + stampText(stamp) + " has " +
                           std::to_string(writings.size()) +
                           " of its four messages at the end (they are in the bag)");
      }
      if (!held.empty()) {
        writeHeld(held.rbegin()->first);
      }
    }
    held.clear();
    try {
      bag.close();
    } catch (const rosbag::BagException& e) {
      error = error.empty() ? e.what() : error;
    }
    std::error_code ignored;
    if (messages == 0) {
      std::filesystem::remove(active_path, ignored);
      return;
    }
    std::error_code renaming;
    std::filesystem::rename(active_path, path, renaming);
    if (renaming && error.empty()) {
      error = "cannot rename " + active_path + ": " + renaming.message();
    }
  }
};

BagRecorder::BagRecorder(std::string path, BagRecorderParams params)
    : path_(std::move(path)), params_(std::move(params)) {
  params_.topics.check();
  node_ = std::make_unique<Node>(params_);
  // As `rosbag record` does: the bag is BAG.active until it is closed.
  node_->active_path = path_ + ".active";
  try {
    node_->bag.open(node_->active_path, rosbag::bagmode::Write);
    node_->bag.setCompression(params_.compress ? rosbag::compression::LZ4
                                               : rosbag::compression::Uncompressed);
  } catch (const rosbag::BagException& e) {
    throw InputError(path_ + ": cannot write the bag (" + e.what() + ")");
  }
  initRosOnce();
  // Short master timeouts: the watchdog polls instead of roscpp retrying for ever.
  ::ros::master::setRetryTimeout(::ros::WallDuration(0.5));
  node_->handle = std::make_unique<::ros::NodeHandle>();
  node_->handle->setCallbackQueue(&node_->queue);
}

BagRecorder::~BagRecorder() {
  node_->finish(path_);
}

void BagRecorder::stop() {
  node_->stop_requested.store(true);
}

std::string BagRecorder::status() const {
  const std::lock_guard<std::mutex> lock(node_->mutex);
  return node_->status;
}

int BagRecorder::subscriptions() const {
  const std::lock_guard<std::mutex> lock(node_->mutex);
  return node_->subscriptions;
}

BagRecording BagRecorder::record(const std::function<void(const std::string&)>& on_status) {
  Node& node = *node_;
  if (node.started) {
    throw std::logic_error("BagRecorder::record: called twice");
  }
  node.started = true;
  const Clock::time_point begun = Clock::now();
  node.spinner = std::thread([&node] {
    while (!node.stopping) {
      node.queue.callAvailable(::ros::WallDuration(0.1));
    }
  });
  node.watchdog = std::thread([&node] { node.watch(); });

  std::string ended;
  std::string shown = "starting";
  while (ended.empty()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::string status;
    {
      const std::lock_guard<std::mutex> lock(node.mutex);
      status = node.status;
      const auto since = [now = Clock::now()](Clock::time_point t) {
        return std::chrono::duration<double>(now - t).count();
      };
      if (!node.error.empty()) {
        ended = "writing failed";
      } else if (node.enough) {
        ended = std::to_string(node.frames) + " frames, as asked";
      } else if (node.stop_requested) {
        ended = "stopped";
      } else if (params_.max_duration_s > 0.0 && node.first_frame_message &&
                 since(*node.first_frame_message) >= params_.max_duration_s) {
        ended = seconds(params_.max_duration_s) + ", as asked";
      } else if (params_.timeout_s > 0.0 &&
                 since(node.last_message.value_or(begun)) >= params_.timeout_s) {
        ended = (node.last_message ? "no message for " : "nothing came for ") +
                seconds(params_.timeout_s) + " (" + node.status + ")";
      }
      if (!ended.empty()) {
        node.closing = true;
      }
    }
    if (on_status && status != shown) {
      on_status(status);
      shown = status;
    }
  }
  node.finish(path_);

  const std::lock_guard<std::mutex> lock(node.mutex);
  if (!node.error.empty()) {
    throw InputError(path_ + ": cannot write the bag (" + node.error + "); " +
                     std::to_string(node.frames) + " frames recorded before");
  }
  BagRecording recording;
  recording.frames = node.frames;
  recording.messages = node.messages;
  recording.writing_s = std::chrono::duration<double>(node.write_time).count();
  recording.ended = ended;
  recording.warnings = node.warnings;
  if (node.messages > 0) {
    recording.path = path_;
    std::error_code unknown;
    const std::uintmax_t bytes = std::filesystem::file_size(path_, unknown);
    recording.bytes = unknown ? 0 : bytes;
  }
  return recording;
}

}  // namespace anchorlab::ros
