#pragma once
// Motion capture (the paper's OptiTrack, Section 7.1): measures the base position and
// translational velocity in the world frame W. Frames are exposed on a fixed grid
// t_j = j / update_rate_hz; frame j carries the true state at its exposure time t_j plus white
// Gaussian noise, and becomes available latency_s later. A call at t returns the newest
// available frame, j = floor((t − latency_s) · update_rate_hz), and holds it until the next
// frame arrives (sample and hold). Orientation and angular velocity pass through unchanged.
//
// The link (the paper relays the frames over WiFi, Section 7.1), off by default: each frame's
// arrival is delayed by a further jitter drawn uniformly from [0, jitter_s), and a frame is lost
// with probability drop_rate, independently per frame. A call then returns the newest frame
// that has arrived (frames may arrive out of order; an older one arriving after a newer one is
// ignored) and holds it while none newer arrives. The link's draws come from a stream of their
// own, so that with jitter_s = 0 and drop_rate = 0 the frames are those without a link, bit for
// bit.
//
// The true state is known only at the calls (once per control period); the state at t_j is
// the linear interpolation between the calls that bracket t_j (exact for a ramp; a frame at a
// call instant, within 1 ns, takes that call's state bit for bit). Frames exposed before the
// first call see the first call's state: the vehicle is taken to be at rest there before t = 0.
//
// Defaults, for an OptiTrack Flex 13 class system (the paper names OptiTrack, not the model):
// - 0.5 mm position noise per axis: OptiTrack advertises sub-millimetre precision for a
//   calibrated room-size volume.
// - 5 mm/s velocity noise per axis: the velocity the ground station streams is a filtered
//   derivative of the position (raw differences of 0.5 mm noise at 120 Hz would be ≈ 85 mm/s).
//   White noise of 5 mm/s at 100 Hz puts m√2·σ_v/T ≈ 0.85 N per sample on the estimator's
//   momentum difference but only ≈ 5 mN rms on f̂ after G(s) of (11) at ω_n = 7 rad/s (a
//   difference of white noise has almost no content below ω_n; computed numerically); it acts
//   mostly on the controller's velocity feedback.
// - 120 Hz: the Flex 13's native frame rate.
// - 5 ms latency: exposure to solved data on the host takes a few ms for these systems
//   (Qualisys measured 6–7 ms end to end at ETH, at 200 Hz); the paper's WiFi relay from the
//   ground station to the vehicle adds more, so 5 ms is the optimistic end.

#include <cstdint>
#include <deque>
#include <string_view>

#include "runtime/state_sensor.hpp"
#include "sim/random.hpp"

namespace aerowrench::runtime {

struct MotionCaptureParams {
  Vec3 position_noise_std_m = Vec3::Constant(0.5e-3);  // per W axis [m]
  Vec3 velocity_noise_std_mps = Vec3::Constant(5e-3);  // per W axis [m/s]
  double update_rate_hz = 120.0;                       // frame rate [Hz]
  double latency_s = 5e-3;                             // exposure → available [s]
  double jitter_s = 0.0;   // extra arrival delay, uniform in [0, jitter_s) per frame [s]
  double drop_rate = 0.0;  // probability that a frame is lost, in [0, 1)

  // Throws std::invalid_argument naming `prefix`.field, its value and the allowed range:
  // noise std >= 0, update_rate_hz > 0, latency_s >= 0, jitter_s in [0, 1 / update_rate_hz]
  // (a larger jitter would reorder most frames: model it as latency), drop_rate in [0, 1) (all
  // finite).
  void validate(std::string_view prefix = "sensors.motion_capture") const;
};

// The mean age t − (exposure time) of the frame a controller sampling every `period_s` reads,
// over 10⁴ samples: for each, the expected age of the newest frame there — not lost
// (probability 1 − p) and arrived (its jitter at most t − latency − exposure), with a past of
// frames long enough that the first frame's start plays no part. Without jitter
// and drops, the latency plus the mean wait on the grid of sample times: 120 Hz frames read at
// 100 Hz with 5 ms latency are 8.33 ms old on average. The gain check's measurement latency
// (control::LoopTiming). Validates params; period_s > 0.
double mean_sample_age_s(const MotionCaptureParams& params, double period_s);

class MotionCapture final : public StateSensor {
 public:
  // Validates params. `rng` is this sensor's own stream (sim::make_stream), `link_rng` its
  // link's (drawn from only with jitter or drops).
  MotionCapture(const MotionCaptureParams& params, sim::Rng rng, sim::Rng link_rng);

  // `truth` with p_W_m and v_W_mps replaced by the newest available frame. t_s must not
  // decrease between calls (throws std::invalid_argument).
  BodyStateWorld measure(double t_s, const BodyStateWorld& truth) override;

  const MotionCaptureParams& params() const { return params_; }

 private:
  struct Sample {
    double t_s;
    Vec3 p_W_m;
    Vec3 v_W_mps;
  };
  // The true position and velocity at t_s, interpolated from history_.
  Sample truth_at(double t_s) const;
  // The newest frame exposed at or before j_newest that has arrived by t_s over the link and is
  // newer than the held one, or -1.
  std::int64_t newest_arrived(double t_s, std::int64_t j_newest);
  bool has_link() const { return params_.jitter_s > 0.0 || params_.drop_rate > 0.0; }

  struct LinkDraw {
    bool lost = false;
    double arrival_s = 0.0;  // exposure + latency + jitter [s]
  };

  MotionCaptureParams params_;
  sim::Rng rng_;
  sim::Rng link_rng_;
  std::deque<LinkDraw> link_;    // frames link_first_ ..., drawn in frame order
  std::int64_t link_first_ = 0;  // the oldest frame that may still be delivered
  bool link_started_ = false;
  std::deque<Sample> history_;  // calls, oldest first, back to the frame last delivered
  bool has_frame_ = false;
  std::int64_t frame_index_ = 0;  // j of the held frame
  Vec3 held_p_W_m_ = Vec3::Zero();
  Vec3 held_v_W_mps_ = Vec3::Zero();
};

}  // namespace aerowrench::runtime
