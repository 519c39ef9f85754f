#include "experiment/metrics.hpp"

#include <algorithm>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace aerowrench::experiment {
namespace {

constexpr double kWindowSlack_s = 1e-9;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// The larger of the two, NaN once either is NaN (a diverged run must not look bounded).
double max_or_nan(double a, double b) {
  return std::isnan(a) || std::isnan(b) ? a + b : std::max(a, b);
}

}  // namespace

bool in_window(double t_s, double t_begin_s, double t_end_s) {
  return t_s >= t_begin_s - kWindowSlack_s && t_s <= t_end_s + kWindowSlack_s;
}

namespace {

void check_period(double control_period_s) {
  if (!(control_period_s > 0.0) || !std::isfinite(control_period_s)) {
    std::ostringstream out;
    out << "metrics: control_period_s = " << control_period_s << ": expected a finite value > 0";
    throw std::invalid_argument(out.str());
  }
}

// Row k at t_s must follow row k − 1 at last_t_s by one period.
void check_consecutive(std::size_t k, double t_s, double last_t_s, double control_period_s) {
  const double step_s = t_s - last_t_s;
  if (!(std::abs(step_s - control_period_s) <= 1e-6 * control_period_s)) {
    std::ostringstream out;
    out.precision(12);
    out << "metrics: log row " << k << " at t = " << t_s << " s follows t = " << last_t_s
        << " s: expected consecutive rows " << control_period_s << " s apart";
    throw std::invalid_argument(out.str());
  }
}

// [t_begin_s, t_end_s] with t_begin_s finite and t_end_s >= t_begin_s; t_end_s may be +∞ only
// when open_end.
void check_window(double t_begin_s, double t_end_s, bool open_end) {
  if (!std::isfinite(t_begin_s) || !(t_end_s >= t_begin_s) ||
      (!open_end && !std::isfinite(t_end_s))) {
    std::ostringstream out;
    out << "metrics: window [" << t_begin_s << ", " << t_end_s
        << "] s: expected finite t_begin_s <= t_end_s";
    throw std::invalid_argument(out.str());
  }
}

// The estimator's params, once the window, they and the period are checked.
const control::EstimatorParams& checked(const control::EstimatorParams& estimator, double t_begin_s,
                                        double t_end_s, double control_period_s) {
  check_window(t_begin_s, t_end_s, true);
  estimator.validate();
  check_period(control_period_s);
  return estimator;
}

}  // namespace

std::vector<control::Vec6> filter_truth_like_estimator(const std::vector<runtime::LogRow>& rows,
                                                       const control::EstimatorParams& estimator,
                                                       double control_period_s) {
  estimator.validate();
  check_period(control_period_s);
  control::EstimatorFilter filter(estimator, control_period_s);
  std::vector<control::Vec6> filtered;
  filtered.reserve(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (k > 0) check_consecutive(k, rows[k].t_s, rows[k - 1].t_s, control_period_s);
    filtered.push_back(filter.step(rows[k].truth_paper));  // (10)–(12)
  }
  return filtered;
}

RunMetricsAccumulator::RunMetricsAccumulator(double t_begin_s, double t_end_s,
                                             const control::EstimatorParams& estimator,
                                             double control_period_s)
    : t_begin_s_(t_begin_s),
      t_end_s_(t_end_s),
      period_s_(control_period_s),
      filter_(checked(estimator, t_begin_s, t_end_s, control_period_s), control_period_s) {}

void RunMetricsAccumulator::add(const runtime::LogRow& row) {
  if (rows_seen_ > 0) check_consecutive(rows_seen_, row.t_s, last_t_s_, period_s_);
  ++rows_seen_;
  last_t_s_ = row.t_s;
  const control::Vec6& filtered = filter_.step(row.truth_paper);  // (10)–(12)
  if (!in_window(row.t_s, t_begin_s_, t_end_s_)) return;
  ++n_;
  sum_e_p_ += row.e_p_norm_m;
  sum_e_p2_ += row.e_p_norm_m * row.e_p_norm_m;
  max_e_p_ = max_or_nan(max_e_p_, row.e_p_norm_m);
  sum_e_eta_ += row.e_eta_norm_rad;
  max_e_eta_ = max_or_nan(max_e_eta_, row.e_eta_norm_rad);
  sum_force2_ += (row.f_hat_W_N - row.f_true_W_N).squaredNorm();
  sum_moment2_ += (row.tau_hat_W_Nm - row.tau_true_W_Nm).squaredNorm();
  sum_fidelity2_ += (row.estimate_paper - filtered).squaredNorm();
  sum_reference2_ += filtered.squaredNorm();
  if (row.mixer_saturated) ++saturated_;
}

RunMetrics RunMetricsAccumulator::result() const {
  RunMetrics m;
  m.t_begin_s = t_begin_s_;
  m.t_end_s = t_end_s_;
  m.rows_in_window = n_;
  if (n_ == 0) return m;

  const double count = static_cast<double>(n_);
  m.mean_position_error_m = sum_e_p_ / count;
  m.rms_position_error_m = std::sqrt(sum_e_p2_ / count);
  m.max_position_error_m = max_e_p_;
  m.mean_attitude_error_deg = kDegPerRad * sum_e_eta_ / count;
  m.max_attitude_error_deg = kDegPerRad * max_e_eta_;
  m.estimator_force_rms_error_N = std::sqrt(sum_force2_ / count);
  m.estimator_moment_rms_error_Nm = std::sqrt(sum_moment2_ / count);
  m.estimator_fidelity_rms = std::sqrt(sum_fidelity2_ / count);
  const double reference_rms = std::sqrt(sum_reference2_ / count);
  if (reference_rms >= kFidelityReferenceFloor) {
    m.estimator_fidelity_rel_rms = m.estimator_fidelity_rms / reference_rms;
  }
  m.saturation_fraction = static_cast<double>(saturated_) / count;
  return m;
}

RunMetrics compute_run_metrics(const std::vector<runtime::LogRow>& rows, double t_begin_s,
                               double t_end_s, const control::EstimatorParams& estimator,
                               double control_period_s) {
  check_window(t_begin_s, t_end_s, false);
  RunMetricsAccumulator metrics(t_begin_s, t_end_s, estimator, control_period_s);
  for (const runtime::LogRow& row : rows) metrics.add(row);
  return metrics.result();
}

}  // namespace aerowrench::experiment
