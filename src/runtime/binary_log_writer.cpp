#include "runtime/binary_log_writer.hpp"

#include <bit>
#include <cstdint>
#include <stdexcept>

#include "runtime/part_file.hpp"

namespace aerowrench::runtime {
namespace {

static_assert(std::endian::native == std::endian::little,
              "log.bin is little-endian; this writer copies doubles as they are in memory");

constexpr std::size_t kFileBufferBytes = std::size_t{1} << 18;

void write_bytes(std::FILE* file, const void* data, std::size_t bytes,
                 const std::filesystem::path& path) {
  if (std::fwrite(data, 1, bytes, file) != bytes) {
    throw std::runtime_error(path.string() + ": write failed");
  }
}

}  // namespace

BinaryLogWriter::BinaryLogWriter(std::filesystem::path path, LogLayout layout,
                                 const std::string& header_json, int flush_every)
    : path_(std::move(path)),
      part_path_(path_.string() + ".part"),
      layout_(std::move(layout)),
      flush_every_(flush_every) {
  file_ = std::fopen(part_path_.c_str(), "wb");
  if (!file_) throw std::runtime_error(part_path_.string() + ": cannot open the log for writing");
  file_buffer_ = std::make_unique<char[]>(kFileBufferBytes);
  std::setvbuf(file_, file_buffer_.get(), _IOFBF, kFileBufferBytes);
  std::string header = header_json;
  const std::size_t magic_bytes = sizeof(kBinaryLogMagic) - 1;
  while ((magic_bytes + sizeof(std::uint32_t) + header.size()) % sizeof(double) != 0) {
    header.push_back(' ');
  }
  const auto header_bytes = static_cast<std::uint32_t>(header.size());
  write_bytes(file_, kBinaryLogMagic, magic_bytes, part_path_);
  write_bytes(file_, &header_bytes, sizeof(header_bytes), part_path_);
  write_bytes(file_, header.data(), header.size(), part_path_);
}

BinaryLogWriter::~BinaryLogWriter() {
  if (file_) std::fclose(file_);  // an unclosed writer leaves PATH.part
}

void BinaryLogWriter::write(const LogRow& row) {
  values_.clear();
  append_log_values(row, layout_, values_);
  write_bytes(file_, values_.data(), values_.size() * sizeof(double), part_path_);
  if (++unflushed_ >= flush_every_) {
    std::fflush(file_);
    unflushed_ = 0;
  }
}

void BinaryLogWriter::close() { close_part_file(file_, part_path_, path_); }

}  // namespace aerowrench::runtime
