#include "experiment/physical_wrench_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "experiment/metrics.hpp"

namespace aerowrench::experiment {
namespace {

using runtime::LogRow;
using runtime::WrenchSource;

LogRow::SourceWrench external_part(const LogRow& row) {
  LogRow::SourceWrench sum;
  for (const WrenchSource s : {WrenchSource::joints, WrenchSource::aero, WrenchSource::contacts}) {
    sum.f_W_N += row.physical_W[runtime::source_index(s)].f_W_N;
    sum.tau_W_Nm += row.physical_W[runtime::source_index(s)].tau_W_Nm;
  }
  return sum;
}

}  // namespace

void PhysicalWrenchMetricsAccumulator::NormStats::add(double norm) {
  sum_of_squares += norm * norm;
  max = std::max(max, norm);
}

double PhysicalWrenchMetricsAccumulator::NormStats::rms(std::size_t n) const {
  return std::sqrt(sum_of_squares / static_cast<double>(n));
}

PhysicalWrenchMetricsAccumulator::PhysicalWrenchMetricsAccumulator(double t_begin_s, double t_end_s)
    : t_begin_s_(t_begin_s), t_end_s_(t_end_s) {}

void PhysicalWrenchMetricsAccumulator::add(const LogRow& row) {
  if (!in_window(row.t_s, t_begin_s_, t_end_s_)) return;
  ++n_;
  Eigen::Vector3d sum_f = Eigen::Vector3d::Zero(), sum_tau = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < runtime::kWrenchSourceCount; ++i) {
    source_f_[i].add(row.physical_W[i].f_W_N.norm());
    source_tau_[i].add(row.physical_W[i].tau_W_Nm.norm());
    sum_f += row.physical_W[i].f_W_N;
    sum_tau += row.physical_W[i].tau_W_Nm;
  }
  balance_f_.add((row.f_true_W_N - sum_f).norm());
  balance_tau_.add((row.tau_true_W_Nm - sum_tau).norm());
  const LogRow::SourceWrench external = external_part(row);
  external_f_.add(external.f_W_N.norm());
  external_tau_.add(external.tau_W_Nm.norm());
  error_f_.add((row.f_hat_W_N - external.f_W_N).norm());
  error_tau_.add((row.tau_hat_W_Nm - external.tau_W_Nm).norm());
}

PhysicalWrenchMetrics PhysicalWrenchMetricsAccumulator::result() const {
  PhysicalWrenchMetrics m;
  const std::size_t n = n_;
  if (n == 0) return m;
  for (std::size_t i = 0; i < runtime::kWrenchSourceCount; ++i) {
    m.sources[i] = {source_f_[i].rms(n), source_tau_[i].rms(n)};
  }
  m.external = {external_f_.rms(n), external_tau_.rms(n)};
  m.balance_force_max_N = balance_f_.max;
  m.balance_moment_max_Nm = balance_tau_.max;
  m.balance_force_rms_N = balance_f_.rms(n);
  m.balance_moment_rms_Nm = balance_tau_.rms(n);
  m.estimator_force_rms_error_vs_external_N = error_f_.rms(n);
  m.estimator_moment_rms_error_vs_external_Nm = error_tau_.rms(n);
  return m;
}

PhysicalWrenchMetrics compute_physical_wrench_metrics(const std::vector<LogRow>& rows,
                                                      double t_begin_s, double t_end_s) {
  PhysicalWrenchMetricsAccumulator physical(t_begin_s, t_end_s);
  for (const LogRow& row : rows) physical.add(row);
  return physical.result();
}

}  // namespace aerowrench::experiment
