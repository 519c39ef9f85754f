#include "runtime/log_columns.hpp"

#include <cmath>
#include <string_view>

namespace aerowrench::runtime {
namespace {

template <int N>
void append(std::vector<double>& values, const Eigen::Matrix<double, N, 1>& v) {
  for (int i = 0; i < N; ++i) values.push_back(v[i]);
}

// One value per rotor; a row without them (none yet) gets NaN.
void append_rotors(std::vector<double>& values, const Eigen::VectorXd& v, int rotor_count) {
  for (int i = 0; i < rotor_count; ++i) values.push_back(i < v.size() ? v[i] : std::nan(""));
}

void add_vector(std::vector<std::string>& names, const std::string& stem, const char* suffix,
                const std::vector<std::string>& components) {
  for (const auto& c : components) names.push_back(stem + "_" + c + suffix);
}

}  // namespace

std::vector<std::string> log_column_names(const LogLayout& layout) {
  const std::vector<std::string> xyz{"x", "y", "z"}, rpy{"roll", "pitch", "yaw"};
  std::vector<std::string> rotors;
  for (int i = 1; i <= layout.rotor_count; ++i) rotors.push_back(std::to_string(i));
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
  for (const auto& j : layout.joint_names) names.push_back("q_" + j);
  for (const auto& j : layout.joint_names) names.push_back("tau_" + j);
  for (const auto& j : layout.joint_names) names.push_back("servo_target_" + j);
  if (layout.tool_columns) add_vector(names, "p_tool", "_W_m", xyz);
  for (const char* name :
       {"storage_translational_J", "storage_rotational_J", "port_power_translational_W",
        "port_power_rotational_W", "port_power_wrench_W", "dissipation_translational_W",
        "dissipation_rotational_W", "residual_translational_W", "residual_rotational_W"}) {
    names.push_back(name);
  }
  if (layout.physical_wrench_columns) {
    for (const std::string_view source : kWrenchSourceNames) {
      add_vector(names, "f_" + std::string(source), "_W_N", xyz);
      add_vector(names, "tau_" + std::string(source), "_W_Nm", xyz);
    }
  }
  return names;
}

void append_log_values(const LogRow& row, const LogLayout& layout, std::vector<double>& values) {
  values.push_back(row.t_s);
  append<3>(values, row.p_W_m);
  append<3>(values, row.p_d_W_m);
  append<3>(values, row.eta_W_rad);
  append<3>(values, row.eta_d_W_rad);
  values.push_back(row.e_p_norm_m);
  values.push_back(row.e_eta_norm_rad);
  append<3>(values, row.f_hat_W_N);
  append<3>(values, row.tau_hat_W_Nm);
  append<3>(values, row.f_true_W_N);
  append<3>(values, row.tau_true_W_Nm);
  append_rotors(values, row.rotor_cmd_radps, layout.rotor_count);
  append_rotors(values, row.rotor_applied_radps, layout.rotor_count);
  values.push_back(row.thrust_cmd_N);
  values.push_back(row.mixer_saturated ? 1.0 : 0.0);
  const std::size_t joints = layout.joint_names.size();
  for (std::size_t j = 0; j < joints; ++j) values.push_back(row.joint_q.at(j));
  for (std::size_t j = 0; j < joints; ++j) values.push_back(row.joint_tau.at(j));
  for (std::size_t j = 0; j < joints; ++j) values.push_back(row.joint_target.at(j));
  if (layout.tool_columns) {
    append<3>(values, row.p_tool_W_m.value_or(Eigen::Vector3d::Constant(std::nan(""))));
  }
  const control::PassivityTerms& e = row.passivity;
  for (const double value :
       {e.storage_translational_J, e.storage_rotational_J, e.port_power_translational_W,
        e.port_power_rotational_W, e.port_power_wrench_W, e.dissipation_translational_W,
        e.dissipation_rotational_W, row.passivity_balance.residual_translational_W,
        row.passivity_balance.residual_rotational_W}) {
    values.push_back(value);
  }
  if (layout.physical_wrench_columns) {
    for (const LogRow::SourceWrench& part : row.physical_W) {
      append<3>(values, part.f_W_N);
      append<3>(values, part.tau_W_Nm);
    }
  }
}

}  // namespace aerowrench::runtime
