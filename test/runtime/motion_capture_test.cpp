#include "runtime/motion_capture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "sim/statistics.hpp"

namespace aerowrench::runtime {
namespace {

constexpr double kPeriod_s = 0.01;  // calls at 100 Hz, as the controller makes them

MotionCaptureParams noiseless(double rate_hz, double latency_s) {
  MotionCaptureParams p;
  p.position_noise_std_m.setZero();
  p.velocity_noise_std_mps.setZero();
  p.update_rate_hz = rate_hz;
  p.latency_s = latency_s;
  return p;
}

// A ramp: p = (1, −2, 0.5)·t + (0.3, 0, 1), v = (0.2, 0.1, −0.4)·t.
BodyStateWorld ramp(double t_s) {
  BodyStateWorld s;
  s.p_W_m = Vec3(1.0, -2.0, 0.5) * t_s + Vec3(0.3, 0.0, 1.0);
  s.v_W_mps = Vec3(0.2, 0.1, -0.4) * t_s;
  s.q_W_B = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Vec3(1.0, 2.0, 3.0).normalized()));
  s.omega_W_radps = Vec3(0.1, -0.2, 0.3);
  return s;
}

TEST(MotionCapture, NoiseStandardDeviationMatchesTheParameters) {
  MotionCaptureParams p;
  p.position_noise_std_m = Vec3(0.5e-3, 1e-3, 2e-3);
  p.velocity_noise_std_mps = Vec3(5e-3, 1e-2, 2e-2);
  p.update_rate_hz = 100.0;
  MotionCapture mocap(p, sim::Rng(42), sim::Rng(42 + 100));
  BodyStateWorld truth = ramp(0.0);
  const int n = 20000;
  std::vector<std::vector<double>> err(6);
  for (int k = 0; k < n; ++k) {
    const BodyStateWorld m = mocap.measure(k * kPeriod_s, truth);
    for (int i = 0; i < 3; ++i) {
      err[i].push_back(m.p_W_m[i] - truth.p_W_m[i]);
      err[3 + i].push_back(m.v_W_mps[i] - truth.v_W_mps[i]);
    }
  }
  for (int i = 0; i < 6; ++i) {
    const double sigma = i < 3 ? p.position_noise_std_m[i] : p.velocity_noise_std_mps[i - 3];
    // The sample std of n normals has a relative spread 1/√(2n) = 0.5%: 3% is 6 of those; the
    // mean's spread is σ/√n = 0.7% of σ: 5% of σ is 7 of those.
    EXPECT_NEAR(std::sqrt(test::sample_variance(err[i])), sigma, 0.03 * sigma) << i;
    EXPECT_NEAR(test::sample_mean(err[i]), 0.0, 0.05 * sigma) << i;
    EXPECT_LT(std::abs(test::sample_autocorrelation(err[i], 1)), 0.03) << i;  // white
  }
}

TEST(MotionCapture, LatencyShiftsARampByExactlyTheLatency) {
  for (const double latency_s : {0.0, 0.005, 0.013}) {
    MotionCapture mocap(noiseless(1000.0, latency_s), sim::Rng(1), sim::Rng(1 + 100));
    for (int k = 0; k < 300; ++k) {
      const double t = k * kPeriod_s;
      const BodyStateWorld m = mocap.measure(t, ramp(t));
      // Frames on the 1 ms grid: the newest available one was exposed at t − latency.
      const double exposed = std::max(0.0, t - latency_s);
      EXPECT_TRUE(m.p_W_m.isApprox(ramp(exposed).p_W_m, 1e-12)) << latency_s << " " << t;
      EXPECT_TRUE(m.v_W_mps.isApprox(ramp(exposed).v_W_mps, 1e-12)) << latency_s << " " << t;
    }
  }
}

TEST(MotionCapture, LatencyOfWholeCallsReturnsTheBufferedTruthBitForBit) {
  MotionCapture mocap(noiseless(100.0, 2 * kPeriod_s), sim::Rng(1), sim::Rng(1 + 100));
  std::vector<BodyStateWorld> truths;
  for (int k = 0; k < 200; ++k) {
    BodyStateWorld truth = ramp(k * kPeriod_s);
    truth.p_W_m += Vec3(std::sin(0.37 * k), std::cos(0.11 * k), 0.01 * k * k);  // not a ramp
    truths.push_back(truth);
    const BodyStateWorld m = mocap.measure(k * kPeriod_s, truth);
    const BodyStateWorld& expected = truths[k >= 2 ? k - 2 : 0];
    EXPECT_EQ(m.p_W_m, expected.p_W_m) << k;
    EXPECT_EQ(m.v_W_mps, expected.v_W_mps) << k;
  }
}

TEST(MotionCapture, SlowUpdateRateHoldsEachFrame) {
  MotionCapture mocap(noiseless(25.0, 0.0), sim::Rng(1), sim::Rng(1 + 100));
  for (int k = 0; k < 100; ++k) {
    const double t = k * kPeriod_s;
    const BodyStateWorld m = mocap.measure(t, ramp(t));
    const double frame_s = (k / 4) * 0.04;  // 25 Hz: a new frame every fourth call
    EXPECT_TRUE(m.p_W_m.isApprox(ramp(frame_s).p_W_m, 1e-12)) << k;
    EXPECT_TRUE(m.v_W_mps.isApprox(ramp(frame_s).v_W_mps, 1e-12)) << k;
  }
}

TEST(MotionCapture, HeldFrameKeepsItsNoise) {
  MotionCaptureParams p;
  p.update_rate_hz = 20.0;
  p.latency_s = 0.0;
  MotionCapture mocap(p, sim::Rng(3), sim::Rng(3 + 100));
  const BodyStateWorld truth = ramp(0.0);
  Vec3 first = Vec3::Zero();
  for (int k = 0; k < 5; ++k) {
    const BodyStateWorld m = mocap.measure(k * kPeriod_s, truth);
    if (k == 0) first = m.p_W_m;
    EXPECT_EQ(m.p_W_m, first) << k;  // frame 0 held over [0, 0.05)
  }
  EXPECT_NE(mocap.measure(0.05, truth).p_W_m, first);  // frame 1, new noise
}

TEST(MotionCapture, OrientationAndRatePassThrough) {
  MotionCapture mocap(MotionCaptureParams{}, sim::Rng(5), sim::Rng(5 + 100));
  const BodyStateWorld truth = ramp(0.4);
  const BodyStateWorld m = mocap.measure(0.0, truth);
  EXPECT_EQ(m.q_W_B.coeffs(), truth.q_W_B.coeffs());
  EXPECT_EQ(m.omega_W_radps, truth.omega_W_radps);
}

TEST(MotionCapture, SameSeedSameSequenceOtherSeedOther) {
  auto sequence = [](std::uint64_t seed) {
    MotionCapture mocap(MotionCaptureParams{}, sim::Rng(seed), sim::Rng(seed + 100));
    std::vector<double> out;
    for (int k = 0; k < 50; ++k) {
      const BodyStateWorld m = mocap.measure(k * kPeriod_s, ramp(k * kPeriod_s));
      for (int i = 0; i < 3; ++i) out.push_back(m.p_W_m[i]);
    }
    return out;
  };
  EXPECT_EQ(sequence(11), sequence(11));
  EXPECT_NE(sequence(11), sequence(12));
}

TEST(MotionCapture, RejectsBadParametersAndTimeGoingBack) {
  MotionCaptureParams p;
  p.update_rate_hz = 0.0;
  EXPECT_THROW(
      {
        try {
          p.validate();
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("sensors.motion_capture.update_rate_hz"),
                    std::string::npos)
              << e.what();
          throw;
        }
      },
      std::invalid_argument);
  p = MotionCaptureParams{};
  p.position_noise_std_m.y() = -1.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = MotionCaptureParams{};
  p.latency_s = -0.001;
  EXPECT_THROW(MotionCapture(p, sim::Rng(1), sim::Rng(2)), std::invalid_argument);
  MotionCapture mocap(MotionCaptureParams{}, sim::Rng(1), sim::Rng(1 + 100));
  mocap.measure(0.02, ramp(0.02));
  EXPECT_THROW(mocap.measure(0.01, ramp(0.01)), std::invalid_argument);
}

// The age of the frame a call returns on the ramp, from its position: t − t_j [s].
double frame_age_s(double t_s, const BodyStateWorld& measured) {
  return t_s - (measured.p_W_m.x() - 0.3);
}

// Frames lost with probability 0.3 are held over: with frames and calls at 100 Hz and no
// latency, a call gets the newest frame with probability 0.7 and one k periods older with
// 0.7 · 0.3^k (20 000 calls: binomial σ 0.003 on the fractions, checked to 0.012).
TEST(MotionCapture, LostFramesAreHeldOver) {
  MotionCaptureParams p = noiseless(100.0, 0.0);
  p.drop_rate = 0.3;
  MotionCapture mocap(p, sim::Rng(7), sim::Rng(8));
  const int n = 20000;
  int newest = 0, two_or_more_old = 0;
  for (int k = 0; k < n; ++k) {
    const double t = k * kPeriod_s;
    const double age_periods = frame_age_s(t, mocap.measure(t, ramp(t))) / kPeriod_s;
    ASSERT_NEAR(age_periods, std::round(age_periods), 1e-6) << "a frame off the grid at " << t;
    ASSERT_GE(age_periods, -1e-9);
    if (age_periods < 0.5) ++newest;
    if (age_periods > 1.5) ++two_or_more_old;
  }
  EXPECT_NEAR(newest / double(n), 0.7, 0.012);
  EXPECT_NEAR(two_or_more_old / double(n), 0.09, 0.012);
}

// Arrival jitter uniform in [0, 5 ms) on 100 Hz frames, called at 1 kHz without latency: at a
// call s = 0, 1, ..., 9 ms after the newest exposure, that frame has arrived with probability
// min(s / 5 ms, 1), 0.70 on average. A frame is never older than one period plus the jitter.
TEST(MotionCapture, JitteredFramesArriveLater) {
  MotionCaptureParams p = noiseless(100.0, 0.0);
  p.jitter_s = 0.005;
  MotionCapture mocap(p, sim::Rng(9), sim::Rng(10));
  const double dt = 1e-3;
  const int n = 20000;
  int newest = 0;
  double oldest_s = 0.0;
  for (int k = 0; k < n; ++k) {
    const double t = k * dt;
    const double age_s = frame_age_s(t, mocap.measure(t, ramp(t)));
    const double since_exposure_s = t - std::floor(t * 100.0 + 1e-9) / 100.0;
    if (std::abs(age_s - since_exposure_s) < 1e-6) ++newest;
    if (k > 10) oldest_s = std::max(oldest_s, age_s);
  }
  EXPECT_NEAR(newest / double(n), 0.70, 0.015);
  EXPECT_LE(oldest_s, 0.01 + 0.005 + 1e-6);
  EXPECT_GT(oldest_s, 0.01);  // some frame came late enough that its predecessor was held on
}

// The gain check's latency is the mean age of the frames the sensor gives at the control
// rate: measured on a ramp over 2·10⁴ periods, for the default (120 Hz, 5 ms), frames on the
// sample grid with a latency between, and a WiFi-like link with jitter and lost frames.
TEST(MotionCapture, MeanSampleAgeIsTheMeanAgeOfTheFramesRead) {
  MotionCaptureParams wifi = noiseless(120.0, 0.02);
  wifi.jitter_s = 0.006;
  wifi.drop_rate = 0.05;
  for (const MotionCaptureParams& p : {noiseless(120.0, 0.005), noiseless(100.0, 0.005), wifi}) {
    MotionCapture mocap(p, sim::Rng(3), sim::Rng(4));
    const int n = 20000;
    double sum_age_s = 0.0;
    int counted = 0;
    for (int k = 0; k < n; ++k) {
      const double t = k * kPeriod_s;
      const double age_s = frame_age_s(t, mocap.measure(t, ramp(t)));
      if (t >= p.latency_s + p.jitter_s + 0.05) {  // after the first frames have arrived
        sum_age_s += age_s;
        ++counted;
      }
    }
    // Random parts: the age's spread is below a frame period (8.3 ms), so the mean of 2·10⁴
    // is within 0.06 ms (1σ) of its expectation; 0.25 ms is 4 of those.
    const bool random = p.jitter_s > 0 || p.drop_rate > 0;
    EXPECT_NEAR(sum_age_s / counted, mean_sample_age_s(p, kPeriod_s), random ? 2.5e-4 : 1e-9)
        << p.update_rate_hz << " Hz, " << p.latency_s << " s";
  }
  EXPECT_NEAR(mean_sample_age_s(noiseless(120.0, 0.005), kPeriod_s), 0.005 + 0.4 / 120.0, 1e-12);
  EXPECT_NEAR(mean_sample_age_s(noiseless(100.0, 0.005), kPeriod_s), 0.010, 1e-12);
}

// With jitter and drops, two sensors with the same streams give the same frames bit for bit.
TEST(MotionCapture, TheLinkIsDeterministic) {
  MotionCaptureParams p;
  p.jitter_s = 0.004;
  p.drop_rate = 0.2;
  MotionCapture a(p, sim::Rng(11), sim::Rng(12)), b(p, sim::Rng(11), sim::Rng(12));
  for (int k = 0; k < 2000; ++k) {
    const double t = k * kPeriod_s;
    const BodyStateWorld ma = a.measure(t, ramp(t)), mb = b.measure(t, ramp(t));
    ASSERT_EQ(ma.p_W_m, mb.p_W_m) << t;
    ASSERT_EQ(ma.v_W_mps, mb.v_W_mps) << t;
  }
}

TEST(MotionCapture, LinkParametersAreChecked) {
  MotionCaptureParams p;
  p.jitter_s = 1.5 / p.update_rate_hz;
  try {
    p.validate();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sensors.motion_capture.jitter_s = 0.0125"),
              std::string::npos)
        << e.what();
  }
  p.jitter_s = -1e-3;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p.jitter_s = 0.0;
  p.drop_rate = 1.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p.drop_rate = -0.1;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p.drop_rate = 0.99;
  EXPECT_NO_THROW(p.validate());
}

}  // namespace
}  // namespace aerowrench::runtime
