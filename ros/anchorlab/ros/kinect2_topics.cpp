#include <anchorlab/common/error.hpp>
#include <anchorlab/ros/kinect2_topics.hpp>

namespace anchorlab::ros {

void Kinect2Topics::check() const {
  if (resolution != "sd" && resolution != "qhd" && resolution != "hd") {
    throw InputError("kinect2 resolution: expected sd, qhd or hd, got '" + resolution + "'");
  }
  if (base.empty() || base.front() != '/') {
    throw InputError("kinect2 topic base: expected an absolute name such as /kinect2, got '" +
                     base + "'");
  }
}

}  // namespace anchorlab::ros
