#include "runtime/pose_log_writer.hpp"

#include <bit>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "runtime/part_file.hpp"

namespace aerowrench::runtime {
namespace {

static_assert(std::endian::native == std::endian::little,
              "poses.bin is little-endian; this writer copies floats as they are in memory");

void write_bytes(std::FILE* file, const void* data, std::size_t bytes,
                 const std::filesystem::path& path) {
  if (std::fwrite(data, 1, bytes, file) != bytes) {
    throw std::runtime_error(path.string() + ": write failed");
  }
}

}  // namespace

std::size_t PoseLogWriter::frame_bytes(int body_count) {
  return sizeof(float) * (1 + 7 * static_cast<std::size_t>(body_count));
}

PoseLogWriter::PoseLogWriter(std::filesystem::path path, const std::string& header_json,
                             int body_count, int flush_every)
    : path_(std::move(path)),
      part_path_(path_.string() + ".part"),
      body_count_(body_count),
      flush_every_(flush_every),
      frame_(1 + 7 * static_cast<std::size_t>(body_count)) {
  if (body_count < 0) throw std::invalid_argument("PoseLogWriter: body_count < 0");
  file_ = std::fopen(part_path_.c_str(), "wb");
  if (!file_) throw std::runtime_error(part_path_.string() + ": cannot open for writing");
  std::string header = header_json;
  const std::size_t magic_bytes = sizeof(kPoseLogMagic) - 1;
  while ((magic_bytes + sizeof(std::uint32_t) + header.size()) % sizeof(float) != 0) {
    header.push_back(' ');
  }
  const auto header_bytes = static_cast<std::uint32_t>(header.size());
  write_bytes(file_, kPoseLogMagic, magic_bytes, part_path_);
  write_bytes(file_, &header_bytes, sizeof(header_bytes), part_path_);
  write_bytes(file_, header.data(), header.size(), part_path_);
}

PoseLogWriter::~PoseLogWriter() {
  if (file_) std::fclose(file_);  // an unclosed writer leaves PATH.part
}

void PoseLogWriter::write(double t_s, const std::vector<Eigen::Isometry3d>& X_W) {
  if (static_cast<int>(X_W.size()) != body_count_) {
    throw std::invalid_argument("PoseLogWriter::write: " + std::to_string(X_W.size()) +
                                " poses for " + std::to_string(body_count_) + " bodies");
  }
  std::size_t i = 0;
  frame_[i++] = static_cast<float>(t_s);
  for (const Eigen::Isometry3d& X : X_W) {
    const Eigen::Vector3d p_W_m = X.translation();
    const Eigen::Quaterniond q_W(X.linear());
    for (int a = 0; a < 3; ++a) frame_[i++] = static_cast<float>(p_W_m[a]);
    frame_[i++] = static_cast<float>(q_W.x());
    frame_[i++] = static_cast<float>(q_W.y());
    frame_[i++] = static_cast<float>(q_W.z());
    frame_[i++] = static_cast<float>(q_W.w());
  }
  write_bytes(file_, frame_.data(), frame_.size() * sizeof(float), part_path_);
  if (++unflushed_ >= flush_every_) {
    std::fflush(file_);
    unflushed_ = 0;
  }
}

void PoseLogWriter::close() { close_part_file(file_, part_path_, path_); }

}  // namespace aerowrench::runtime
