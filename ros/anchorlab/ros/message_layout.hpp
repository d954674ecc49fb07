#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace anchorlab::ros {

/// The serialized message types a bag is read for.
enum class MessageLayout { kPointCloud2, kImage, kCameraInfo, kTfMessage };

/// What is wrong with `bytes` as a serialized message of `layout`, or empty. roscpp's
/// deserializer sizes each array by its length field before it reads the elements, so a
/// length of 2^32 asked for 60 GB (found by fuzzing a bag). Every length must fit in what is
/// left of the message, and the message must end where its last field does.
std::string messageLayoutProblem(MessageLayout layout, const std::uint8_t* bytes, std::size_t size);

}  // namespace anchorlab::ros
