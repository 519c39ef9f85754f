#pragma once
// The energy balance of a run (docs/passivity.md) summed over its metrics window, from the log
// rows' passivity terms (runtime::LogRow::passivity, passivity_balance). An interval
// [t_{k−1}, t_k] counts when both of its rows lie in the window (in_window of metrics.hpp);
// energies integrate by the trapezoidal rule over the intervals, as the residual does. No interval
// in the window: every field NaN.

#include <limits>
#include <optional>
#include <vector>

#include "runtime/log_row.hpp"

namespace aerowrench::experiment {

struct PassivityMetrics {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  int intervals = 0;
  double port_energy_J = kNaN;  // ∫ ė_pᵀ(u δ + f̃) + v_ηᵀτ̃ dt, net
  double wrench_energy_J = kNaN;  // ∫ max(0, ė_pᵀf̃ + v_ηᵀτ̃) dt: injected by the unknown wrench
  double dissipated_energy_J = kNaN;  // ∫ ė_pᵀD_p ė_p + v_ηᵀD_o v_η + ν e_ηᵀK_o e_η dt
  double residual_energy_J = kNaN;    // ∫ residual dt = ΔS − ∫(P − D) dt
  double residual_rms_W = kNaN;       // rms over the intervals of the total residual
  double residual_worst_W = kNaN;     // the total residual of the interval with the largest |·|
  double residual_worst_t_s = kNaN;  // the end t_k of that interval
  // residual_energy_J / dissipated_energy_J (NaN when nothing was dissipated): ≥ 1, the
  // implementation injected as much as the controller dissipated.
  double residual_ratio = kNaN;
};

// rows spaced by control_period_s [s] (the run's log rows, in order).
PassivityMetrics compute_passivity_metrics(const std::vector<runtime::LogRow>& rows,
                                           double t_begin_s, double t_end_s,
                                           double control_period_s);

// compute_passivity_metrics one row at a time, keeping only the last: add() the rows in order,
// then result() equals it bit for bit. t_end_s may be +∞ (closed by the last row).
class PassivityMetricsAccumulator {
 public:
  PassivityMetricsAccumulator(double t_begin_s, double t_end_s, double control_period_s);
  void add(const runtime::LogRow& row);
  PassivityMetrics result() const;

 private:
  double t_begin_s_, t_end_s_, period_s_;
  struct Previous {
    double t_s;
    control::PassivityTerms terms;
  };
  std::optional<Previous> previous_;  // the row before the next one
  int intervals_ = 0;
  double ports_ = 0.0, wrench_ = 0.0, dissipated_ = 0.0, residual_ = 0.0, squares_ = 0.0;
  double worst_ = 0.0, worst_t_ = PassivityMetrics::kNaN;
};

}  // namespace aerowrench::experiment
