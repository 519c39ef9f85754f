#include "runtime/csv_log_writer.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace aerowrench::runtime {
namespace {

// The file's stdio buffer: room for flush_every rows (100 rows of case B or pick_and_place: 87 kB
// and 132 kB), so the rows reach the kernel in one write() per flush, whole lines only. The
// default buffer (4 kB, st_blksize) made a write() every ~5 rows: 869 per case-B run.
constexpr std::size_t kFileBufferBytes = std::size_t{1} << 18;

void append(std::string& line, double value) {
  char buffer[32];
  // Shortest representation that reads back to the same double: logs compare bit for bit.
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  line.push_back(',');
  line.append(buffer, result.ptr);
}

template <int N>
void append(std::string& line, const Eigen::Matrix<double, N, 1>& v) {
  for (int i = 0; i < N; ++i) append(line, v[i]);
}

// One value per rotor; a row without them (none yet) gets NaN.
void append_rotors(std::string& line, const Eigen::VectorXd& v, Eigen::Index rotor_count) {
  for (Eigen::Index i = 0; i < rotor_count; ++i) append(line, i < v.size() ? v[i] : std::nan(""));
}

void add_vector(std::vector<std::string>& names, const std::string& stem, const char* suffix,
                const std::vector<std::string>& components) {
  for (const auto& c : components) names.push_back(stem + "_" + c + suffix);
}

}  // namespace

std::vector<std::string> CsvLogWriter::column_names(int rotor_count,
                                                    const std::vector<std::string>& joint_names,
                                                    bool tool_columns) {
  const std::vector<std::string> xyz{"x", "y", "z"}, rpy{"roll", "pitch", "yaw"};
  std::vector<std::string> rotors;
  for (int i = 1; i <= rotor_count; ++i) rotors.push_back(std::to_string(i));
  std::vector<std::string> names{"t_s"};
  add_vector(names, "p", "_W_m", xyz);
  add_vector(names, "p_d", "_W_m", xyz);
  add_vector(names, "eta", "_W_rad", rpy);
  add_vector(names, "eta_d", "_W_rad", rpy);
  names.push_back("e_p_norm_m");
  names.push_back("e_eta_norm_rad");
  add_vector(names, "f_hat", "_W_N", xyz);
  add_vector(names, "tau_hat", "_W_Nm", xyz);
  add_vector(names, "f_true", "_W_N", xyz);
  add_vector(names, "tau_true", "_W_Nm", xyz);
  add_vector(names, "rotor_cmd", "_radps", rotors);
  add_vector(names, "rotor_applied", "_radps", rotors);
  names.push_back("thrust_cmd_N");
  names.push_back("mixer_saturated");
  for (const auto& j : joint_names) names.push_back("q_" + j);
  for (const auto& j : joint_names) names.push_back("tau_" + j);
  if (tool_columns) add_vector(names, "p_tool", "_W_m", xyz);
  for (const char* name :
       {"storage_translational_J", "storage_rotational_J", "port_power_translational_W",
        "port_power_rotational_W", "port_power_wrench_W", "dissipation_translational_W",
        "dissipation_rotational_W", "residual_translational_W", "residual_rotational_W"}) {
    names.push_back(name);
  }
  return names;
}

CsvLogWriter::CsvLogWriter(std::filesystem::path path, int rotor_count,
                           const std::vector<std::string>& joint_names, bool tool_columns,
                           int flush_every)
    : path_(std::move(path)),
      part_path_(path_.string() + ".part"),
      rotor_count_(rotor_count),
      joint_count_(joint_names.size()),
      tool_columns_(tool_columns),
      flush_every_(flush_every) {
  file_ = std::fopen(part_path_.c_str(), "w");
  if (file_ == nullptr) {
    throw std::runtime_error(part_path_.string() + ": cannot open the log for writing");
  }
  // With a null buffer glibc ignores the size: the buffer is ours.
  file_buffer_ = std::make_unique<char[]>(kFileBufferBytes);
  std::setvbuf(file_, file_buffer_.get(), _IOFBF, kFileBufferBytes);
  std::string header;
  for (const auto& name : column_names(rotor_count, joint_names, tool_columns)) {
    header += (header.empty() ? "" : ",") + name;
  }
  header.push_back('\n');
  std::fputs(header.c_str(), file_);
}

CsvLogWriter::~CsvLogWriter() {
  if (file_ != nullptr) std::fclose(file_);  // left as .part: the run did not close it
}

void CsvLogWriter::write(const LogRow& row) {
  line_.clear();
  char buffer[32];
  const auto t = std::to_chars(buffer, buffer + sizeof(buffer), row.t_s);
  line_.append(buffer, t.ptr);
  append<3>(line_, row.p_W_m);
  append<3>(line_, row.p_d_W_m);
  append<3>(line_, row.eta_W_rad);
  append<3>(line_, row.eta_d_W_rad);
  append(line_, row.e_p_norm_m);
  append(line_, row.e_eta_norm_rad);
  append<3>(line_, row.f_hat_W_N);
  append<3>(line_, row.tau_hat_W_Nm);
  append<3>(line_, row.f_true_W_N);
  append<3>(line_, row.tau_true_W_Nm);
  append_rotors(line_, row.rotor_cmd_radps, rotor_count_);
  append_rotors(line_, row.rotor_applied_radps, rotor_count_);
  append(line_, row.thrust_cmd_N);
  line_ += row.mixer_saturated ? ",1" : ",0";
  for (std::size_t j = 0; j < joint_count_; ++j) append(line_, row.joint_q.at(j));
  for (std::size_t j = 0; j < joint_count_; ++j) append(line_, row.joint_tau.at(j));
  if (tool_columns_) {
    append<3>(line_, row.p_tool_W_m.value_or(Eigen::Vector3d::Constant(std::nan(""))));
  }
  const control::PassivityTerms& e = row.passivity;
  for (const double value :
       {e.storage_translational_J, e.storage_rotational_J, e.port_power_translational_W,
        e.port_power_rotational_W, e.port_power_wrench_W, e.dissipation_translational_W,
        e.dissipation_rotational_W, row.passivity_balance.residual_translational_W,
        row.passivity_balance.residual_rotational_W}) {
    append(line_, value);
  }
  line_.push_back('\n');
  std::fwrite(line_.data(), 1, line_.size(), file_);
  if (++unflushed_ >= flush_every_) {
    std::fflush(file_);
    unflushed_ = 0;
  }
}

void CsvLogWriter::close() {
  if (file_ == nullptr) return;
  const bool ok = std::fflush(file_) == 0 && !std::ferror(file_);
  std::fclose(file_);
  file_ = nullptr;
  if (!ok) throw std::runtime_error(part_path_.string() + ": write failed");
  std::filesystem::rename(part_path_, path_);
}

}  // namespace aerowrench::runtime
