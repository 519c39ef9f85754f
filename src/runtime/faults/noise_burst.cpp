#include "runtime/faults/noise_burst.hpp"

#include <cmath>

#include "check/parameter_check.hpp"
#include "runtime/sensor_noise.hpp"
#include "sim/random.hpp"

namespace aerowrench::runtime {
namespace {

class NoiseBurstEffect final : public FaultEffect {
 public:
  NoiseBurstEffect(const NoiseBurst& fault, const FaultRun& run)
      : fault_(fault),
        rng_(sim::make_stream(run.seed, "fault.noise_burst", run.index)),
        mocap_noise_(run.noise.motion_capture),
        imu_noise_(run.noise.imu) {}

  void corrupt_sample(double t_s, BodyStateWorld& sample) override {
    if (!fault_.active(t_s)) return;
    const double extra = std::sqrt(fault_.noise_scale * fault_.noise_scale - 1.0);
    if (fault_.sensor == FaultSensor::motion_capture) {
      sample.p_W_m += gaussian_noise(rng_, extra * mocap_noise_.position_noise_std_m);
      sample.v_W_mps += gaussian_noise(rng_, extra * mocap_noise_.velocity_noise_std_mps);
    } else {
      const Vec3 omega_B = sample.q_W_B.conjugate() * sample.omega_W_radps;
      sample.q_W_B = sample.q_W_B * rotation_from_vector(gaussian_noise(
                                        rng_, extra * imu_noise_.attitude_noise_std_rad));
      sample.omega_W_radps =
          sample.q_W_B * (omega_B + gaussian_noise(rng_, extra * imu_noise_.rate_noise_std_radps));
    }
  }

 private:
  NoiseBurst fault_;
  sim::Rng rng_;
  MotionCaptureParams mocap_noise_;  // σ [m, m/s]
  ImuParams imu_noise_;              // σ [rad, rad/s]
};

}  // namespace

void NoiseBurst::check_params(std::string_view prefix) const {
  check::require_greater_than(check::field(prefix, "noise_scale"), noise_scale, 1.0);
  check::require_finite(check::field(prefix, "noise_scale"), noise_scale);
}

std::unique_ptr<FaultEffect> NoiseBurst::start(const FaultRun& run) const {
  return std::make_unique<NoiseBurstEffect>(*this, run);
}

}  // namespace aerowrench::runtime
