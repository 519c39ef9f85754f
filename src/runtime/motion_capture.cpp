#include "runtime/motion_capture.hpp"

#include <algorithm>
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
  // At most one frame period (1 / update_rate_hz) [s]: a longer jitter would reorder most
  // frames (model it as latency).
  check::require_in_closed_range(check::field(prefix, "jitter_s"), jitter_s, 0.0,
                                 1.0 / update_rate_hz);
  check::require_in_half_open_range(check::field(prefix, "drop_rate"), drop_rate, 0.0, 1.0);
}

MotionCapture::MotionCapture(const MotionCaptureParams& params, sim::Rng rng, sim::Rng link_rng)
    : params_(params), rng_(rng), link_rng_(link_rng) {
  params_.validate();
}

std::int64_t MotionCapture::newest_arrived(double t_s, std::int64_t j_newest) {
  if (!link_started_) {
    link_first_ = j_newest;
    link_started_ = true;
  }
  const double period_s = 1.0 / params_.update_rate_hz;
  // Draw every frame up to j_newest once, in frame order (the draws do not depend on the calls).
  while (link_first_ + static_cast<std::int64_t>(link_.size()) <= j_newest) {
    const std::int64_t j = link_first_ + static_cast<std::int64_t>(link_.size());
    LinkDraw d;
    d.lost = params_.drop_rate > 0.0 && link_rng_.uniform() < params_.drop_rate;
    const double jitter_s = params_.jitter_s > 0.0 ? params_.jitter_s * link_rng_.uniform() : 0.0;
    d.arrival_s = static_cast<double>(j) * period_s + params_.latency_s + jitter_s;
    link_.push_back(d);
  }
  std::int64_t newest = -1;
  for (std::int64_t j = j_newest; j >= link_first_; --j) {
    const LinkDraw& d = link_[static_cast<std::size_t>(j - link_first_)];
    if (!d.lost && d.arrival_s <= t_s + kSameInstant_s) {
      newest = j;
      break;
    }
  }
  // Frames at or before the one delivered are never delivered: forget their draws (link_first_
  // stays the first frame not forgotten, drawn or not).
  if (newest >= 0) {
    while (link_first_ <= newest) {
      link_.pop_front();
      ++link_first_;
    }
  }
  return newest;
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

double mean_sample_age_s(const MotionCaptureParams& params, double period_s) {
  params.validate();
  check::require_positive("period_s", period_s);
  constexpr int kSamples = 10000;
  const double r = params.update_rate_hz, J = params.jitter_s, p = params.drop_rate;
  // The controller samples at t_j = j T from t = 0; counted from the first frame on.
  const double first = std::ceil(params.latency_s / period_s - 1e-9) + 1.0;
  double sum_age_s = 0.0;
  for (int j = 0; j < kSamples; ++j) {
    const double t_s = (first + j) * period_s;
    const double newest = std::floor((t_s - params.latency_s) * r + 1e-9);
    // Frame k is there if it was not lost and its jitter u ~ U[0, J) is at most
    // t − L − k/r; the newest frame there is the one read. J <= 1/r: within two frames of the
    // newest, every frame has arrived; from there on, frame k − i is read with probability
    // (1 − p) pⁱ: a mean age of (t − k/r) + p / ((1 − p) r).
    double none_newer = 1.0;  // probability that no frame after k is there
    for (double k = newest;; k -= 1.0) {
      const double age_s = t_s - k / r;
      const double slack_s = age_s - params.latency_s;
      const double arrived = J > 0.0 ? std::clamp(slack_s / J, 0.0, 1.0) : 1.0;
      if (arrived >= 1.0) {
        sum_age_s += none_newer * (age_s + p / ((1.0 - p) * r));
        break;
      }
      const double there = (1.0 - p) * arrived;
      sum_age_s += none_newer * there * age_s;
      none_newer *= 1.0 - there;
    }
  }
  return sum_age_s / kSamples;
}

BodyStateWorld MotionCapture::measure(double t_s, const BodyStateWorld& truth) {
  if (!history_.empty() && !(t_s >= history_.back().t_s)) {
    throw std::invalid_argument("motion capture: measure() at t = " + std::to_string(t_s) +
                                " s after t = " + std::to_string(history_.back().t_s) +
                                " s: expected non-decreasing times");
  }
  history_.push_back({t_s, truth.p_W_m, truth.v_W_mps});

  std::int64_t j = static_cast<std::int64_t>(
      std::floor((t_s - params_.latency_s) * params_.update_rate_hz + 1e-9));
  if (has_link()) {
    const std::int64_t arrived = newest_arrived(t_s, j);
    if (arrived >= 0) {
      j = arrived;
    } else if (has_frame_) {
      j = frame_index_;  // nothing newer has arrived: hold
    }
  }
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
