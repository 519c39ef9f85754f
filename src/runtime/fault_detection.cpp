#include "runtime/fault_detection.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "check/parameter_check.hpp"

namespace aerowrench::runtime {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

void at_least(std::string_view prefix, const char* name, int value, int lower) {
  if (value < lower) {
    throw std::invalid_argument(std::string(prefix) + "." + name + " = " + std::to_string(value) +
                                ": expected an integer >= " + std::to_string(lower));
  }
}

void positive(std::string_view prefix, const char* name, double value) {
  check::require_positive(check::field(prefix, name), value);
}

bool bit_identical(const Vec3& a, const Vec3& b) {
  return std::memcmp(a.data(), b.data(), 3 * sizeof(double)) == 0;
}

bool bit_identical(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return std::memcmp(a.coeffs().data(), b.coeffs().data(), 4 * sizeof(double)) == 0;
}

// Rotation vector of a unit quaternion [rad].
Vec3 rotation_vector(const Eigen::Quaterniond& q) {
  const Eigen::AngleAxisd aa(q.w() < 0 ? Eigen::Quaterniond(-q.coeffs()) : q);
  return aa.angle() * aa.axis();
}

Eigen::Quaterniond exp_map(const Vec3& v) {
  const double angle = v.norm();
  if (angle == 0.0) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle));
}

}  // namespace

void FaultDetectionParams::validate(std::string_view prefix) const {
  at_least(prefix, "dropout_periods", dropout_periods, 1);
  at_least(prefix, "freeze_periods", freeze_periods, 1);
  positive(prefix, "noise_sigma_factor", noise_sigma_factor);
  at_least(prefix, "noise_hits", noise_hits, 1);
  at_least(prefix, "noise_window_periods", noise_window_periods, noise_hits);
  positive(prefix, "rotor_lost_thrust_N", rotor_lost_thrust_N);
  at_least(prefix, "rotor_periods", rotor_periods, 1);
  positive(prefix, "rotor_baseline_time_constant_s", rotor_baseline_time_constant_s);
  positive(prefix, "servo_error_rad", servo_error_rad);
  positive(prefix, "servo_still_radps", servo_still_radps);
  at_least(prefix, "servo_periods", servo_periods, 1);
}

FaultDetector::FaultDetector(const FaultDetectionParams& params, double period_s,
                             const SensorSuiteParams& noise,
                             std::vector<Eigen::Vector2d> rotor_hubs_B_m,
                             std::vector<std::string> servo_joints)
    : params_(params),
      period_s_(period_s),
      noise_(noise),
      rotor_hubs_B_m_(std::move(rotor_hubs_B_m)),
      servo_joints_(std::move(servo_joints)),
      servo_counts_(servo_joints_.size(), 0),
      servo_fired_(servo_joints_.size(), false) {
  params_.validate();
}

void FaultDetector::fire(DetectorKind kind, std::string target, double t_s, std::string message) {
  events_.push_back({kind, std::move(target), t_s, std::move(message)});
}

void FaultDetector::track(SensorTrack& s, FaultSensor sensor, double t_s, bool fresh,
                          bool identical, bool hit) {
  const std::string name(to_string(sensor));
  s.stale_periods = fresh ? 0 : s.stale_periods + 1;
  if (fresh) s.dropout_fired = false;
  if (s.stale_periods > params_.dropout_periods && !s.dropout_fired) {
    s.dropout_fired = true;
    fire(DetectorKind::sensor_dropout, name, t_s,
         "no " + name + " message for " + std::to_string(s.stale_periods) + " periods");
  }
  s.identical_periods = fresh && identical ? s.identical_periods + 1 : 0;
  if (s.identical_periods == 0) s.freeze_fired = false;
  if (s.identical_periods >= params_.freeze_periods && !s.freeze_fired) {
    s.freeze_fired = true;
    fire(DetectorKind::sensor_freeze, name, t_s,
         std::to_string(s.identical_periods) + " " + name + " messages bit-identical");
  }
  if (hit) s.hit_periods.push_back(period_);
  while (!s.hit_periods.empty() &&
         s.hit_periods.front() <= period_ - params_.noise_window_periods) {
    s.hit_periods.erase(s.hit_periods.begin());
  }
  if (s.hit_periods.empty()) s.noise_fired = false;
  if (static_cast<int>(s.hit_periods.size()) >= params_.noise_hits && !s.noise_fired) {
    s.noise_fired = true;
    fire(DetectorKind::noise_burst, name, t_s,
         std::to_string(s.hit_periods.size()) + " " + name + " innovations beyond " +
             num(params_.noise_sigma_factor) + " sigma within " +
             std::to_string(params_.noise_window_periods) + " periods");
  }
}

void FaultDetector::observe_sample(double t_s, const BodyStateWorld& y,
                                   const SampleFreshness& fresh) {
  ++period_;
  if (!last_sample_) {
    last_sample_ = y;
    return;
  }
  const BodyStateWorld& p = *last_sample_;
  const double T = period_s_;
  const double k = params_.noise_sigma_factor;

  const MotionCaptureParams& mc = noise_.motion_capture;
  const Vec3 v_mean = 0.5 * (y.v_W_mps + p.v_W_mps);
  const Vec3 e_p = y.p_W_m - p.p_W_m - T * v_mean;
  bool mocap_hit = false;
  for (int i = 0; i < 3; ++i) {
    const double sigma = std::sqrt(2 * std::pow(mc.position_noise_std_m[i], 2) +
                                   0.5 * T * T * std::pow(mc.velocity_noise_std_mps[i], 2));
    mocap_hit |= std::abs(e_p[i]) > k * sigma + std::abs(v_mean[i]) / mc.update_rate_hz;
  }
  const ImuParams& im = noise_.imu;
  const Vec3 w_mean = 0.5 * (y.omega_W_radps + p.omega_W_radps);
  const Eigen::Quaterniond predicted = exp_map(T * w_mean) * p.q_W_B;
  const Vec3 e_q = rotation_vector(predicted.conjugate() * y.q_W_B);
  bool imu_hit = false;
  for (int i = 0; i < 3; ++i) {
    const double sigma = std::sqrt(2 * std::pow(im.attitude_noise_std_rad[i], 2) +
                                   0.5 * T * T * std::pow(im.rate_noise_std_radps[i], 2));
    imu_hit |= std::abs(e_q[i]) > k * sigma;
  }
  const bool mocap_same = bit_identical(y.p_W_m, p.p_W_m) && bit_identical(y.v_W_mps, p.v_W_mps);
  const bool imu_same =
      bit_identical(y.q_W_B, p.q_W_B) && bit_identical(y.omega_W_radps, p.omega_W_radps);
  track(mocap_, FaultSensor::motion_capture, t_s, fresh.motion_capture, mocap_same,
        fresh.motion_capture && mocap_hit);
  track(imu_, FaultSensor::imu, t_s, fresh.imu, imu_same, fresh.imu && imu_hit);
  last_sample_ = y;
}

void FaultDetector::observe_estimate(double t_s, const control::Vec6& wrench_estimate) {
  const control::Vec3 tau = wrench_estimate.tail<3>();
  if (!tau.allFinite()) return;
  // Not armed over the first baseline time constant of the run: the baseline follows the
  // estimator's start-up towards a constant unknown moment (an arm's weight offset).
  if (!baseline_tau_ || t_s < params_.rotor_baseline_time_constant_s) {
    baseline_tau_ = tau;
    return;
  }
  const control::Vec3 jump = tau - *baseline_tau_;
  const double a = period_s_ / (params_.rotor_baseline_time_constant_s + period_s_);
  *baseline_tau_ += a * jump;

  int best = -1;
  double best_lost = params_.rotor_lost_thrust_N;
  for (int i = 0; i < static_cast<int>(rotor_hubs_B_m_.size()); ++i) {
    const Eigen::Vector2d& r = rotor_hubs_B_m_[static_cast<std::size_t>(i)];
    const double lost = (r.y() * jump[0] - r.x() * jump[1]) / r.squaredNorm();
    if (lost > best_lost) {
      best_lost = lost;
      best = i;
    }
  }
  if (best < 0 || best != rotor_candidate_) {
    rotor_count_ = best < 0 ? 0 : 1;
    rotor_candidate_ = best;
    if (best < 0) rotor_fired_ = false;
  } else {
    ++rotor_count_;
  }
  if (best >= 0 && rotor_count_ >= params_.rotor_periods && !rotor_fired_) {
    rotor_fired_ = true;
    fire(DetectorKind::rotor_thrust_loss, "rotor " + std::to_string(best + 1), t_s,
         "estimated moment: rotor " + std::to_string(best + 1) + " lost " + num(best_lost) +
             " N of thrust for " + std::to_string(rotor_count_) + " periods");
  }
}

void FaultDetector::observe_servos(double t_s, const Eigen::VectorXd& commanded,
                                   const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  for (std::size_t i = 0; i < servo_joints_.size(); ++i) {
    const Eigen::Index j = static_cast<Eigen::Index>(i);
    const double error = commanded[j] - q[j];
    const bool stuck =
        std::abs(error) > params_.servo_error_rad && std::abs(qd[j]) < params_.servo_still_radps;
    servo_counts_[i] = stuck ? servo_counts_[i] + 1 : 0;
    if (!stuck) servo_fired_[i] = false;
    if (servo_counts_[i] >= params_.servo_periods && !servo_fired_[i]) {
      servo_fired_[i] = true;
      fire(DetectorKind::servo_stall, servo_joints_[i], t_s,
           "tracking error " + num(error) + " with |velocity| < " + num(params_.servo_still_radps) +
               " for " + std::to_string(servo_counts_[i]) + " periods");
    }
  }
}

std::string detector_description(DetectorKind kind, const FaultDetectionParams& p) {
  switch (kind) {
    case DetectorKind::rotor_thrust_loss:
      return "estimated moment jump read as lost rotor thrust > " + num(p.rotor_lost_thrust_N) +
             " N for " + std::to_string(p.rotor_periods) + " periods";
    case DetectorKind::sensor_dropout:
      return "no new message for more than " + std::to_string(p.dropout_periods) + " periods";
    case DetectorKind::sensor_freeze:
      return std::to_string(p.freeze_periods) + " consecutive bit-identical messages";
    case DetectorKind::noise_burst:
      return std::to_string(p.noise_hits) + " innovations beyond " + num(p.noise_sigma_factor) +
             " sigma within " + std::to_string(p.noise_window_periods) + " periods";
    case DetectorKind::servo_stall:
      return "tracking error > " + num(p.servo_error_rad) + " with |velocity| < " +
             num(p.servo_still_radps) + " for " + std::to_string(p.servo_periods) + " periods";
  }
  return "";
}

std::vector<FaultRecord> match_faults(const FaultList& faults,
                                      const std::vector<FaultEvent>& events,
                                      const FaultDetectionParams& params) {
  std::vector<FaultRecord> out;
  for (const std::shared_ptr<const Fault>& f : faults) {
    FaultRecord r;
    r.fault = f;
    const std::optional<DetectorKind> detector = f->detector();
    r.detector = detector ? detector_description(*detector, params) : "no detector";
    const std::string target = f->target();
    for (const FaultEvent& e : events) {
      if (detector && e.kind == *detector && e.target == target && e.t_s >= f->start_s - 1e-9) {
        r.detected = true;
        r.detected_at_s = e.t_s;
        r.detector = e.message;
        break;
      }
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace aerowrench::runtime
