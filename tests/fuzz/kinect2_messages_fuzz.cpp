// Fuzzes turning kinect2_bridge messages into a frame (ros::fromMessages), as the live source
// and bag replay do with whatever a publisher sent. roscpp has already deserialized the
// messages, so the fuzzer builds them field by field from the input: the cloud's size, fields,
// steps and data, the two images' encodings, sizes, steps and data, and the camera info. Only
// InputError may come out.
#include <algorithm>
#include <array>
#include <string>

#include <anchorlab/ros/kinect2_messages.hpp>

#include "fuzz_support.hpp"

namespace {

// Reads the input front to back; past its end every value is zero.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
  std::uint32_t number(int bytes) {
    std::uint32_t value = 0;
    for (int i = 0; i < bytes; ++i) {
      value = (value << 8) | byte();
    }
    return value;
  }
  double real() {
    std::array<std::uint8_t, 8> raw{};
    for (std::uint8_t& b : raw) {
      b = byte();
    }
    double value = 0;
    std::copy(raw.begin(), raw.end(), reinterpret_cast<std::uint8_t*>(&value));
    return value;
  }
  std::string choice(std::initializer_list<const char*> options) {
    const std::size_t pick = byte();
    return pick < options.size() ? *(options.begin() + pick) : std::string(1, char(pick));
  }
  std::vector<std::uint8_t> block() {
    const std::size_t length = std::min<std::size_t>(number(3), size_ - std::min(at_, size_));
    std::vector<std::uint8_t> out(data_ + at_, data_ + at_ + length);
    at_ += length;
    return out;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

void fillImage(Bytes& in, sensor_msgs::Image& image) {
  image.encoding = in.choice({"bgr8", "rgb8", "16UC1", "mono8", "32FC1", "bgra8"});
  image.height = in.number(2);
  image.width = in.number(2);
  image.step = in.number(3);
  image.is_bigendian = in.byte() & 1;
  image.data = in.block();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  sensor_msgs::PointCloud2 points;
  points.height = in.number(2);
  points.width = in.number(2);
  const int fields = in.byte() % 8;
  for (int i = 0; i < fields; ++i) {
    sensor_msgs::PointField field;
    field.name = in.choice({"x", "y", "z", "rgb", "rgba", "intensity"});
    field.offset = in.number(2);
    field.datatype = in.byte();
    field.count = in.number(2);
    points.fields.push_back(field);
  }
  points.is_bigendian = in.byte() & 1;
  points.point_step = in.number(2);
  points.row_step = in.number(3);
  points.is_dense = in.byte() & 1;
  points.data = in.block();
  sensor_msgs::Image color;
  sensor_msgs::Image depth;
  fillImage(in, color);
  fillImage(in, depth);
  sensor_msgs::CameraInfo info;
  info.height = in.number(2);
  info.width = in.number(2);
  for (double& k : info.K) {
    k = in.real();
  }
  anchorlab::fuzz::refusesOnlyClearly([&] {
    anchorlab::ros::fromMessages(points, color, depth, info, 0.0, "fuzz");
  });
  return 0;
}
