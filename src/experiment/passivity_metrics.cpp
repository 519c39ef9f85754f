#include "experiment/passivity_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "experiment/metrics.hpp"

namespace aerowrench::experiment {
namespace {

double ports_W(const control::PassivityTerms& t) {
  return t.port_power_translational_W + t.port_power_rotational_W;
}
double dissipation_W(const control::PassivityTerms& t) {
  return t.dissipation_translational_W + t.dissipation_rotational_W;
}
double residual_W(const control::PassivityBalance& b) {
  return b.residual_translational_W + b.residual_rotational_W;
}

}  // namespace

PassivityMetricsAccumulator::PassivityMetricsAccumulator(double t_begin_s, double t_end_s,
                                                         double control_period_s)
    : t_begin_s_(t_begin_s), t_end_s_(t_end_s), period_s_(control_period_s) {}

void PassivityMetricsAccumulator::add(const runtime::LogRow& row) {
  const std::optional<Previous> a = previous_;
  previous_ = Previous{row.t_s, row.passivity};
  if (!a || !in_window(a->t_s, t_begin_s_, t_end_s_) || !in_window(row.t_s, t_begin_s_, t_end_s_)) {
    return;
  }
  const double T = period_s_;
  const control::PassivityTerms& b = row.passivity;
  ++intervals_;
  ports_ += 0.5 * T * (ports_W(a->terms) + ports_W(b));
  wrench_ += 0.5 * T *
             (std::max(0.0, a->terms.port_power_wrench_W) + std::max(0.0, b.port_power_wrench_W));
  dissipated_ += 0.5 * T * (dissipation_W(a->terms) + dissipation_W(b));
  const double r = residual_W(row.passivity_balance);
  residual_ += T * r;
  squares_ += r * r;
  // The first interval sets it; a NaN is the worst and stays.
  if (std::isnan(worst_t_) || (!std::isnan(worst_) && !(std::abs(r) <= std::abs(worst_)))) {
    worst_ = r;
    worst_t_ = row.t_s;
  }
}

PassivityMetrics PassivityMetricsAccumulator::result() const {
  PassivityMetrics m;
  m.intervals = intervals_;
  if (intervals_ == 0) return m;
  m.port_energy_J = ports_;
  m.wrench_energy_J = wrench_;
  m.dissipated_energy_J = dissipated_;
  m.residual_energy_J = residual_;
  m.residual_rms_W = std::sqrt(squares_ / intervals_);
  m.residual_worst_W = worst_;
  m.residual_worst_t_s = worst_t_;
  m.residual_ratio = dissipated_ > 0.0 ? residual_ / dissipated_ : PassivityMetrics::kNaN;
  return m;
}

PassivityMetrics compute_passivity_metrics(const std::vector<runtime::LogRow>& rows,
                                           double t_begin_s, double t_end_s,
                                           double control_period_s) {
  PassivityMetricsAccumulator passivity(t_begin_s, t_end_s, control_period_s);
  for (const runtime::LogRow& row : rows) passivity.add(row);
  return passivity.result();
}

}  // namespace aerowrench::experiment
