#pragma once
// The numbers a run is judged by (Section 7.2 and docs/design.md "Ground truth for the estimator"),
// computed from its log rows over a metrics window [t_begin_s, t_end_s]. A row belongs to the
// window when t_begin_s − 1 ns ≤ t_s ≤ t_end_s + 1 ns: both ends inclusive, with 1 ns of slack
// so that t_k = k·T, rounded, does not fall out of a window given in round numbers.
//
// - tracking: ‖p − p_d‖ (LogRow::e_p_norm_m) and ‖η − η_d‖ (e_eta_norm_rad), as in Fig. 3–6(a)(b);
// - estimation error: the estimate against the true unknown wrench, world frame,
//   rms over the window of ‖f̂ − f_true‖ and ‖τ̂ − τ_true‖ (this includes the lag of G(s));
// - implementation fidelity: the estimate against the truth passed through G(s) of (11), in the
//   estimator's own coordinates (LogRow::estimate_paper, truth_paper). This is what (10) says
//   the estimator should produce, so it should be near zero; see filter_truth_like_estimator.
// - saturation: the share of rows in which the mixer clipped a rotor.
// A window with no rows gives rows_in_window = 0 and NaN everywhere else.

#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <vector>

#include "control/types.hpp"
#include "control/wrench_estimator.hpp"
#include "runtime/log_row.hpp"

namespace aerowrench::experiment {

// Whether t_s lies in [t_begin_s, t_end_s], both ends inclusive, 1 ns of slack.
bool in_window(double t_s, double t_begin_s, double t_end_s);

struct RunMetrics {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  double t_begin_s = kNaN;  // the window [s]
  double t_end_s = kNaN;
  std::size_t rows_in_window = 0;

  double mean_position_error_m = kNaN;  // mean of ‖p − p_d‖ [m]
  double rms_position_error_m = kNaN;
  double max_position_error_m = kNaN;
  double mean_attitude_error_deg = kNaN;  // mean of ‖η − η_d‖ [deg]
  double max_attitude_error_deg = kNaN;

  double estimator_force_rms_error_N = kNaN;    // rms of ‖f̂_W − f_true_W‖ [N]
  double estimator_moment_rms_error_Nm = kNaN;  // rms of ‖τ̂_W − τ_true_W‖ [N m]
  // rms over the window of ‖r − G·w‖ over all six components (N and N m mixed, as in (10)).
  double estimator_fidelity_rms = kNaN;
  // estimator_fidelity_rms / rms of ‖G·w‖; NaN when the latter is below
  // kFidelityReferenceFloor (no unknown wrench to speak of: the ratio means nothing).
  double estimator_fidelity_rel_rms = kNaN;

  double saturation_fraction = kNaN;  // rows with mixer_saturated / rows_in_window
};

// rms of ‖G·w‖ below which estimator_fidelity_rel_rms is undefined [N, N m].
inline constexpr double kFidelityReferenceFloor = 1e-9;

// The true unknown wrench of every row, LogRow::truth_paper, passed through G(s) of (11)
// exactly as control::WrenchEstimator discretizes it: per component, z = [e; r] starts at rest
// before the first row, and each row k advances it by z_k = Φ z_{k−1} + Γ w_k with (Φ, Γ) of
// control::discretize_estimator_component for the component's ω_n, ζ and the period T. The
// logged truth of row k is the mean of the unknown wrench over [t_{k−1}, t_k] — the quantity w̄_k
// the estimator reconstructs from momentum — so the result is what the estimator would output if
// its model and sensors were exact. Requires consecutive rows spaced by control_period_s
// (relative tolerance 1e-6); throws std::invalid_argument naming the first row that is not.
std::vector<control::Vec6> filter_truth_like_estimator(const std::vector<runtime::LogRow>& rows,
                                                       const control::EstimatorParams& estimator,
                                                       double control_period_s);

// All metrics over [t_begin_s, t_end_s]. Throws std::invalid_argument if the window is not
// finite or t_end_s < t_begin_s, if the estimator params are invalid, or as
// filter_truth_like_estimator does. The G(s) filter runs over every row from the first, not
// only the window, so the window may begin after the estimator's transient.
RunMetrics compute_run_metrics(const std::vector<runtime::LogRow>& rows, double t_begin_s,
                               double t_end_s, const control::EstimatorParams& estimator,
                               double control_period_s);

// compute_run_metrics one row at a time, as a run produces them, keeping no row: add() the rows
// in order, then result() equals compute_run_metrics of those rows bit for bit. t_end_s may be
// +∞ (a window open at its end, closed by the last row); the constructor throws as
// compute_run_metrics for the rest, add() as filter_truth_like_estimator for a row out of step.
class RunMetricsAccumulator {
 public:
  RunMetricsAccumulator(double t_begin_s, double t_end_s, const control::EstimatorParams& estimator,
                        double control_period_s);
  void add(const runtime::LogRow& row);
  RunMetrics result() const;

 private:
  double t_begin_s_, t_end_s_, period_s_;
  control::EstimatorFilter filter_;  // the truth through G(s)
  std::size_t rows_seen_ = 0;
  double last_t_s_ = 0.0;
  double sum_e_p_ = 0.0, sum_e_p2_ = 0.0, max_e_p_ = 0.0;
  double sum_e_eta_ = 0.0, max_e_eta_ = 0.0;
  double sum_force2_ = 0.0, sum_moment2_ = 0.0;
  double sum_fidelity2_ = 0.0, sum_reference2_ = 0.0;
  std::size_t saturated_ = 0, n_ = 0;
};

// Mean over the rows in [a_s, b_s] of a fixed-size Eigen column, e.g. case C's "f̂_x while held
// in front of the fan": mean_vector(rows, 31.0, 40.0, [](const runtime::LogRow& r) {
// return r.f_hat_W_N; }).x(). All NaN when no row is in the window.
template <class Column>
auto mean_vector(const std::vector<runtime::LogRow>& rows, double a_s, double b_s, Column column) {
  using Vector = std::decay_t<std::invoke_result_t<Column, const runtime::LogRow&>>;
  static_assert(Vector::SizeAtCompileTime > 0, "mean_vector needs a fixed-size Eigen vector");
  Vector sum = Vector::Zero();
  std::size_t count = 0;
  for (const runtime::LogRow& row : rows) {
    if (!in_window(row.t_s, a_s, b_s)) continue;
    sum += column(row);
    ++count;
  }
  if (count == 0) return Vector(Vector::Constant(std::numeric_limits<double>::quiet_NaN()));
  return Vector(sum / static_cast<double>(count));
}

// The same for a scalar column (e.g. [](const runtime::LogRow& r) { return r.thrust_cmd_N; }).
template <class Column>
double mean_scalar(const std::vector<runtime::LogRow>& rows, double a_s, double b_s,
                   Column column) {
  double sum = 0.0;
  std::size_t count = 0;
  for (const runtime::LogRow& row : rows) {
    if (!in_window(row.t_s, a_s, b_s)) continue;
    sum += static_cast<double>(column(row));
    ++count;
  }
  return count == 0 ? std::numeric_limits<double>::quiet_NaN() : sum / static_cast<double>(count);
}

}  // namespace aerowrench::experiment
