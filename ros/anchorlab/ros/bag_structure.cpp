#include <bzlib.h>
#include <roslz4/lz4s.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <vector>

#include <anchorlab/ros/bag_structure.hpp>

namespace anchorlab::ros {
namespace {

constexpr char kMagic[] = "#ROSBAG V2.0\n";
constexpr std::size_t kMagicSize = sizeof(kMagic) - 1;
// A chunk larger than this is not one rosbag wrote (it writes 768 KB chunks by default; a
// single hd cloud message is 25 MB).
constexpr std::uint32_t kMaxChunkBytes = 1u << 30;

enum Op : std::uint8_t {
  kMessageData = 0x02,
  kBagHeader = 0x03,
  kIndexData = 0x04,
  kChunk = 0x05,
  kChunkInfo = 0x06,
  kConnection = 0x07,
};

using Fields = std::map<std::string, std::string>;

std::uint32_t u32(const char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;  // the format is little-endian, as is every machine Debian's ROS runs on here
}

std::uint64_t u64(const char* p) {
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}

// Parses a header (fields "len name=value"), which must be filled exactly. False on damage.
bool parseFields(const char* p, std::size_t size, Fields& fields) {
  fields.clear();
  std::size_t at = 0;
  while (at < size) {
    if (size - at < 4) {
      return false;
    }
    const std::uint32_t length = u32(p + at);
    at += 4;
    if (length > size - at) {
      return false;
    }
    const char* field = p + at;
    const char* equals = static_cast<const char*>(std::memchr(field, '=', length));
    if (!equals || equals == field) {
      return false;
    }
    fields[std::string(field, equals)] = std::string(equals + 1, field + length);
    at += length;
  }
  return true;
}

bool hasSized(const Fields& fields, const char* name, std::size_t size) {
  const auto found = fields.find(name);
  return found != fields.end() && found->second.size() == size;
}

// One record of a buffer: where its header and data are.
struct Record {
  std::uint64_t offset = 0;
  std::uint8_t op = 0;
  Fields fields;
  std::uint64_t data_offset = 0;
  std::uint32_t data_size = 0;
};

// Walks the records of `bytes` from `start`; returns a problem or empty.
std::string walk(const std::vector<char>& bytes, std::size_t start, std::vector<Record>& records,
                 const char* where) {
  std::size_t at = start;
  const std::size_t size = bytes.size();
  while (at < size) {
    Record record;
    record.offset = at;
    const std::string here = std::string(where) + " at byte " + std::to_string(at);
    if (size - at < 4) {
      return here + ": a record cut short";
    }
    const std::uint32_t header_size = u32(&bytes[at]);
    if (header_size > size - at - 4) {
      return here + ": a header longer than what is left";
    }
    if (!parseFields(&bytes[at + 4], header_size, record.fields) ||
        !hasSized(record.fields, "op", 1)) {
      return here + ": a damaged record header";
    }
    record.op = static_cast<std::uint8_t>(record.fields["op"][0]);
    at += 4 + header_size;
    if (size - at < 4) {
      return here + ": a record without its data length";
    }
    record.data_size = u32(&bytes[at]);
    at += 4;
    if (record.data_size > size - at) {
      return here + ": data longer than what is left";
    }
    record.data_offset = at;
    at += record.data_size;
    if (record.op == kConnection) {
      Fields connection;
      if (!hasSized(record.fields, "conn", 4) || record.fields.count("topic") == 0 ||
          !parseFields(&bytes[record.data_offset], record.data_size, connection)) {
        return here + ": a damaged connection record";
      }
    } else if (record.op == kMessageData) {
      if (!hasSized(record.fields, "conn", 4) || !hasSized(record.fields, "time", 8)) {
        return here + ": a damaged message record";
      }
    }
    records.push_back(std::move(record));
  }
  return {};
}

// The chunk's records, decompressed; returns a problem or empty.
std::string chunkProblem(const std::vector<char>& file, const Record& chunk,
                         std::set<std::uint32_t>& starts) {
  const std::string here = "chunk at byte " + std::to_string(chunk.offset);
  const auto compression = chunk.fields.find("compression");
  if (compression == chunk.fields.end() || !hasSized(chunk.fields, "size", 4)) {
    return here + ": no compression or size";
  }
  const std::uint32_t size = u32(chunk.fields.at("size").data());
  if (size > kMaxChunkBytes) {
    return here + ": claims " + std::to_string(size) + " bytes";
  }
  std::vector<char> inner(size);
  char* source = const_cast<char*>(&file[chunk.data_offset]);
  unsigned int produced = size;
  if (compression->second == "none") {
    if (chunk.data_size != size) {
      return here + ": its size disagrees with its data";
    }
    std::memcpy(inner.data(), source, size);
  } else if (compression->second == "lz4") {
    if (roslz4_buffToBuffDecompress(source, chunk.data_size, inner.data(), &produced) !=
            ROSLZ4_OK ||
        produced != size) {
      return here + ": lz4 data that does not decompress to its size";
    }
  } else if (compression->second == "bz2") {
    if (BZ2_bzBuffToBuffDecompress(inner.data(), &produced, source, chunk.data_size, 0, 0) !=
            BZ_OK ||
        produced != size) {
      return here + ": bz2 data that does not decompress to its size";
    }
  } else {
    return here + ": an unknown compression";
  }
  std::vector<Record> records;
  if (std::string problem = walk(inner, 0, records, here.c_str()); !problem.empty()) {
    return problem;
  }
  starts.clear();
  for (const Record& record : records) {
    if (record.op != kMessageData && record.op != kConnection) {
      return here + ": a record that does not belong in a chunk";
    }
    starts.insert(static_cast<std::uint32_t>(record.offset));
  }
  return {};
}

}  // namespace

std::string bagStructureProblem(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return "cannot open";
  }
  std::vector<char> file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (file.size() < kMagicSize || std::memcmp(file.data(), kMagic, kMagicSize) != 0) {
    return "not a rosbag of format 2.0";
  }
  std::vector<Record> records;
  if (std::string problem = walk(file, kMagicSize, records, "record"); !problem.empty()) {
    return problem;
  }
  if (records.empty() || records.front().op != kBagHeader ||
      !hasSized(records.front().fields, "index_pos", 8) ||
      !hasSized(records.front().fields, "conn_count", 4) ||
      !hasSized(records.front().fields, "chunk_count", 4)) {
    return "no bag header first";
  }
  const std::uint64_t index_pos = u64(records.front().fields.at("index_pos").data());
  const std::uint32_t connections = u32(records.front().fields.at("conn_count").data());
  const std::uint32_t chunks = u32(records.front().fields.at("chunk_count").data());
  std::set<std::uint64_t> chunk_offsets;
  std::set<std::uint32_t> chunk_starts;
  std::size_t index_record = 0;
  for (std::size_t i = 1; i < records.size(); ++i) {
    const Record& record = records[i];
    const std::string here = "record at byte " + std::to_string(record.offset);
    if (record.offset == index_pos) {
      index_record = i;
    }
    switch (record.op) {
      case kChunk:
        if (std::string problem = chunkProblem(file, record, chunk_starts); !problem.empty()) {
          return problem;
        }
        chunk_offsets.insert(record.offset);
        break;
      case kIndexData: {
        if (!hasSized(record.fields, "ver", 4) || !hasSized(record.fields, "conn", 4) ||
            !hasSized(record.fields, "count", 4) ||
            std::uint64_t{u32(record.fields.at("count").data())} * 12 != record.data_size) {
          return here + ": a damaged index record";
        }
        for (std::uint32_t e = 0; e < record.data_size / 12; ++e) {
          // Each entry: the message's time (8 bytes) and its record's offset in the chunk.
          if (chunk_starts.count(u32(&file[record.data_offset + e * 12 + 8])) == 0) {
            return here + ": an index entry that points at no record of its chunk";
          }
        }
        break;
      }
      case kChunkInfo:
        if (!hasSized(record.fields, "ver", 4) || !hasSized(record.fields, "chunk_pos", 8) ||
            !hasSized(record.fields, "start_time", 8) || !hasSized(record.fields, "end_time", 8) ||
            !hasSized(record.fields, "count", 4) ||
            std::uint64_t{u32(record.fields.at("count").data())} * 8 != record.data_size ||
            chunk_offsets.count(u64(record.fields.at("chunk_pos").data())) == 0) {
          return here + ": a damaged chunk-info record";
        }
        break;
      case kConnection:
      case kMessageData:
        break;
      default:
        return here + ": an unknown record";
    }
  }
  if (index_record == 0) {
    return "the bag header's index position is not a record (a bag cut short, or not closed)";
  }
  if (index_record + connections + chunks > records.size()) {
    return "fewer connection and chunk-info records than the bag header counts";
  }
  for (std::size_t i = 0; i < connections + chunks; ++i) {
    const std::uint8_t want = i < connections ? kConnection : kChunkInfo;
    if (records[index_record + i].op != want) {
      return "the index does not hold the connections and chunk infos the bag header counts";
    }
  }
  return {};
}

}  // namespace anchorlab::ros
