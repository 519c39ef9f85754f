#include "runtime/motion_capture.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "check/parameter_check.hpp"
#include "runtime/sensor_noise.hpp"

namespace aerowrench::runtime {
namespace {

// Frames or calls closer than this are the same instant (t_j = j / rate is rounded) [s].
constexpr double kSameInstant_s = 1e-9;
// The frame index (t − latency)·rate is an int64: with a run of at most 10^6 s
// (co_simulation_config.hpp) these bounds keep it below 2^40.
constexpr double kMaxUpdateRate_hz = 1e5;
constexpr double kMaxLatency_s = 1.0;

}  // namespace

void MotionCaptureParams::validate(std::string_view prefix) const {
  check::require_non_negative(check::field(prefix, "position_noise_std_m"), position_noise_std_m);
  check::require_non_negative(check::field(prefix, "velocity_noise_std_mps"),
                              velocity_noise_std_mps);
  if (!(update_rate_hz > 0.0 && update_rate_hz <= kMaxUpdateRate_hz)) {
    check::fail(check::field(prefix, "update_rate_hz"), update_rate_hz,
                "a value in (0, " + check::number(kMaxUpdateRate_hz) + "]", "Hz");
  }
  check::require_in_closed_range(check::field(prefix, "latency_s"), latency_s, 0.0, kMaxLatency_s);
}

MotionCapture::MotionCapture(const MotionCaptureParams& params, sim::Rng rng)
    : params_(params), rng_(rng) {
  params_.validate();
}

MotionCapture::Sample MotionCapture::truth_at(double t_s) const {
  if (t_s <= history_.front().t_s + kSameInstant_s) return history_.front();
  for (std::size_t i = 1; i < history_.size(); ++i) {
    const Sample& b = history_[i];
    if (std::abs(t_s - b.t_s) <= kSameInstant_s) return b;
    if (t_s < b.t_s) {
      const Sample& a = history_[i - 1];
      const double w = (t_s - a.t_s) / (b.t_s - a.t_s);
      return {t_s, a.p_W_m + w * (b.p_W_m - a.p_W_m), a.v_W_mps + w * (b.v_W_mps - a.v_W_mps)};
    }
  }
  return history_.back();
}

BodyStateWorld MotionCapture::measure(double t_s, const BodyStateWorld& truth) {
  if (!history_.empty() && !(t_s >= history_.back().t_s)) {
    throw std::invalid_argument("motion capture: measure() at t = " + std::to_string(t_s) +
                                " s after t = " + std::to_string(history_.back().t_s) +
                                " s: expected non-decreasing times");
  }
  history_.push_back({t_s, truth.p_W_m, truth.v_W_mps});

  const std::int64_t j = static_cast<std::int64_t>(
      std::floor((t_s - params_.latency_s) * params_.update_rate_hz + 1e-9));
  if (!has_frame_ || j != frame_index_) {
    const Sample exposed = truth_at(static_cast<double>(j) / params_.update_rate_hz);
    held_p_W_m_ = exposed.p_W_m + gaussian_noise(rng_, params_.position_noise_std_m);
    held_v_W_mps_ = exposed.v_W_mps + gaussian_noise(rng_, params_.velocity_noise_std_mps);
    frame_index_ = j;
    has_frame_ = true;
  }
  // Keep the last call at or before the held frame's exposure: later frames are exposed later.
  const double exposed_s = static_cast<double>(frame_index_) / params_.update_rate_hz;
  while (history_.size() > 1 && history_[1].t_s <= exposed_s) history_.pop_front();

  BodyStateWorld measured = truth;
  measured.p_W_m = held_p_W_m_;
  measured.v_W_mps = held_v_W_mps_;
  return measured;
}

}  // namespace aerowrench::runtime
