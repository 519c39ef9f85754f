#include "experiment/fan_passes.hpp"

#include <algorithm>
#include <utility>

namespace aerowrench::experiment {

bool inside_fan_jet(const sim::FanJetParams& fan, const Eigen::Vector3d& p_W_m) {
  const Eigen::Vector3d axis = fan.direction_W.normalized();
  const Eigen::Vector3d d = p_W_m - fan.exit_centre_W_m;
  const double x_m = d.dot(axis);
  if (x_m <= 0.0) return false;
  const double r_m = (d - x_m * axis).norm();
  const double x_core_m = sim::round_jet_core_length_m(fan);
  const double r_core_m = fan.nozzle_radius_m * std::max(0.0, 1.0 - x_m / x_core_m);
  return r_m <= r_core_m + fan.spreading_rate * x_m;
}

FanPassTracker::FanPassTracker(std::vector<sim::FanJetParams> fans)
    : fans_(std::move(fans)), inside_(fans_.size(), 0), passes_(fans_.size()) {}

void FanPassTracker::add(const runtime::LogRow& row) {
  for (std::size_t f = 0; f < fans_.size(); ++f) {
    const bool now = inside_fan_jet(fans_[f], row.p_W_m);
    if (now && inside_[f] == 0) passes_[f].push_back({static_cast<int>(f), row.t_s, row.t_s});
    if (now) passes_[f].back().t_end_s = row.t_s;
    inside_[f] = now ? 1 : 0;
  }
}

std::vector<FanPass> FanPassTracker::passes() const {
  std::vector<FanPass> all;
  for (const std::vector<FanPass>& of_fan : passes_) {
    all.insert(all.end(), of_fan.begin(), of_fan.end());
  }
  return all;
}

std::vector<FanPass> fan_passes(const std::vector<runtime::LogRow>& rows,
                                const std::vector<sim::FanJetParams>& fans) {
  FanPassTracker tracker(fans);
  for (const runtime::LogRow& row : rows) tracker.add(row);
  return tracker.passes();
}

}  // namespace aerowrench::experiment
