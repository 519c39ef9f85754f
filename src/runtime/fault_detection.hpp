#pragma once
// The runtime's fault detectors: what it can tell from what it observes (the sensor messages,
// the wrench estimate, the servo encoders and commanded targets), never from the injected
// faults. Each detector fires once per episode (it re-arms when its condition clears) and
// records a FaultEvent; match_faults() pairs each injected fault with the first event of its
// detector (Fault::detector()) and target at or after its start.
//
//  - dropout: no new message of a sensor for more than dropout_periods control periods.
//  - freeze: freeze_periods consecutive messages of a sensor bit-identical to the one before
//    (position and velocity; orientation and angular velocity). Real samples differ by their
//    noise. With noise-free sensors only the motion makes them differ: a symmetric vehicle in a
//    still hover can keep its attitude bit-identical (measured: the ideal Pelican's from t = 0),
//    which the IMU freeze detector flags and which hides a real IMU freeze.
//  - noise burst: the innovation of consecutive samples, e = p_k − p_{k−1} − T·(v_k + v_{k−1})/2
//    per W axis (motion capture) and the body rotation vector from q_{k−1} advanced by
//    T·(ω_k + ω_{k−1})/2 to q_k (IMU), beyond noise_sigma_factor × its nominal std
//    (√(2σ_p² + T²σ_v²/2), √(2σ_att² + T²σ_ω²/2) per component, σ the sensors' nominal std,
//    runtime::nominal_sensor_noise) plus, for the motion capture, |v̄|/update_rate_hz (its
//    frames are not on the control grid), in noise_hits samples within noise_window_periods.
//  - rotor thrust loss: the estimated moment τ̂ (the estimator's Euler-coordinate moment, the
//    body moment near hover) minus its slow baseline (first-order low-pass, time constant
//    rotor_baseline_time_constant_s) is read as the moment of a lost thrust ΔT_i at each rotor
//    of the controller's rotors (hub r_i in the paper body frame, thrust along −z):
//    ΔT̂_i = (r_y·Δτ_x − r_x·Δτ_y)/(r_x² + r_y²); the rotor with the largest ΔT̂_i beyond
//    rotor_lost_thrust_N for rotor_periods consecutive periods has lost thrust. Not armed over
//    the first rotor_baseline_time_constant_s of the run (the estimator's start-up). An arm
//    swinging through its range changes τ̂ too and can trip it (a false alarm, FaultEvent).
//  - servo stall: |commanded target − q| > servo_error_rad while |q̇| < servo_still_radps for
//    servo_periods consecutive periods. A stalled servo that is not commanded to move (a held
//    pose) is not detectable and is reported not detected. servo_error_rad must exceed the
//    servos' static droop under load.

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "control/types.hpp"
#include "runtime/faults/fault.hpp"
#include "runtime/faults/sensor_fault.hpp"
#include "runtime/sensor_suite.hpp"

namespace aerowrench::runtime {

struct FaultDetectionParams {
  int dropout_periods = 2;                      // [periods], >= 1
  int freeze_periods = 3;                       // [periods], >= 1
  double noise_sigma_factor = 5.0;              // k [–], > 0
  int noise_hits = 2;                           // [samples], >= 1
  int noise_window_periods = 10;                // [periods], >= noise_hits
  double rotor_lost_thrust_N = 0.4;             // [N], > 0
  int rotor_periods = 5;                        // [periods], >= 1
  double rotor_baseline_time_constant_s = 2.0;  // [s], > 0
  double servo_error_rad = 0.2;                 // [rad] (prismatic: [m]), > 0
  double servo_still_radps = 0.05;              // [rad/s] (prismatic: [m/s]), > 0
  int servo_periods = 10;                       // [periods], >= 1

  // Throws std::invalid_argument naming `prefix`.field, its value and the allowed range.
  void validate(std::string_view prefix = "fault_detection") const;
};

struct FaultEvent {
  DetectorKind kind = DetectorKind::sensor_dropout;
  std::string target;  // as Fault::target()
  double t_s = 0.0;    // when the detector fired [s]
  std::string message;
};

struct FaultRecord {
  std::shared_ptr<const Fault> fault;
  bool detected = false;
  double detected_at_s = std::numeric_limits<double>::quiet_NaN();
  std::string detector;  // the detector and, when detected, what it saw
};

class FaultDetector {
 public:
  // period_s: the control period T [s]; noise: nominal_sensor_noise() of the sensors;
  // rotor_hubs_B_m: each rotor's hub (x, y) in the paper body frame [m], the controller's
  // rotors; servo_joints: the servos, in the order observe_servos() uses.
  FaultDetector(const FaultDetectionParams& params, double period_s, const SensorSuiteParams& noise,
                std::vector<Eigen::Vector2d> rotor_hubs_B_m, std::vector<std::string> servo_joints);

  // The sample the controller got at t_s, once per period.
  void observe_sample(double t_s, const BodyStateWorld& sample, const SampleFreshness& fresh);
  // The wrench estimate (paper: force in I, moment in Euler coordinates) for the period t_s.
  void observe_estimate(double t_s, const control::Vec6& wrench_estimate);
  // Commanded targets, encoder positions and velocities of the servos at t_s.
  void observe_servos(double t_s, const Eigen::VectorXd& commanded, const Eigen::VectorXd& q,
                      const Eigen::VectorXd& qd);

  const std::vector<FaultEvent>& events() const { return events_; }

 private:
  struct SensorTrack {
    int stale_periods = 0;
    int identical_periods = 0;
    std::vector<int> hit_periods;  // period indices of innovations beyond the threshold
    bool dropout_fired = false, freeze_fired = false, noise_fired = false;
  };
  void fire(DetectorKind kind, std::string target, double t_s, std::string message);
  void track(SensorTrack& s, FaultSensor sensor, double t_s, bool fresh, bool identical, bool hit);

  FaultDetectionParams params_;
  double period_s_;
  SensorSuiteParams noise_;
  std::vector<Eigen::Vector2d> rotor_hubs_B_m_;
  std::vector<std::string> servo_joints_;
  std::vector<FaultEvent> events_;
  int period_ = 0;
  std::optional<BodyStateWorld> last_sample_;
  SensorTrack mocap_, imu_;
  std::optional<control::Vec3> baseline_tau_;
  int rotor_count_ = 0, rotor_candidate_ = -1;
  bool rotor_fired_ = false;
  std::vector<int> servo_counts_;
  std::vector<bool> servo_fired_;
};

// The detector, in words (summary.json "detector" when not detected).
std::string detector_description(DetectorKind kind, const FaultDetectionParams& params);
// Each fault with the first event of its detector and target at t >= start_s − 1 ns.
std::vector<FaultRecord> match_faults(const FaultList& faults,
                                      const std::vector<FaultEvent>& events,
                                      const FaultDetectionParams& params);

}  // namespace aerowrench::runtime
