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
#include <cstddef>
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

// compute_physical_wrench_metrics one row at a time, keeping none: add() the rows, then result()
// equals it bit for bit. t_end_s may be +∞ (closed by the last row).
class PhysicalWrenchMetricsAccumulator {
 public:
  PhysicalWrenchMetricsAccumulator(double t_begin_s, double t_end_s);
  void add(const runtime::LogRow& row);
  PhysicalWrenchMetrics result() const;

 private:
  // Running sum of squares and maximum of a norm.
  struct NormStats {
    double sum_of_squares = 0.0;
    double max = 0.0;
    void add(double norm);
    double rms(std::size_t n) const;
  };
  double t_begin_s_, t_end_s_;
  std::array<NormStats, runtime::kWrenchSourceCount> source_f_, source_tau_;
  NormStats external_f_, external_tau_, balance_f_, balance_tau_, error_f_, error_tau_;
  std::size_t n_ = 0;
};

}  // namespace aerowrench::experiment
