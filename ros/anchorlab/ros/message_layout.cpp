#include <cstring>

#include <anchorlab/ros/message_layout.hpp>

namespace anchorlab::ros {
namespace {

// Walks a serialized message; any read past the end marks it broken.
class Cursor {
 public:
  Cursor(const std::uint8_t* bytes, std::size_t size) : bytes_(bytes), size_(size) {}
  bool ok() const { return ok_; }
  bool atEnd() const { return at_ == size_; }
  void skip(std::size_t n) {
    if (!ok_ || n > size_ - at_) {
      ok_ = false;
      return;
    }
    at_ += n;
  }
  std::uint32_t u32() {
    if (!ok_ || size_ - at_ < 4) {
      ok_ = false;
      return 0;
    }
    std::uint32_t v;
    std::memcpy(&v, bytes_ + at_, 4);
    at_ += 4;
    return v;
  }
  // An array of `length` elements of at least `least` bytes each must fit in what is left.
  std::uint32_t length(std::size_t least) {
    const std::uint32_t n = u32();
    if (ok_ && std::uint64_t{n} * least > size_ - at_) {
      ok_ = false;
    }
    return ok_ ? n : 0;
  }
  void string() { skip(length(1)); }
  void header() {
    skip(12);  // seq, stamp
    string();  // frame_id
  }

 private:
  const std::uint8_t* bytes_;
  std::size_t size_;
  std::size_t at_ = 0;
  bool ok_ = true;
};

void pointCloud2(Cursor& c) {
  c.header();
  c.skip(8);  // height, width
  for (std::uint32_t i = 0, n = c.length(13); c.ok() && i < n; ++i) {
    c.string();  // name
    c.skip(9);   // offset, datatype, count
  }
  c.skip(9);                   // is_bigendian, point_step, row_step
  c.skip(c.length(1));         // data
  c.skip(1);                   // is_dense
}

void image(Cursor& c) {
  c.header();
  c.skip(8);  // height, width
  c.string();  // encoding
  c.skip(5);   // is_bigendian, step
  c.skip(c.length(1));
}

void cameraInfo(Cursor& c) {
  c.header();
  c.skip(8);
  c.string();                        // distortion_model
  c.skip(std::size_t{8} * c.length(8));  // D
  c.skip(8 * (9 + 9 + 12));          // K, R, P
  c.skip(8 + 17);                    // binning, roi
}

void tfMessage(Cursor& c) {
  for (std::uint32_t i = 0, n = c.length(16 + 4 + 56); c.ok() && i < n; ++i) {
    c.header();
    c.string();  // child_frame_id
    c.skip(56);  // translation, rotation
  }
}

}  // namespace

std::string messageLayoutProblem(MessageLayout layout, const std::uint8_t* bytes,
                                 std::size_t size) {
  Cursor cursor(bytes, size);
  switch (layout) {
    case MessageLayout::kPointCloud2:
      pointCloud2(cursor);
      break;
    case MessageLayout::kImage:
      image(cursor);
      break;
    case MessageLayout::kCameraInfo:
      cameraInfo(cursor);
      break;
    case MessageLayout::kTfMessage:
      tfMessage(cursor);
      break;
  }
  if (!cursor.ok()) {
    return "a length longer than the message";
  }
  if (!cursor.atEnd()) {
    return "bytes after the message's last field";
  }
  return {};
}

}  // namespace anchorlab::ros
