#pragma once

#include <string>

namespace anchorlab::ros {

/// What is wrong with the structure of the rosbag (format 2.0) at `path`, or empty when
/// rosbag_storage may read it. rosbag_storage trusts the lengths in a bag: a record or field
/// longer than what holds it makes it read past its buffers (found by fuzzing a bag: a
/// heap-buffer-overflow in ros::Header::parse). So every record is walked first: each header's
/// fields must fill it exactly, each length must stay inside the file, a chunk must decompress
/// (none, lz4 or bz2) to the size it claims and hold only message and connection records, each
/// index entry must point at a record of its chunk, and the bag header's index position must
/// lead to its connection and chunk-info records. Reads the whole file once.
std::string bagStructureProblem(const std::string& path);

}  // namespace anchorlab::ros
