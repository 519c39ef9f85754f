#pragma once
// The logs' write-then-rename (csv_log_writer.hpp, binary_log_writer.hpp, pose_log_writer.hpp):
// each is written as PATH.part and renamed to PATH once complete, so a killed run leaves either
// no PATH or a complete one.

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace aerowrench::runtime {

// Flushes and closes `file` (set to nullptr), then renames `part` to `path`. Nothing when `file`
// is already nullptr. Throws std::runtime_error naming `part` when a write failed (it stays).
inline void close_part_file(std::FILE*& file, const std::filesystem::path& part,
                            const std::filesystem::path& path) {
  if (file == nullptr) return;
  const bool ok = std::fflush(file) == 0 && !std::ferror(file);
  std::fclose(file);
  file = nullptr;
  if (!ok) throw std::runtime_error(part.string() + ": write failed");
  std::filesystem::rename(part, path);
}

}  // namespace aerowrench::runtime
