#pragma once
// A field of air velocity in the world frame W (z up): what an aerodynamic model samples at
// points of the vehicle to get the air velocity relative to it. Implementations: Wind
// (uniform mean wind + Dryden turbulence), FanJet (a turbulent round jet), and CombinedAirFlow
// (their sum; empty = still air).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

namespace aerowrench::sim {

class AirFlow {
 public:
  virtual ~AirFlow() = default;
  // Advances the flow's random processes to t_s [s]; t_s must not decrease between calls
  // (std::invalid_argument otherwise). Deterministic flows ignore it.
  virtual void advance_to(double t_s) = 0;
  // Velocity of the air [m/s] at the world point p_W_m [m], at the time of the last advance_to.
  virtual Eigen::Vector3d air_velocity_W(const Eigen::Vector3d& p_W_m) const = 0;
};

// The superposition of several flows (velocities add). With none it is still air.
class CombinedAirFlow final : public AirFlow {
 public:
  void add(std::unique_ptr<AirFlow> flow);  // throws std::invalid_argument for nullptr
  std::size_t size() const { return flows_.size(); }

  void advance_to(double t_s) override;
  Eigen::Vector3d air_velocity_W(const Eigen::Vector3d& p_W_m) const override;

 private:
  std::vector<std::unique_ptr<AirFlow>> flows_;
};

}  // namespace aerowrench::sim
