#include <cmath>
#include <cstring>
#include <limits>

#include <opencv2/imgproc.hpp>

#include <anchorlab/common/error.hpp>
#include <anchorlab/ros/kinect2_messages.hpp>

namespace anchorlab::ros {
namespace {

constexpr std::uint32_t kPointStep = 32;  // x y z pad rgb pad…, as PCL's PointXYZRGB

sensor_msgs::PointField field(const std::string& name, std::uint32_t offset) {
  sensor_msgs::PointField f;
  f.name = name;
  f.offset = offset;
  f.datatype = sensor_msgs::PointField::FLOAT32;
  f.count = 1;
  return f;
}

std_msgs::Header header(const ::ros::Time& stamp, const std::string& frame_id) {
  std_msgs::Header h;
  h.stamp = stamp;
  h.frame_id = frame_id;
  return h;
}

sensor_msgs::Image imageMessage(const cv::Mat& image, const std::string& encoding,
                                const std_msgs::Header& h) {
  sensor_msgs::Image message;
  message.header = h;
  message.height = static_cast<std::uint32_t>(image.rows);
  message.width = static_cast<std::uint32_t>(image.cols);
  message.encoding = encoding;
  message.is_bigendian = 0;
  message.step = static_cast<std::uint32_t>(image.cols * image.elemSize());
  message.data.resize(static_cast<std::size_t>(message.step) * message.height);
  for (int v = 0; v < image.rows; ++v) {
    std::memcpy(&message.data[static_cast<std::size_t>(v) * message.step], image.ptr(v),
                message.step);
  }
  return message;
}

/// The image's pixels as a Mat of `type`, checking the step and length against the header.
cv::Mat imageOf(const sensor_msgs::Image& message, int type, const std::string& what,
                const std::string& source) {
  const std::size_t row_bytes = message.width * CV_ELEM_SIZE(type);
  if (message.step < row_bytes ||
      message.data.size() < static_cast<std::size_t>(message.step) * message.height) {
    throw InputError(source + ": " + what + ": " + std::to_string(message.data.size()) +
                     " bytes is shorter than its " + std::to_string(message.height) + " rows of " +
                     std::to_string(message.step));
  }
  if (message.is_bigendian && CV_ELEM_SIZE1(type) > 1) {
    throw InputError(source + ": " + what + ": big-endian images are not supported");
  }
  cv::Mat view(static_cast<int>(message.height), static_cast<int>(message.width), type,
               const_cast<std::uint8_t*>(message.data.data()), message.step);
  return view.clone();
}

const sensor_msgs::PointField* findField(const sensor_msgs::PointCloud2& cloud,
                                         const std::string& name) {
  for (const sensor_msgs::PointField& f : cloud.fields) {
    if (f.name == name) {
      return &f;
    }
  }
  return nullptr;
}

}  // namespace

Kinect2Messages toMessages(const sensing::RgbdFrame& frame, const ::ros::Time& stamp,
                           const std::string& frame_id) {
  const std_msgs::Header h = header(stamp, frame_id);
  Kinect2Messages messages;
  messages.color = imageMessage(frame.bgr, "bgr8", h);
  messages.depth = imageMessage(frame.depth_mm, "16UC1", h);

  sensor_msgs::PointCloud2& cloud = messages.points;
  cloud.header = h;
  cloud.height = static_cast<std::uint32_t>(frame.points.rows);
  cloud.width = static_cast<std::uint32_t>(frame.points.cols);
  cloud.fields = {field("x", 0), field("y", 4), field("z", 8), field("rgb", 16)};
  cloud.is_bigendian = false;
  cloud.point_step = kPointStep;
  cloud.row_step = kPointStep * cloud.width;
  cloud.is_dense = false;
  cloud.data.assign(static_cast<std::size_t>(cloud.row_step) * cloud.height, 0);
  for (int v = 0; v < frame.points.rows; ++v) {
    const auto* points = frame.points.ptr<cv::Vec3f>(v);
    const auto* colours = frame.bgr.ptr<cv::Vec3b>(v);
    for (int u = 0; u < frame.points.cols; ++u) {
      std::uint8_t* out = &cloud.data[v * cloud.row_step + u * kPointStep];
      std::memcpy(out, &points[u][0], 3 * sizeof(float));
      // PCL's packed rgb: B, G, R, 0 in memory (little endian).
      const std::uint8_t bgra[4] = {colours[u][0], colours[u][1], colours[u][2], 0};
      std::memcpy(out + 16, bgra, 4);
    }
  }

  sensor_msgs::CameraInfo& info = messages.info;
  info.header = h;
  info.width = static_cast<std::uint32_t>(frame.intrinsics.width);
  info.height = static_cast<std::uint32_t>(frame.intrinsics.height);
  info.distortion_model = "plumb_bob";
  info.D = {0.0, 0.0, 0.0, 0.0, 0.0};  // rectified images
  const auto& k = frame.intrinsics;
  info.K = {k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0};
  info.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  info.P = {k.fx, 0.0, k.cx, 0.0, 0.0, k.fy, k.cy, 0.0, 0.0, 0.0, 1.0, 0.0};
  return messages;
}

sensing::RgbdFrame fromMessages(const sensor_msgs::PointCloud2& points,
                                const sensor_msgs::Image& color, const sensor_msgs::Image& depth,
                                const sensor_msgs::CameraInfo& info, double time_s,
                                const std::string& source) {
  if (points.height <= 1) {
    throw InputError(source + ": " + "points: the cloud is unorganized (height " +
                     std::to_string(points.height) +
                     "); kinect2_bridge publishes organized "
                     "clouds");
  }
  const std::uint32_t width = points.width;
  const std::uint32_t height = points.height;
  const auto sizeText = [](std::uint32_t w, std::uint32_t h) {
    return std::to_string(w) + " × " + std::to_string(h);
  };
  for (const auto& [what, w, h] : {std::tuple<const char*, std::uint32_t, std::uint32_t>{
                                       "image_color_rect", color.width, color.height},
                                   {"image_depth_rect", depth.width, depth.height},
                                   {"camera_info", info.width, info.height}}) {
    if (w != width || h != height) {
      throw InputError(source + ": " + what + " is " + sizeText(w, h) + " but the cloud is " +
                       sizeText(width, height));
    }
  }
  const sensor_msgs::PointField* x = findField(points, "x");
  const sensor_msgs::PointField* y = findField(points, "y");
  const sensor_msgs::PointField* z = findField(points, "z");
  for (const sensor_msgs::PointField* f : {x, y, z}) {
    if (f == nullptr || f->datatype != sensor_msgs::PointField::FLOAT32) {
      throw InputError(source + ": points: expected float32 fields x, y and z");
    }
  }
  if (points.is_bigendian) {
    throw InputError(source + ": points: big-endian clouds are not supported");
  }
  if (points.point_step < 12 || points.row_step < points.point_step * width ||
      points.data.size() < static_cast<std::size_t>(points.row_step) * height ||
      std::max({x->offset, y->offset, z->offset}) + 4 > points.point_step) {
    throw InputError(source + ": points: " + std::to_string(points.data.size()) +
                     " bytes do not hold " + sizeText(width, height) + " points of " +
                     std::to_string(points.point_step) + " bytes");
  }

  sensing::RgbdFrame frame;
  frame.time_s = time_s;
  frame.target_frame = "camera";
  if (color.encoding == "bgr8" || color.encoding == "rgb8") {
    frame.bgr = imageOf(color, CV_8UC3, "image_color_rect", source);
    if (color.encoding == "rgb8") {
      cv::cvtColor(frame.bgr, frame.bgr, cv::COLOR_RGB2BGR);
    }
  } else {
    throw InputError(source + ": image_color_rect: encoding '" + color.encoding +
                     "', expected bgr8 or rgb8");
  }
  if (depth.encoding != "16UC1" && depth.encoding != "mono16") {
    throw InputError(source + ": image_depth_rect: encoding '" + depth.encoding +
                     "', expected 16UC1 (millimetres)");
  }
  frame.depth_mm = imageOf(depth, CV_16UC1, "image_depth_rect", source);

  frame.points.create(static_cast<int>(height), static_cast<int>(width), CV_32FC3);
  for (std::uint32_t v = 0; v < height; ++v) {
    auto* row = frame.points.ptr<cv::Vec3f>(static_cast<int>(v));
    for (std::uint32_t u = 0; u < width; ++u) {
      const std::uint8_t* p = &points.data[v * points.row_step + u * points.point_step];
      float xyz[3];
      std::memcpy(&xyz[0], p + x->offset, 4);
      std::memcpy(&xyz[1], p + y->offset, 4);
      std::memcpy(&xyz[2], p + z->offset, 4);
      const bool valid = std::isfinite(xyz[0]) && std::isfinite(xyz[1]) && std::isfinite(xyz[2]);
      const float nan = std::numeric_limits<float>::quiet_NaN();
      row[u] = valid ? cv::Vec3f(xyz[0], xyz[1], xyz[2]) : cv::Vec3f(nan, nan, nan);
    }
  }

  frame.intrinsics.width = static_cast<int>(info.width);
  frame.intrinsics.height = static_cast<int>(info.height);
  frame.intrinsics.fx = info.K[0];
  frame.intrinsics.cx = info.K[2];
  frame.intrinsics.fy = info.K[4];
  frame.intrinsics.cy = info.K[5];
  return frame;
}

}  // namespace anchorlab::ros
