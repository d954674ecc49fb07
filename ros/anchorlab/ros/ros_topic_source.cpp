#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>

#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <anchorlab/common/error.hpp>
#include <anchorlab/ros/camera_pose.hpp>
#include <anchorlab/ros/kinect2_messages.hpp>
#include <anchorlab/ros/ros_process.hpp>
#include <anchorlab/ros/ros_topic_source.hpp>
#include <anchorlab/ros/stamp_synchronizer.hpp>

namespace anchorlab::ros {
namespace {

// Messages roscpp keeps per camera topic until the spinner takes them. A frame is four messages
// on four connections, and a player or driver that falls behind, or a spinner that does, makes
// a burst: with 2, a burst of three frames or more loses some topics' messages of the older
// frames, and those stamps never complete. Seen in the suite under a second build: a window's
// node, with a six-frame bag playing on a loop, warned on each pass that the first five stamps
// lacked messages and had only the sixth; once, the behind-consumer test counted fewer than 5 of
// 6 frames skipped. The synchroniser and setKeptFrames decide which frames are kept; this only
// has to hold a burst: 6 frames, 0.2 s of a 30 Hz camera (about 100 MB of qHD clouds at worst,
// and only while the spinner is behind).
constexpr std::uint32_t kCameraQueue = 6;

}  // namespace

struct RosTopicSource::Node {
  explicit Node(Kinect2Topics wanted) : topics(std::move(wanted)) {}

  Kinect2Topics topics;
  std::unique_ptr<::ros::NodeHandle> handle;
  std::thread spinner;
  std::vector<::ros::Subscriber> subscribers;
  std::thread watchdog;
  std::atomic<bool> stopping{false};

  mutable std::mutex mutex;
  std::condition_variable arrived;
  StampSynchronizer sync;
  std::deque<Kinect2Set> ready;
  std::vector<std::string> warnings;
  std::string status = "starting";
  int subscriptions = 0;
  bool stopped = false;
  /// Stamps of the first and the last frame handed out (next() thread only).
  std::optional<::ros::Time> first_stamp;
  std::optional<::ros::Time> last_stamp;

  int received = 0;
  /// The camera's pose, when /tf_static has it.
  CameraPoses poses;
  std::size_t kept_frames = 2;
  std::size_t dropped = 0;
  std::size_t dropped_total = 0;
  std::optional<std::chrono::steady_clock::time_point> last_drop_report;

  void keep(const std::optional<Kinect2Set>& done) {
    ++received;
    // Called on the spinner thread with `mutex` held.
    for (const std::string& w : sync.takeWarnings()) {
      warnings.push_back(topics.points() + ": " + w);
    }
    if (!done) {
      return;
    }
    ready.push_back(*done);
    while (ready.size() > kept_frames) {
      ready.pop_front();
      ++dropped;
      ++dropped_total;
    }
    // A consumer slower than the camera drops frames all the time: said once, then every 10 s
    // with the count, not once per frame.
    const auto now = std::chrono::steady_clock::now();
    if (dropped > 0 && (!last_drop_report || now - *last_drop_report >= std::chrono::seconds(10))) {
      warnings.push_back(topics.points() + ": " + std::to_string(dropped) +
                         " frame(s) dropped: frames come faster than they are processed");
      dropped = 0;
      last_drop_report = now;
    }
    status = "receiving";
    arrived.notify_all();
  }

  void subscribe() {
    subscribers.clear();
    ::ros::NodeHandle& nh = *handle;
    // Explicit boost::functions: given a lambda, roscpp's subscribe overloads pick one that
    // registers but never delivers (seen here: 0 messages with a publisher connected).
    const boost::function<void(const sensor_msgs::PointCloud2::ConstPtr&)> on_points =
        [this](const sensor_msgs::PointCloud2::ConstPtr& m) {
          const std::lock_guard<std::mutex> lock(mutex);
          keep(sync.add(m));
        };
    const boost::function<void(const sensor_msgs::Image::ConstPtr&)> on_color =
        [this](const sensor_msgs::Image::ConstPtr& m) {
          const std::lock_guard<std::mutex> lock(mutex);
          keep(sync.addColor(m));
        };
    const boost::function<void(const sensor_msgs::Image::ConstPtr&)> on_depth =
        [this](const sensor_msgs::Image::ConstPtr& m) {
          const std::lock_guard<std::mutex> lock(mutex);
          keep(sync.addDepth(m));
        };
    const boost::function<void(const sensor_msgs::CameraInfo::ConstPtr&)> on_info =
        [this](const sensor_msgs::CameraInfo::ConstPtr& m) {
          const std::lock_guard<std::mutex> lock(mutex);
          keep(sync.add(m));
        };
    subscribers.push_back(
        nh.subscribe<sensor_msgs::PointCloud2>(topics.points(), kCameraQueue, on_points));
    subscribers.push_back(nh.subscribe<sensor_msgs::Image>(topics.color(), kCameraQueue, on_color));
    subscribers.push_back(nh.subscribe<sensor_msgs::Image>(topics.depth(), kCameraQueue, on_depth));
    subscribers.push_back(
        nh.subscribe<sensor_msgs::CameraInfo>(topics.cameraInfo(), kCameraQueue, on_info));
    // Latched: a subscriber gets the pose whenever it comes.
    const boost::function<void(const tf2_msgs::TFMessage::ConstPtr&)> on_pose =
        [this](const tf2_msgs::TFMessage::ConstPtr& m) {
          const std::lock_guard<std::mutex> lock(mutex);
          addCameraPoses(*m, poses);
        };
    subscribers.push_back(nh.subscribe<tf2_msgs::TFMessage>(Kinect2Topics::kTfStatic, 8, on_pose));
    const std::lock_guard<std::mutex> lock(mutex);
    ++subscriptions;
  }

  /// Twice a second: is the master there? Subscribes when it (re)appears, so a restarted
  /// master learns of this node again; says what is missing.
  void watch() {
    watchMaster(
        stopping, [this] { subscribe(); },
        [this](bool up) {
          const std::lock_guard<std::mutex> lock(mutex);
          if (!up) {
            status = "waiting for the ROS master at " + ::ros::master::getURI();
          } else if (ready.empty() && status != "receiving") {
            status = subscribers.empty() || subscribers.front().getNumPublishers() == 0
                         ? "waiting for " + topics.points() + " (no publisher)"
                         : "waiting for a complete frame on " + topics.points() + " (" +
                               std::to_string(received) + " messages)";
          }
        });
  }
};

RosTopicSource::RosTopicSource(Kinect2Topics topics) : topics_(std::move(topics)) {
  topics_.check();
  initRosOnce();
  node_ = std::make_unique<Node>(topics_);
  // Short master timeouts: the watchdog polls instead of roscpp retrying for ever.
  ::ros::master::setRetryTimeout(::ros::WallDuration(0.5));
  node_->handle = std::make_unique<::ros::NodeHandle>();
  // The callbacks run here: the node's global queue, served until the source goes.
  node_->spinner = std::thread([node = node_.get()] {
    while (!node->stopping) {
      ::ros::getGlobalCallbackQueue()->callAvailable(::ros::WallDuration(0.1));
    }
  });
  node_->watchdog = std::thread([node = node_.get()] { node->watch(); });
}

RosTopicSource::~RosTopicSource() {
  stop();
  node_->stopping = true;
  if (node_->watchdog.joinable()) {
    node_->watchdog.join();
  }
  if (node_->spinner.joinable()) {
    node_->spinner.join();
  }
  node_->subscribers.clear();
}

void RosTopicSource::stop() {
  const std::lock_guard<std::mutex> lock(node_->mutex);
  node_->stopped = true;
  node_->arrived.notify_all();
}

std::string RosTopicSource::status() const {
  const std::lock_guard<std::mutex> lock(node_->mutex);
  return node_->status;
}

int RosTopicSource::subscriptions() const {
  const std::lock_guard<std::mutex> lock(node_->mutex);
  return node_->subscriptions;
}

bool RosTopicSource::waitForFrame(double wait_s) {
  std::unique_lock<std::mutex> lock(node_->mutex);
  return node_->arrived.wait_for(lock, std::chrono::duration<double>(wait_s), [this] {
    return node_->stopped || !node_->ready.empty();
  }) && !node_->stopped;
}

void RosTopicSource::setKeptFrames(std::size_t count) {
  const std::lock_guard<std::mutex> lock(node_->mutex);
  node_->kept_frames = std::max<std::size_t>(1, count);
}

void RosTopicSource::dropPending() {
  const std::lock_guard<std::mutex> lock(node_->mutex);
  node_->ready.clear();
}

std::size_t RosTopicSource::skippedFrames() const {
  const std::lock_guard<std::mutex> lock(node_->mutex);
  return node_->dropped_total;
}

std::optional<::ros::Time> RosTopicSource::lastStamp() const {
  return node_->last_stamp;
}

const std::string& RosTopicSource::lastFrameId() const {
  return last_frame_id_;
}

bool RosTopicSource::next(sensing::RgbdFrame& frame) {
  warnings_.clear();
  while (true) {
    std::unique_lock<std::mutex> lock(node_->mutex);
    const auto ready = [this] { return node_->stopped || !node_->ready.empty(); };
    if (timeout_s_ > 0.0) {
      if (!node_->arrived.wait_for(lock, std::chrono::duration<double>(timeout_s_), ready)) {
        warnings_.insert(warnings_.end(), node_->warnings.begin(), node_->warnings.end());
        node_->warnings.clear();
        warnings_.push_back(name() + ": " + node_->status + " (gave up after " +
                            std::to_string(timeout_s_) + " s)");
        return false;
      }
    } else {
      node_->arrived.wait(lock, ready);
    }
    warnings_.insert(warnings_.end(), node_->warnings.begin(), node_->warnings.end());
    node_->warnings.clear();
    if (node_->stopped) {
      return false;
    }
    const Kinect2Set set = node_->ready.front();
    node_->ready.pop_front();
    lock.unlock();
    const ::ros::Time stamp = set.points->header.stamp;
    if (node_->last_stamp && stamp <= *node_->last_stamp) {
      // A replayed bag starting over, or a camera clock that jumped: stream time never goes
      // back.
      warnings_.push_back(name() + ": stamp " + stampText(stamp) + " is not after " +
                          stampText(*node_->last_stamp) + "; frame skipped");
      continue;
    }
    if (!node_->first_stamp) {
      node_->first_stamp = stamp;
    }
    try {
      frame = fromMessages(*set.points, *set.color, *set.depth, *set.info,
                           (stamp - *node_->first_stamp).toSec(),
                           name() + ": stamp " + stampText(stamp));
      node_->last_stamp = stamp;
      last_frame_id_ = set.points->header.frame_id;
      const std::lock_guard<std::mutex> pose_lock(node_->mutex);
      applyCameraPose(node_->poses, last_frame_id_, frame);
      return true;
    } catch (const InputError& e) {
      warnings_.push_back(std::string(e.what()) + "; frame skipped");
    }
  }
}

}  // namespace anchorlab::ros
