#pragma once
// Writes the pose log poses.bin (docs/log-format.md "poses.bin"): the magic "AWPOSES1", the
// header's length as a little-endian uint32, the JSON header (padded with spaces so that the
// frames start at a multiple of 4 bytes), then one frame per logged instant of
// little-endian float32: t [s], then per body p_x, p_y, p_z [m], q_x, q_y, q_z, q_w (X_W of
// pose_sampler.hpp, in the header's body order). Like log.csv it is written as PATH.part and
// renamed by close(); frames are flushed every `flush_every` frames, so a crashed run's .part
// file holds whole frames after the header.

#include <Eigen/Geometry>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace aerowrench::runtime {

inline constexpr char kPoseLogMagic[] = "AWPOSES1";  // 8 bytes, no terminator in the file

class PoseLogWriter {
 public:
  // header_json: the header text (UTF-8 JSON); body_count: bodies per frame. Throws
  // std::runtime_error naming the path when it cannot be opened or written.
  PoseLogWriter(std::filesystem::path path, const std::string& header_json, int body_count,
                int flush_every = 100);
  ~PoseLogWriter();
  PoseLogWriter(const PoseLogWriter&) = delete;
  PoseLogWriter& operator=(const PoseLogWriter&) = delete;

  // One frame; X_W must hold body_count poses.
  void write(double t_s, const std::vector<Eigen::Isometry3d>& X_W);
  // Flushes, closes and renames PATH.part to PATH. Idempotent.
  void close();

  // Bytes of one frame: 4 · (1 + 7 · body_count).
  static std::size_t frame_bytes(int body_count);

 private:
  std::filesystem::path path_;
  std::filesystem::path part_path_;
  std::FILE* file_ = nullptr;
  int body_count_;
  int flush_every_;
  int unflushed_ = 0;
  std::vector<float> frame_;
};

}  // namespace aerowrench::runtime
