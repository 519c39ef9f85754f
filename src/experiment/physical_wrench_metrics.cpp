#include "experiment/physical_wrench_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "experiment/metrics.hpp"

namespace aerowrench::experiment {
namespace {

using runtime::LogRow;
using runtime::WrenchSource;

// Running mean of squares and maximum of a norm.
struct NormStats {
  double sum_of_squares = 0.0;
  double max = 0.0;
  void add(double norm) {
    sum_of_squares += norm * norm;
    max = std::max(max, norm);
  }
  double rms(std::size_t n) const { return std::sqrt(sum_of_squares / static_cast<double>(n)); }
};

LogRow::SourceWrench external_part(const LogRow& row) {
  LogRow::SourceWrench sum;
  for (const WrenchSource s : {WrenchSource::joints, WrenchSource::aero, WrenchSource::contacts}) {
    sum.f_W_N += row.physical_W[runtime::source_index(s)].f_W_N;
    sum.tau_W_Nm += row.physical_W[runtime::source_index(s)].tau_W_Nm;
  }
  return sum;
}

}  // namespace

PhysicalWrenchMetrics compute_physical_wrench_metrics(const std::vector<LogRow>& rows,
                                                      double t_begin_s, double t_end_s) {
  std::array<NormStats, runtime::kWrenchSourceCount> source_f, source_tau;
  NormStats external_f, external_tau, balance_f, balance_tau, error_f, error_tau;
  std::size_t n = 0;
  for (const LogRow& row : rows) {
    if (!in_window(row.t_s, t_begin_s, t_end_s)) continue;
    ++n;
    Eigen::Vector3d sum_f = Eigen::Vector3d::Zero(), sum_tau = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < runtime::kWrenchSourceCount; ++i) {
      source_f[i].add(row.physical_W[i].f_W_N.norm());
      source_tau[i].add(row.physical_W[i].tau_W_Nm.norm());
      sum_f += row.physical_W[i].f_W_N;
      sum_tau += row.physical_W[i].tau_W_Nm;
    }
    balance_f.add((row.f_true_W_N - sum_f).norm());
    balance_tau.add((row.tau_true_W_Nm - sum_tau).norm());
    const LogRow::SourceWrench external = external_part(row);
    external_f.add(external.f_W_N.norm());
    external_tau.add(external.tau_W_Nm.norm());
    error_f.add((row.f_hat_W_N - external.f_W_N).norm());
    error_tau.add((row.tau_hat_W_Nm - external.tau_W_Nm).norm());
  }
  PhysicalWrenchMetrics m;
  if (n == 0) return m;
  for (std::size_t i = 0; i < runtime::kWrenchSourceCount; ++i) {
    m.sources[i] = {source_f[i].rms(n), source_tau[i].rms(n)};
  }
  m.external = {external_f.rms(n), external_tau.rms(n)};
  m.balance_force_max_N = balance_f.max;
  m.balance_moment_max_Nm = balance_tau.max;
  m.balance_force_rms_N = balance_f.rms(n);
  m.balance_moment_rms_Nm = balance_tau.rms(n);
  m.estimator_force_rms_error_vs_external_N = error_f.rms(n);
  m.estimator_moment_rms_error_vs_external_Nm = error_tau.rms(n);
  return m;
}

}  // namespace aerowrench::experiment
