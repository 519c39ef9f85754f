#pragma once
// When the vehicle was in a fan's jet (case study C's passes): the spans of the log during which
// the base origin p lies inside the jet, for the figures' shading and summary.json `fan_passes`.
//
// Inside: downstream of the exit plane (x > 0, x along the jet axis from the exit centre) and
// within the half-velocity radius, where the mean speed is at least half the speed on the axis
// at the same x: U(x, r) >= U(x, 0) / 2 (sim/aero/disturbance_fan_jet.hpp), i.e.
// r <= r_c(x) + S x in the potential core (x < x_c) and r <= S x beyond it.

#include <vector>

#include "runtime/log_row.hpp"
#include "sim/aero/disturbance_fan_jet.hpp"

namespace aerowrench::experiment {

struct FanPass {
  int fan = 0;             // index among the scenario's fan disturbances
  double t_begin_s = 0.0;  // the first row inside [s]
  double t_end_s = 0.0;    // the last row inside [s]
};

// True when p_W_m [m] lies inside the jet of `fan` as defined above.
bool inside_fan_jet(const sim::FanJetParams& fan, const Eigen::Vector3d& p_W_m);

// The passes through each fan's jet, from the rows' true base positions, in time order per fan
// (all of fan 0's first). A pass still going on at the last row ends there.
std::vector<FanPass> fan_passes(const std::vector<runtime::LogRow>& rows,
                                const std::vector<sim::FanJetParams>& fans);

// fan_passes one row at a time, keeping no row: add() the rows in order; passes() is then
// fan_passes of them.
class FanPassTracker {
 public:
  explicit FanPassTracker(std::vector<sim::FanJetParams> fans);
  void add(const runtime::LogRow& row);
  std::vector<FanPass> passes() const;

 private:
  std::vector<sim::FanJetParams> fans_;
  std::vector<char> inside_;                  // per fan: the last row was inside its jet
  std::vector<std::vector<FanPass>> passes_;  // per fan, in time order
};

}  // namespace aerowrench::experiment
