#include <cstdint>
#include <optional>
#include <vector>
#include <set>

#include <geometry_msgs/TransformStamped.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_msgs/TFMessage.h>

#include <anchorlab/common/error.hpp>
#include <anchorlab/ros/camera_pose.hpp>
#include <anchorlab/ros/kinect2_messages.hpp>
#include <anchorlab/ros/bag_structure.hpp>
#include <anchorlab/ros/message_layout.hpp>
#include <anchorlab/ros/rosbag_source.hpp>
#include <anchorlab/ros/stamp_synchronizer.hpp>

namespace anchorlab::ros {

namespace {

// The message, after its bytes were checked against its layout (message_layout): roscpp's
// deserializer trusts array lengths. Null for a message of another type, as instantiate().
// Throws InputError for a damaged one.
template <typename Message>
boost::shared_ptr<Message> checkedInstance(const rosbag::MessageInstance& m, MessageLayout layout) {
  if (!m.isType<Message>()) {
    return nullptr;
  }
  std::vector<std::uint8_t> bytes(m.size());
  ::ros::serialization::OStream stream(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  m.write(stream);
  if (const std::string problem = messageLayoutProblem(layout, bytes.data(), bytes.size());
      !problem.empty()) {
    throw InputError("a damaged message (" + problem + ")");
  }
  return m.instantiate<Message>();
}

}  // namespace


struct RosbagSource::Playback {
  rosbag::Bag bag;
  std::unique_ptr<rosbag::View> view;
  rosbag::View::iterator next;
  StampSynchronizer sync;
  std::optional<::ros::Time> first_stamp;
  /// The camera pose from /tf_static.
  CameraPoses poses;
};

RosbagSource::RosbagSource(std::string path, Kinect2Topics topics)
    : path_(std::move(path)), topics_(std::move(topics)) {
  topics_.check();
  // rosbag_storage trusts a bag's lengths; a damaged one is refused before it reads it.
  if (const std::string problem = bagStructureProblem(path_); !problem.empty()) {
    throw InputError(path_ + ": not a readable rosbag (" + problem + ")");
  }
  rewind();
  rosbag::View clouds(playback_->bag, rosbag::TopicQuery(topics_.points()));
  cloud_count_ = clouds.size();
  const std::vector<std::string> wanted = {topics_.points(), topics_.color(), topics_.depth(),
                                           topics_.cameraInfo()};
  std::set<std::string> present;
  rosbag::View all(playback_->bag);
  for (const rosbag::ConnectionInfo* connection : all.getConnections()) {
    present.insert(connection->topic);
  }
  std::string missing;
  for (const std::string& topic : wanted) {
    if (present.count(topic) == 0) {
      missing += (missing.empty() ? "" : ", ") + topic;
    }
  }
  if (!missing.empty()) {
    std::string held;
    for (const std::string& topic : present) {
      held += (held.empty() ? "" : ", ") + topic;
    }
    throw InputError(path_ + ": no " + missing + " in the bag (it holds " +
                     (held.empty() ? std::string("no topics") : held) +
                     "); record kinect2_bridge's topics for resolution " + topics_.resolution);
  }
}

RosbagSource::~RosbagSource() = default;

void RosbagSource::rewind() {
  playback_ = std::make_unique<Playback>();
  try {
    playback_->bag.open(path_, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw InputError(path_ + ": not a readable rosbag (" + e.what() + ")");
  }
  // The camera's pose first: it holds for every frame.
  rosbag::View tf(playback_->bag, rosbag::TopicQuery(Kinect2Topics::kTfStatic));
  for (const rosbag::MessageInstance& m : tf) {
    try {
      if (const auto message = checkedInstance<tf2_msgs::TFMessage>(m, MessageLayout::kTfMessage)) {
        addCameraPoses(*message, playback_->poses);
      }
    } catch (const std::exception& e) {
      warnings_.push_back(path_ + ": " + std::string(Kinect2Topics::kTfStatic) +
                          ": unreadable message skipped (" + e.what() + ")");
    }
  }
  playback_->view = std::make_unique<rosbag::View>(
      playback_->bag, rosbag::TopicQuery({topics_.points(), topics_.color(), topics_.depth(),
                                          topics_.cameraInfo()}));
  playback_->next = playback_->view->begin();
}

bool RosbagSource::next(sensing::RgbdFrame& frame) {
  warnings_.clear();
  Playback& p = *playback_;
  while (p.next != p.view->end()) {
    const rosbag::MessageInstance& m = *p.next;
    std::optional<Kinect2Set> done;
    try {
      if (m.getTopic() == topics_.points()) {
        if (const auto message = checkedInstance<sensor_msgs::PointCloud2>(m, MessageLayout::kPointCloud2)) {
          done = p.sync.add(message);
        }
      } else if (m.getTopic() == topics_.cameraInfo()) {
        if (const auto message = checkedInstance<sensor_msgs::CameraInfo>(m, MessageLayout::kCameraInfo)) {
          done = p.sync.add(message);
        }
      } else if (const auto message = checkedInstance<sensor_msgs::Image>(m, MessageLayout::kImage)) {
        done =
            m.getTopic() == topics_.color() ? p.sync.addColor(message) : p.sync.addDepth(message);
      }
    } catch (const std::exception& e) {
      warnings_.push_back(path_ + ": " + m.getTopic() + ": unreadable message skipped (" +
                          e.what() + ")");
    }
    ++p.next;
    for (const std::string& warning : p.sync.takeWarnings()) {
      warnings_.push_back(path_ + ": " + warning);
    }
    if (!done) {
      continue;
    }
    const ::ros::Time stamp = done->points->header.stamp;
    if (!p.first_stamp) {
      p.first_stamp = stamp;
    }
    try {
      frame = fromMessages(*done->points, *done->color, *done->depth, *done->info,
                           (stamp - *p.first_stamp).toSec(), path_ + ": stamp " + stampText(stamp));
    } catch (const InputError& e) {
      warnings_.push_back(std::string(e.what()) + "; frame skipped");
      continue;
    }
    applyCameraPose(p.poses, done->points->header.frame_id, frame);
    return true;
  }
  return false;
}

}  // namespace anchorlab::ros
