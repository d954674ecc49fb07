#pragma once

#include <string>

#include <QCommandLineParser>

#include <anchorlab/ros/anchorlab_topics.hpp>
#include <anchorlab/ros/kinect2_topics.hpp>

namespace anchorlab::app {

/// The kinect2_bridge topics of --kinect2-base and --resolution (`resolution` when not given).
/// Throws InputError for a bad one. Builds with ROS only.
ros::Kinect2Topics kinect2TopicsFrom(const QCommandLineParser& parser,
                                     const std::string& resolution);

/// The `anchorlab ros` node's topics under `ns`; InputError unless it starts with '/'.
ros::AnchorlabTopics nodeTopicsFrom(const std::string& ns);

}  // namespace anchorlab::app
