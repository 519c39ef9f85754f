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

PassivityMetrics compute_passivity_metrics(const std::vector<runtime::LogRow>& rows,
                                           double t_begin_s, double t_end_s,
                                           double control_period_s) {
  PassivityMetrics m;
  const double T = control_period_s;
  double ports = 0.0, wrench = 0.0, dissipated = 0.0, residual = 0.0, squares = 0.0;
  double worst = 0.0, worst_t = PassivityMetrics::kNaN;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const runtime::LogRow &a = rows[k - 1], &b = rows[k];
    if (!in_window(a.t_s, t_begin_s, t_end_s) || !in_window(b.t_s, t_begin_s, t_end_s)) continue;
    ++m.intervals;
    ports += 0.5 * T * (ports_W(a.passivity) + ports_W(b.passivity));
    wrench += 0.5 * T *
              (std::max(0.0, a.passivity.port_power_wrench_W) +
               std::max(0.0, b.passivity.port_power_wrench_W));
    dissipated += 0.5 * T * (dissipation_W(a.passivity) + dissipation_W(b.passivity));
    const double r = residual_W(b.passivity_balance);
    residual += T * r;
    squares += r * r;
    // The first interval sets it; a NaN is the worst and stays.
    if (std::isnan(worst_t) || (!std::isnan(worst) && !(std::abs(r) <= std::abs(worst)))) {
      worst = r;
      worst_t = b.t_s;
    }
  }
  if (m.intervals == 0) return m;
  m.port_energy_J = ports;
  m.wrench_energy_J = wrench;
  m.dissipated_energy_J = dissipated;
  m.residual_energy_J = residual;
  m.residual_rms_W = std::sqrt(squares / m.intervals);
  m.residual_worst_W = worst;
  m.residual_worst_t_s = worst_t;
  m.residual_ratio = dissipated > 0.0 ? residual / dissipated : PassivityMetrics::kNaN;
  return m;
}

}  // namespace aerowrench::experiment
