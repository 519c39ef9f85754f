#include "runtime/pose_log_writer.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "support/temp_files.hpp"

namespace aerowrench::runtime {
namespace {

float float_at(const std::string& bytes, std::size_t offset) {
  float x;
  std::memcpy(&x, bytes.data() + offset, sizeof x);
  return x;
}

TEST(PoseLogWriter, WritesMagicPaddedHeaderAndFloatFrames) {
  const auto dir = test_support::fresh_dir("pose_log_writer", "frames");
  const auto path = dir / "poses.bin";
  const std::string header = R"({"bodies":[{"name":"a"},{"name":"b"}]})";  // 38 bytes
  PoseLogWriter writer(path, header, 2);
  Eigen::Isometry3d X_a = Eigen::Isometry3d::Identity();
  X_a.translation() = Eigen::Vector3d(1.25, -2.5, 0.75);
  Eigen::Isometry3d X_b = Eigen::Isometry3d::Identity();
  X_b.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  writer.write(0.0, {X_a, X_b});
  writer.write(0.01, {X_b, X_a});
  EXPECT_TRUE(std::filesystem::exists(dir / "poses.bin.part"));
  EXPECT_FALSE(std::filesystem::exists(path));
  writer.close();
  ASSERT_TRUE(std::filesystem::exists(path));

  const std::string bytes = test_support::read_text(path);
  EXPECT_EQ(bytes.substr(0, 8), "AWPOSES1");
  std::uint32_t header_bytes = 0;
  std::memcpy(&header_bytes, bytes.data() + 8, 4);
  EXPECT_GE(header_bytes, header.size());
  EXPECT_LT(header_bytes, header.size() + 4);
  EXPECT_EQ((12 + header_bytes) % 4, 0u);
  EXPECT_EQ(bytes.substr(12, header.size()), header);
  const std::size_t frames = 12 + header_bytes;
  ASSERT_EQ(bytes.size() - frames, 2 * PoseLogWriter::frame_bytes(2));
  EXPECT_EQ(PoseLogWriter::frame_bytes(2), 4u * 15u);
  // Frame 0: t, body a (translation, identity), body b (a turn of 0.7 rad about z).
  EXPECT_EQ(float_at(bytes, frames), 0.0f);
  EXPECT_EQ(float_at(bytes, frames + 4), 1.25f);
  EXPECT_EQ(float_at(bytes, frames + 8), -2.5f);
  EXPECT_EQ(float_at(bytes, frames + 12), 0.75f);
  EXPECT_EQ(float_at(bytes, frames + 28), 1.0f);  // q_w of a
  const std::size_t b = frames + 4 * 8;
  EXPECT_NEAR(float_at(bytes, b + 20), std::sin(0.35), 1e-7);  // q_z of b
  EXPECT_NEAR(float_at(bytes, b + 24), std::cos(0.35), 1e-7);  // q_w of b
  // Frame 1 starts with its time.
  EXPECT_NEAR(float_at(bytes, frames + PoseLogWriter::frame_bytes(2)), 0.01f, 1e-9);
}

TEST(PoseLogWriter, RefusesAFrameOfTheWrongSize) {
  const auto dir = test_support::fresh_dir("pose_log_writer", "size");
  PoseLogWriter writer(dir / "poses.bin", "{}", 2);
  EXPECT_THROW(writer.write(0.0, {Eigen::Isometry3d::Identity()}), std::invalid_argument);
}

}  // namespace
}  // namespace aerowrench::runtime
