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

std::vector<control::Vec6> filter_truth_like_estimator(const std::vector<runtime::LogRow>& rows,
                                                       const control::EstimatorParams& estimator,
                                                       double control_period_s) {
  estimator.validate();
  if (!(control_period_s > 0.0) || !std::isfinite(control_period_s)) {
    std::ostringstream out;
    out << "metrics: control_period_s = " << control_period_s << ": expected a finite value > 0";
    throw std::invalid_argument(out.str());
  }
  control::EstimatorFilter filter(estimator, control_period_s);
  std::vector<control::Vec6> filtered;
  filtered.reserve(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (k > 0) {
      const double step_s = rows[k].t_s - rows[k - 1].t_s;
      if (!(std::abs(step_s - control_period_s) <= 1e-6 * control_period_s)) {
        std::ostringstream out;
        out.precision(12);
        out << "metrics: log row " << k << " at t = " << rows[k].t_s
            << " s follows t = " << rows[k - 1].t_s << " s: expected consecutive rows "
            << control_period_s << " s apart";
        throw std::invalid_argument(out.str());
      }
    }
    filtered.push_back(filter.step(rows[k].truth_paper));  // (10)–(12)
  }
  return filtered;
}

RunMetrics compute_run_metrics(const std::vector<runtime::LogRow>& rows, double t_begin_s,
                               double t_end_s, const control::EstimatorParams& estimator,
                               double control_period_s) {
  if (!std::isfinite(t_begin_s) || !std::isfinite(t_end_s) || t_end_s < t_begin_s) {
    std::ostringstream out;
    out << "metrics: window [" << t_begin_s << ", " << t_end_s
        << "] s: expected finite t_begin_s <= t_end_s";
    throw std::invalid_argument(out.str());
  }
  const std::vector<control::Vec6> filtered =
      filter_truth_like_estimator(rows, estimator, control_period_s);

  RunMetrics m;
  m.t_begin_s = t_begin_s;
  m.t_end_s = t_end_s;
  double sum_e_p = 0.0, sum_e_p2 = 0.0, max_e_p = 0.0;
  double sum_e_eta = 0.0, max_e_eta = 0.0;
  double sum_force2 = 0.0, sum_moment2 = 0.0;
  double sum_fidelity2 = 0.0, sum_reference2 = 0.0;
  std::size_t saturated = 0, n = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const runtime::LogRow& row = rows[k];
    if (!in_window(row.t_s, t_begin_s, t_end_s)) continue;
    ++n;
    sum_e_p += row.e_p_norm_m;
    sum_e_p2 += row.e_p_norm_m * row.e_p_norm_m;
    max_e_p = max_or_nan(max_e_p, row.e_p_norm_m);
    sum_e_eta += row.e_eta_norm_rad;
    max_e_eta = max_or_nan(max_e_eta, row.e_eta_norm_rad);
    sum_force2 += (row.f_hat_W_N - row.f_true_W_N).squaredNorm();
    sum_moment2 += (row.tau_hat_W_Nm - row.tau_true_W_Nm).squaredNorm();
    sum_fidelity2 += (row.estimate_paper - filtered[k]).squaredNorm();
    sum_reference2 += filtered[k].squaredNorm();
    if (row.mixer_saturated) ++saturated;
  }
  m.rows_in_window = n;
  if (n == 0) return m;

  const double count = static_cast<double>(n);
  m.mean_position_error_m = sum_e_p / count;
  m.rms_position_error_m = std::sqrt(sum_e_p2 / count);
  m.max_position_error_m = max_e_p;
  m.mean_attitude_error_deg = kDegPerRad * sum_e_eta / count;
  m.max_attitude_error_deg = kDegPerRad * max_e_eta;
  m.estimator_force_rms_error_N = std::sqrt(sum_force2 / count);
  m.estimator_moment_rms_error_Nm = std::sqrt(sum_moment2 / count);
  m.estimator_fidelity_rms = std::sqrt(sum_fidelity2 / count);
  const double reference_rms = std::sqrt(sum_reference2 / count);
  if (reference_rms >= kFidelityReferenceFloor) {
    m.estimator_fidelity_rel_rms = m.estimator_fidelity_rms / reference_rms;
  }
  m.saturation_fraction = static_cast<double>(saturated) / count;
  return m;
}

}  // namespace aerowrench::experiment
