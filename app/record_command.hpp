#pragma once

#include <QStringList>

namespace anchorlab::app {

/// `anchorlab record --scenario NAME|FILE [--seed S] [--camera sd|qhd] --out DIR [--frames N |
/// --duration S] [--force]`: renders a scenario and writes it as a recorded sequence
/// (cloud::PcdSequenceWriter), which PCL's tools and cloud::PcdSequenceSource read.
/// `anchorlab record --ros --out OUT.bag [--frames N | --duration S] [--ros-timeout S]
/// [--kinect2-base B] [--resolution R]`: records the live kinect2_bridge topics to a rosbag
/// instead (recordRosBag).
int recordCommand(const QStringList& arguments);

}  // namespace anchorlab::app
