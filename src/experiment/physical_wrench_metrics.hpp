#pragma once
// What the physical wrench split of a run says (runtime/physical_wrench.hpp), over its metrics
// window (in_window of metrics.hpp), from the log rows' LogRow::physical_W, W frame:
// - per source, rms over the window of ‖f‖ and ‖τ‖;
// - the balance: the largest and the rms ‖truth − Σ sources‖ (how well Bullet's step conserves
//   the base's momentum, and what the split cannot attribute);
// - the physical external wrench, joints + aero + contacts — what acts on the base from outside
//   its rigid body and its rotors — and the estimate against it: rms ‖f̂ − f_ext‖, ‖τ̂ − τ_ext‖.
//   The unknown wrench the estimator is built to find adds the actuator and mismatch parts to it.
// For runs with CoSimulationConfig::physical_wrench (other rows hold zeros). No row in the window:
// NaN everywhere.

#include <array>
#include <limits>
#include <vector>

#include "runtime/log_row.hpp"

namespace aerowrench::experiment {

struct SourceWrenchMetrics {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double force_rms_N = kNaN;
  double moment_rms_Nm = kNaN;
};

struct PhysicalWrenchMetrics {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::array<SourceWrenchMetrics, runtime::kWrenchSourceCount> sources;  // WrenchSource order
  SourceWrenchMetrics external;                                          // joints + aero + contacts
  double balance_force_max_N = kNaN;
  double balance_moment_max_Nm = kNaN;
  double balance_force_rms_N = kNaN;
  double balance_moment_rms_Nm = kNaN;
  double estimator_force_rms_error_vs_external_N = kNaN;    // rms ‖f̂ − f_ext‖
  double estimator_moment_rms_error_vs_external_Nm = kNaN;  // rms ‖τ̂ − τ_ext‖
};

PhysicalWrenchMetrics compute_physical_wrench_metrics(const std::vector<runtime::LogRow>& rows,
                                                      double t_begin_s, double t_end_s);

}  // namespace aerowrench::experiment
