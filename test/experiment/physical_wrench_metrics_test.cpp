// The physical wrench metrics (experiment/physical_wrench_metrics.hpp) on hand-made rows whose
// rms values, balance and errors against the external wrench are worked out below.

#include "experiment/physical_wrench_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace aerowrench::experiment {
namespace {

using runtime::LogRow;
using runtime::WrenchSource;

LogRow::SourceWrench& part(LogRow& row, WrenchSource s) {
  return row.physical_W[runtime::source_index(s)];
}

// Two rows in the window, one outside. Row 1: joints f = (3, 4, 0) N, aero f = (0, 0, 1) N,
// actuator f = (0, 0, −2) N, mismatch τ = (0, 0.5, 0) N m; truth = their sum plus 0.01 N in x
// (the balance); estimate (3, 4, 0.5) N. Row 2: all zero, the estimate 1 N in y.
std::vector<LogRow> rows() {
  std::vector<LogRow> out(3);
  out[0].t_s = 0.0;
  out[1].t_s = 0.01;
  out[2].t_s = 0.02;
  LogRow& r = out[1];
  part(r, WrenchSource::joints).f_W_N = {3.0, 4.0, 0.0};
  part(r, WrenchSource::aero).f_W_N = {0.0, 0.0, 1.0};
  part(r, WrenchSource::actuator).f_W_N = {0.0, 0.0, -2.0};
  part(r, WrenchSource::mismatch).tau_W_Nm = {0.0, 0.5, 0.0};
  r.f_true_W_N = {3.01, 4.0, -1.0};
  r.tau_true_W_Nm = {0.0, 0.5, 0.0};
  r.f_hat_W_N = {3.0, 4.0, 0.5};
  out[2].f_hat_W_N = {0.0, 1.0, 0.0};
  part(out[0], WrenchSource::joints).f_W_N = {100.0, 0.0, 0.0};  // outside the window
  return out;
}

TEST(PhysicalWrenchMetrics, RmsBalanceAndErrorAgainstTheExternalWrench) {
  const PhysicalWrenchMetrics m = compute_physical_wrench_metrics(rows(), 0.005, 0.03);
  const auto joints = m.sources[runtime::source_index(WrenchSource::joints)];
  EXPECT_NEAR(joints.force_rms_N, std::sqrt(25.0 / 2.0), 1e-12);
  EXPECT_NEAR(m.sources[runtime::source_index(WrenchSource::mismatch)].moment_rms_Nm,
              std::sqrt(0.25 / 2.0), 1e-12);
  EXPECT_NEAR(m.external.force_rms_N, std::sqrt(26.0 / 2.0), 1e-12);  // (3, 4, 1)
  EXPECT_NEAR(m.balance_force_max_N, 0.01, 1e-12);
  EXPECT_NEAR(m.balance_force_rms_N, std::sqrt(1e-4 / 2.0), 1e-12);
  EXPECT_NEAR(m.balance_moment_max_Nm, 0.0, 1e-15);
  // ‖(3, 4, 0.5) − (3, 4, 1)‖ = 0.5 and ‖(0, 1, 0)‖ = 1.
  EXPECT_NEAR(m.estimator_force_rms_error_vs_external_N, std::sqrt((0.25 + 1.0) / 2.0), 1e-12);
}

TEST(PhysicalWrenchMetrics, AnEmptyWindowGivesNaN) {
  const PhysicalWrenchMetrics m = compute_physical_wrench_metrics(rows(), 5.0, 6.0);
  EXPECT_TRUE(std::isnan(m.external.force_rms_N));
  EXPECT_TRUE(std::isnan(m.balance_force_max_N));
}

}  // namespace
}  // namespace aerowrench::experiment
