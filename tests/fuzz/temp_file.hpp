// A scratch file for fuzz targets whose reader takes a path: one per process, rewritten for
// each input.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace anchorlab::fuzz {

/// Writes `bytes` to this process's scratch file named `name` (under the temporary
/// directory) and returns its path. Files named `name` + "-wal", "-shm" are removed first, so
/// no state of an earlier input is left beside it.
inline std::string scratchFile(const std::string& name, const std::string& bytes) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("anchorlab-fuzz-" + std::to_string(::getpid()) + "-" + name);
  for (const char* suffix : {"-wal", "-shm", "-journal"}) {
    std::filesystem::remove(path.string() + suffix);
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path.string();
}

}  // namespace anchorlab::fuzz
