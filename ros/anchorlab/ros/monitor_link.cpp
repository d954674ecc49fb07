#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <random>
#include <thread>

#include <boost/function.hpp>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/String.h>

#include <anchorlab/common/error.hpp>
#include <anchorlab/pipeline/snapshot_json.hpp>
#include <anchorlab/ros/anchor_markers.hpp>
#include <anchorlab/ros/monitor_link.hpp>
#include <anchorlab/ros/ros_process.hpp>
#include <anchorlab/ros/ros_topic_source.hpp>

namespace anchorlab::ros {
namespace {

using Clock = std::chrono::steady_clock;

/// Frames of the camera kept for pairing: at 15 Hz, about half a second.
constexpr std::size_t kKeptFrames = 8;
constexpr std::size_t kKeptParticles = 16;

std::string randomClient() {
  std::random_device device;
  return "monitor-" + std::to_string(::getpid()) + "-" + std::to_string(device() % 100000);
}

}  // namespace

struct MonitorLink::State {
  AnchorlabTopics node;
  double pairing_wait_s = 0.5;
  std::string client = randomClient();
  std::unique_ptr<RosTopicSource> camera;
  std::unique_ptr<::ros::NodeHandle> handle;
  ::ros::Subscriber snapshots_sub;
  ::ros::Subscriber particles_sub;
  ::ros::Subscriber replies_sub;
  ::ros::Publisher requests_pub;
  std::thread images;
  std::atomic<bool> stopping{false};

  struct Pending {
    std::shared_ptr<pipeline::Snapshot> snapshot;
    ::ros::Time stamp;
    Clock::time_point arrived;
  };

  mutable std::mutex mutex;
  std::condition_variable replied;
  std::deque<Pending> pending;
  std::map<::ros::Time, sensor_msgs::PointCloud2::ConstPtr> particles;
  std::map<::ros::Time, sensing::RgbdFrame> frames;
  std::map<std::uint64_t, pipeline::AnnotationReply> replies;
  std::vector<std::string> warnings;
  std::uint64_t next_id = 1;
  int subscribed_for = -1;
  std::size_t received = 0;

  void subscribe() {
    {
      // Drop the old registrations first: roscpp reuses a topic's existing subscription or
      // publication without telling the (new) master about it.
      const std::lock_guard<std::mutex> lock(mutex);
      snapshots_sub = {};
      particles_sub = {};
      replies_sub = {};
      requests_pub = {};
    }
    ::ros::NodeHandle& nh = *handle;
    // Explicit boost::functions (RosTopicSource says why).
    const boost::function<void(const std_msgs::String::ConstPtr&)> on_snapshot =
        [this](const std_msgs::String::ConstPtr& m) { onSnapshot(*m); };
    const boost::function<void(const sensor_msgs::PointCloud2::ConstPtr&)> on_particles =
        [this](const sensor_msgs::PointCloud2::ConstPtr& m) {
          const std::lock_guard<std::mutex> lock(mutex);
          particles[m->header.stamp] = m;
          while (particles.size() > kKeptParticles) {
            particles.erase(particles.begin());
          }
        };
    const boost::function<void(const std_msgs::String::ConstPtr&)> on_reply =
        [this](const std_msgs::String::ConstPtr& m) { onReply(*m); };
    ::ros::Subscriber snapshots = nh.subscribe<std_msgs::String>(node.snapshot(), 16, on_snapshot);
    ::ros::Subscriber clouds =
        nh.subscribe<sensor_msgs::PointCloud2>(node.particles(), 16, on_particles);
    ::ros::Subscriber replies_of_node = nh.subscribe<std_msgs::String>(node.reply(), 16, on_reply);
    ::ros::Publisher requests = nh.advertise<std_msgs::String>(node.request(), 16);
    const std::lock_guard<std::mutex> lock(mutex);
    snapshots_sub = std::move(snapshots);
    particles_sub = std::move(clouds);
    replies_sub = std::move(replies_of_node);
    requests_pub = std::move(requests);
  }

  void onSnapshot(const std_msgs::String& message) {
    try {
      const nlohmann::json document = nlohmann::json::parse(message.data);
      auto snapshot = std::make_shared<pipeline::Snapshot>(
          pipeline::snapshotFromJson(document, node.snapshot()));
      const ::ros::Time stamp(document.at("stamp").at("sec").get<std::uint32_t>(),
                              document.at("stamp").at("nsec").get<std::uint32_t>());
      const std::lock_guard<std::mutex> lock(mutex);
      pending.push_back({std::move(snapshot), stamp, Clock::now()});
      ++received;
    } catch (const std::exception& e) {
      const std::lock_guard<std::mutex> lock(mutex);
      warnings.push_back(node.snapshot() + ": " + e.what());
    }
  }

  void onReply(const std_msgs::String& message) {
    try {
      pipeline::AnnotationReply reply =
          pipeline::replyFromJson(nlohmann::json::parse(message.data), node.reply());
      if (reply.client != client) {
        return;  // another monitor's
      }
      const std::lock_guard<std::mutex> lock(mutex);
      replies[reply.id] = std::move(reply);
      replied.notify_all();
    } catch (const std::exception& e) {
      const std::lock_guard<std::mutex> lock(mutex);
      warnings.push_back(node.reply() + ": " + e.what());
    }
  }

  /// The camera's frames, kept by stamp; and subscribing again after a master restart, which
  /// the camera source notices first.
  void readImages() {
    while (!stopping) {
      const int subscriptions = camera->subscriptions();
      if (subscriptions != subscribed_for && subscriptions > 0) {
        subscribe();
        subscribed_for = subscriptions;
      }
      if (!camera->waitForFrame(0.1)) {
        continue;
      }
      sensing::RgbdFrame frame;
      if (!camera->next(frame) || !camera->lastStamp()) {
        continue;
      }
      const std::lock_guard<std::mutex> lock(mutex);
      frames[*camera->lastStamp()] = std::move(frame);
      while (frames.size() > kKeptFrames) {
        frames.erase(frames.begin());
      }
    }
  }

  /// `pending`'s snapshot with what came for its stamp; `mutex` held.
  std::shared_ptr<const pipeline::Snapshot> complete(Pending& item) {
    pipeline::Snapshot& snapshot = *item.snapshot;
    const auto cloud = particles.find(item.stamp);
    if (cloud != particles.end()) {
      try {
        addParticles(snapshot, *cloud->second, node.particles());
      } catch (const InputError& e) {
        warnings.emplace_back(e.what());
      }
    }
    const auto frame = frames.find(item.stamp);
    if (frame != frames.end()) {
      sensing::RgbdFrame& rgbd = frame->second;
      auto view = std::make_shared<pipeline::FrameView>();
      if (snapshot.view) {
        // The node's pose and target frame, so the cloud lands where its anchors are.
        rgbd.camera_to_target = snapshot.view->camera_to_target;
        rgbd.target_frame = snapshot.view->target_frame;
      }
      *view = pipeline::makeFrameView(rgbd);
      if (snapshot.view) {
        view->outlines = snapshot.view->outlines;
        view->table_xy = snapshot.view->table_xy;
      }
      snapshot.view = std::move(view);
    }
    return item.snapshot;
  }

  bool hasParticles(const Pending& item) const {
    for (const pipeline::AnchorSummary& anchor : item.snapshot->anchors) {
      if (anchor.belief && anchor.belief->particle_count > 0) {
        return particles.count(item.stamp) > 0;
      }
    }
    return true;
  }
};

MonitorLink::MonitorLink(AnchorlabTopics node, Kinect2Topics camera, double pairing_wait_s)
    : state_(std::make_unique<State>()) {
  initRosOnce();
  state_->node = std::move(node);
  state_->pairing_wait_s = pairing_wait_s;
  // The camera source starts the process's node, its spinner and its master watchdog.
  state_->camera = std::make_unique<RosTopicSource>(std::move(camera));
  state_->handle = std::make_unique<::ros::NodeHandle>();
  state_->images = std::thread([state = state_.get()] { state->readImages(); });
}

MonitorLink::~MonitorLink() {
  state_->stopping = true;
  state_->camera->stop();
  if (state_->images.joinable()) {
    state_->images.join();
  }
}

std::string MonitorLink::name() const {
  return "ros:" + state_->node.ns;
}

std::string MonitorLink::status() const {
  const std::lock_guard<std::mutex> lock(state_->mutex);
  if (!::ros::master::check()) {
    return "waiting for the ROS master at " + ::ros::master::getURI();
  }
  if (state_->received == 0) {
    return "waiting for " + state_->node.snapshot() +
           (state_->snapshots_sub.getNumPublishers() == 0 ? " (no publisher)" : "");
  }
  return "receiving";
}

std::vector<std::shared_ptr<const pipeline::Snapshot>> MonitorLink::takeSnapshots() {
  std::vector<std::shared_ptr<const pipeline::Snapshot>> done;
  const std::lock_guard<std::mutex> lock(state_->mutex);
  const Clock::time_point now = Clock::now();
  // In order: a snapshot still waiting for its particles or images holds back later ones.
  while (!state_->pending.empty()) {
    State::Pending& front = state_->pending.front();
    const bool waited_enough =
        std::chrono::duration<double>(now - front.arrived).count() >= state_->pairing_wait_s;
    const bool paired = state_->hasParticles(front) && state_->frames.count(front.stamp) > 0;
    if (!paired && !waited_enough) {
      break;
    }
    done.push_back(state_->complete(front));
    state_->pending.pop_front();
  }
  return done;
}

std::vector<std::string> MonitorLink::takeWarnings() {
  std::vector<std::string> taken;
  const std::lock_guard<std::mutex> lock(state_->mutex);
  taken.swap(state_->warnings);
  return taken;
}

pipeline::AnnotationReply MonitorLink::ask(pipeline::AnnotationRequest request, double timeout_s) {
  const Clock::time_point deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                        std::chrono::duration<double>(timeout_s));
  std::unique_lock<std::mutex> lock(state_->mutex);
  request.client = state_->client;
  request.id = state_->next_id++;
  // A request published before the node's subscriber connected would be lost, and so would a
  // reply published before ours connected (after a master restart the two connect apart).
  while (!state_->requests_pub || state_->requests_pub.getNumSubscribers() == 0 ||
         !state_->replies_sub || state_->replies_sub.getNumPublishers() == 0) {
    if (Clock::now() >= deadline) {
      throw InputError(name() + ": no anchorlab node listens on " + state_->node.request() +
                       " (is `anchorlab ros` running?)");
    }
    lock.unlock();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    lock.lock();
  }
  std_msgs::String message;
  message.data = pipeline::requestJson(request).dump();
  state_->requests_pub.publish(message);
  const bool answered = state_->replied.wait_until(
      lock, deadline, [&] { return state_->replies.count(request.id) > 0; });
  if (!answered) {
    throw InputError(name() + ": no reply to '" + request.op + "' from the anchorlab node on " +
                     state_->node.request() + " within " + std::to_string(timeout_s) +
                     " s (is `anchorlab ros` running?)");
  }
  pipeline::AnnotationReply reply = std::move(state_->replies[request.id]);
  state_->replies.erase(request.id);
  return reply;
}

}  // namespace anchorlab::ros
