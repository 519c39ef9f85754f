// Tests of control/rotor_allocation: the "+" Pelican against RotorMixer (the paper's (3)), the
// round trip B s(mix(w)) = w on seven layouts against a forward model written here, the
// saturation priorities against brute-force searches, and the layout check's refusals.

#include "control/rotor_allocation.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "control/rotor_mixer.hpp"

// Counting malloc for the no-allocation test: glibc's allocator behind a counter (Eigen's heap
// and operator new both end in malloc). Not under the sanitizers, which own malloc.
#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define AEROWRENCH_SANITIZED_MALLOC 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define AEROWRENCH_SANITIZED_MALLOC 1
#endif
#if defined(__GLIBC__) && !defined(AEROWRENCH_SANITIZED_MALLOC)
#define AEROWRENCH_COUNT_MALLOC 1
namespace {
bool g_count_mallocs = false;
int g_mallocs = 0;
}  // namespace
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* malloc(std::size_t size) noexcept {
  if (g_count_mallocs) ++g_mallocs;
  return __libc_malloc(size);
}
#endif

namespace aerowrench::control {
namespace {

const VehicleParams kVehicle{};
const RotorLimits kLimits{100.0, 838.0};
constexpr double kRho = 1.8e-5, kDrag = 8.0e-7;  // ρ [N s²/rad²], c [N m s²/rad²]
constexpr double kMinSpeed = 50.0, kMaxSpeed = 900.0;

double deg(double degrees) { return degrees * std::numbers::pi / 180.0; }

RotorGeometry rotor(int index, const Vec3& position, const Vec3& axis, double spin) {
  return {"arm_" + std::to_string(index) + "_link",
          position,
          axis,
          spin,
          kRho,
          kDrag,
          kMinSpeed,
          kMaxSpeed};
}

// n rotors at angle ψ_i = phase + i 360°/n from x towards y, spins alternating from +1; each
// axis tilted by ±tilt (the sign of its spin) about its arm, towards the tangent (−sin ψ, cos ψ).
std::vector<RotorGeometry> ring(int n, double radius_m, double phase_deg, double tilt_deg = 0) {
  std::vector<RotorGeometry> rotors;
  for (int i = 0; i < n; ++i) {
    const double psi = deg(phase_deg + 360.0 * i / n), spin = i % 2 == 0 ? 1.0 : -1.0;
    const Vec3 tangent(-std::sin(psi), std::cos(psi), 0.0);
    const Vec3 axis =
        std::cos(deg(tilt_deg)) * Vec3(0, 0, -1) + spin * std::sin(deg(tilt_deg)) * tangent;
    rotors.push_back(rotor(i + 1, radius_m * Vec3(std::cos(psi), std::sin(psi), 0.0), axis, spin));
  }
  return rotors;
}

std::vector<RotorGeometry> h_quad() {  // front/back half-span 0.15 m, left/right 0.25 m
  const double a = 0.15, b = 0.25;
  return {rotor(1, {a, b, 0}, {0, 0, -1}, 1), rotor(2, {-a, b, 0}, {0, 0, -1}, -1),
          rotor(3, {-a, -b, 0}, {0, 0, -1}, 1), rotor(4, {a, -b, 0}, {0, 0, -1}, -1)};
}

std::vector<RotorGeometry> coaxial_x8() {  // 4 arms, each an upper/lower pair spinning oppositely
  std::vector<RotorGeometry> rotors;
  for (int arm = 0; arm < 4; ++arm) {
    const double psi = deg(45.0 + 90.0 * arm), spin = arm % 2 == 0 ? 1.0 : -1.0;
    const Vec3 hub(0.25 * std::cos(psi), 0.25 * std::sin(psi), 0.0);
    rotors.push_back(rotor(2 * arm + 1, hub + Vec3(0, 0, -0.04), {0, 0, -1}, spin));
    rotors.push_back(rotor(2 * arm + 2, hub + Vec3(0, 0, 0.04), {0, 0, -1}, -spin));
  }
  return rotors;
}

// Hexa whose rotors are tilted ±20° (the sign of the spin) about the body x axis.
std::vector<RotorGeometry> sideways_tilted_hexa() {
  std::vector<RotorGeometry> rotors = ring(6, 0.25, 0);
  for (RotorGeometry& r : rotors) {
    r.thrust_axis_B = Vec3(0, r.spin_sign * std::sin(deg(20)), -std::cos(deg(20)));
  }
  return rotors;
}

struct Layout {
  std::string name;
  std::vector<RotorGeometry> rotors;
};

std::vector<Layout> layouts() {
  return {{"plus", ring(4, 0.21, 180)},
          {"x_quad", ring(4, 0.21, 45)},
          {"h_quad", h_quad()},
          {"hexa_x6", ring(6, 0.25, 30)},
          {"octo", ring(8, 0.3, 22.5)},
          {"coaxial_x8", coaxial_x8()},
          {"arm_tilted_hexa", ring(6, 0.25, 0, 20)},
          {"sideways_tilted_hexa", sideways_tilted_hexa()}};
}

// Forward model written here: f_i = ρ w² â_i, m_i = r_i × f_i − σ_i c w² â_i, about the origin.
Vec6 forward(const std::vector<RotorGeometry>& rotors, const RotorVector& w) {
  Vec6 wrench = Vec6::Zero();
  for (std::size_t i = 0; i < rotors.size(); ++i) {
    const RotorGeometry& r = rotors[i];
    const Vec3 a = r.thrust_axis_B / r.thrust_axis_B.norm();
    const double s = w(i) * w(i);
    const Vec3 f = r.thrust_coeff_Ns2 * s * a;
    wrench.head<3>() += f;
    wrench.tail<3>() += r.position_B_m.cross(f) - r.spin_sign * r.drag_coeff_Nms2 * s * a;
  }
  return wrench;
}
Vec4 controlled(const Vec6& wrench) { return Vec4(-wrench(2), wrench(3), wrench(4), wrench(5)); }

// B from the forward model (column i: the wrench of s_i = 1) and B⁺ by Eigen's complete
// orthogonal decomposition — neither shares code with the allocation.
struct Decomposition {
  Eigen::MatrixXd B, B_pinv;
  Eigen::VectorXd g, s_min, s_max;
};
Decomposition decompose(const std::vector<RotorGeometry>& rotors) {
  const int n = static_cast<int>(rotors.size());
  Decomposition d;
  d.B.resize(4, n);
  d.s_min.resize(n);
  d.s_max.resize(n);
  for (int i = 0; i < n; ++i) {
    RotorVector w = RotorVector::Zero(n);
    w(i) = 1.0;
    d.B.col(i) = controlled(forward(rotors, w));
    d.s_min(i) = rotors[i].min_speed_radps * rotors[i].min_speed_radps;
    d.s_max(i) = rotors[i].max_speed_radps * rotors[i].max_speed_radps;
  }
  d.B_pinv = d.B.completeOrthogonalDecomposition().pseudoInverse();
  d.g = d.B_pinv.col(0);
  return d;
}

// Thrust that puts every rotor of the layout at 500 rad/s; the moment scales of the layout.
double reference_thrust(const std::vector<RotorGeometry>& rotors) {
  return controlled(forward(rotors, RotorVector::Constant(rotors.size(), 500.0)))(0);
}
double mean_arm(const std::vector<RotorGeometry>& rotors) {
  double sum = 0.0;
  for (const RotorGeometry& r : rotors) sum += r.position_B_m.norm();
  return sum / rotors.size();
}

void expect_within_limits(const RotorVector& w, const std::vector<RotorGeometry>& rotors) {
  for (std::size_t i = 0; i < rotors.size(); ++i) {
    EXPECT_GE(w(i), rotors[i].min_speed_radps) << "rotor " << i + 1;
    EXPECT_LE(w(i), rotors[i].max_speed_radps) << "rotor " << i + 1;
  }
}

std::string layout_error(const std::vector<RotorGeometry>& rotors, double hover_thrust_N) {
  try {
    check_rotor_layout(rotors, hover_thrust_N);
  } catch (const RotorLayoutError& e) {
    return e.what();
  }
  return "";
}

void expect_contains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "\"" << part << "\" not in: " << text;
}

TEST(RotorAllocation, PlusPelicanEffectivenessIsEquation3) {
  const RotorAllocation allocation(plus_quad_rotors(kVehicle, kLimits));
  const double l = kVehicle.arm_length_m, rho = kVehicle.thrust_coeff_Ns2,
               c = kVehicle.drag_coeff_Nms2;
  Eigen::Matrix4d expected;
  expected << rho, rho, rho, rho,  // (3a)
      0, l * rho, 0, -l * rho,     // (3b)
      -l * rho, 0, l * rho, 0,     // (3c)
      c, -c, c, -c;                // (3d)
  EXPECT_LT((allocation.effectiveness() - expected).cwiseAbs().maxCoeff(), 1e-15 * rho);
  // No lateral force from upright rotors.
  EXPECT_EQ(allocation.full_effectiveness().topRows<2>().cwiseAbs().maxCoeff(), 0.0);
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> speed(0.0, 838.0);
  for (int i = 0; i < 100; ++i) {
    const Vec4 w(speed(rng), speed(rng), speed(rng), speed(rng));
    const Vec4 expected_wrench = wrench_from_rotor_speeds(w, kVehicle);
    EXPECT_LT((allocation.wrench_from_speeds(w) - expected_wrench).norm(),
              1e-12 * expected_wrench.norm());
  }
}

// The paper oracle: for the "+" Pelican the general allocation is RotorMixer (3), to rounding.
// Tolerance: |Δw_i| <= 1e-9 w_i (w_i >= w_min = 100 rad/s), achieved wrench to 1e-9 of its scale.
TEST(RotorAllocation, PlusPelicanReproducesRotorMixer) {
  std::mt19937 rng(32);
  const double hover_N = kVehicle.mass_kg * kVehicle.gravity_mps2;
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0.0;
  int saturated = 0, total = 0;
  for (MixerPriority priority :
       {MixerPriority::thrust_roll_pitch_yaw, MixerPriority::roll_pitch_thrust_yaw}) {
    const RotorMixer mixer(kVehicle, kLimits, priority);
    const RotorAllocation allocation(plus_quad_rotors(kVehicle, kLimits), priority);
    for (int i = 0; i < 20000; ++i, ++total) {
      double u = 0.0;
      Vec3 tau;
      switch (i % 5) {
        case 0:  // near hover, mostly feasible
          u = hover_N * (1.0 + 0.5 * unit(rng));
          tau = Vec3(0.3 * unit(rng), 0.3 * unit(rng), 0.05 * unit(rng));
          break;
        case 1:  // anything, mostly saturating
          u = 30.0 + 50.0 * unit(rng);
          tau = Vec3(3.0 * unit(rng), 3.0 * unit(rng), 3.0 * unit(rng));
          break;
        case 2:  // near the thrust limits (0.72 N and 50.6 N)
          u = (unit(rng) > 0 ? 50.6 : 0.72) + 2.0 * unit(rng);
          tau = Vec3(0.5 * unit(rng), 0.5 * unit(rng), 0.1 * unit(rng));
          break;
        case 3:  // yaw heavy, single axes
          u = hover_N * (1.0 + 0.8 * unit(rng));
          tau = Vec3(0.0, unit(rng) > 0 ? 0.4 * unit(rng) : 0.0, 1.5 * unit(rng));
          break;
        default:  // non-finite now and then
          u = hover_N;
          tau = Vec3(unit(rng), unit(rng), 0.1 * unit(rng));
          if (i % 25 == 4) tau(i % 3) = std::nan("");
          if (i % 50 == 9) u = std::numeric_limits<double>::infinity();
      }
      const MixerOutput expected = mixer.mix(u, tau);
      const AllocationOutput got = allocation.mix(u, tau);
      const Vec4 w = got.rotor_speeds_radps;
      for (int k = 0; k < 4; ++k) {
        worst = std::max(worst, std::abs(w(k) - expected.rotor_speeds_radps(k)) /
                                    expected.rotor_speeds_radps(k));
      }
      ASSERT_LT((w - expected.rotor_speeds_radps)
                    .cwiseQuotient(expected.rotor_speeds_radps)
                    .cwiseAbs()
                    .maxCoeff(),
                1e-9)
          << i << " u " << u << " tau " << tau.transpose();
      EXPECT_EQ(got.report.saturated, expected.report.saturated) << i;
      EXPECT_EQ(got.report.input_invalid, expected.report.input_invalid) << i;
      for (int k = 0; k < 4; ++k) {
        EXPECT_EQ(got.report.rotor_at_limit[k], expected.report.rotor_at_limit[k]) << i;
      }
      EXPECT_LT((got.report.achieved - expected.report.achieved).cwiseAbs().maxCoeff(), 1e-9 * 50)
          << i;
      saturated += expected.report.saturated;
    }
  }
  RecordProperty("max_relative_speed_difference", std::to_string(worst));
  std::printf("[ oracle   ] %d requests (%d saturated): max |dw|/w = %.3g\n", total, saturated,
              worst);
  EXPECT_GT(saturated, total / 4);  // saturation exercised
  EXPECT_LT(saturated, total * 3 / 4);
}

TEST(RotorAllocation, RoundTripOnEveryLayout) {
  std::mt19937 rng(33);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const Layout& layout : layouts()) {
    const double u_ref = reference_thrust(layout.rotors), arm = mean_arm(layout.rotors);
    EXPECT_NO_THROW(check_rotor_layout(layout.rotors, u_ref)) << layout.name;
    const double yaw_ref = u_ref * kDrag / kRho;  // Σ c w² at 500 rad/s
    for (MixerPriority priority :
         {MixerPriority::thrust_roll_pitch_yaw, MixerPriority::roll_pitch_thrust_yaw}) {
      const RotorAllocation allocation(layout.rotors, priority);
      for (int i = 0; i < 500; ++i) {
        const Vec4 request(u_ref * (1.0 + 0.2 * unit(rng)), 0.03 * u_ref * arm * unit(rng),
                           0.03 * u_ref * arm * unit(rng), 0.03 * yaw_ref * unit(rng));
        const AllocationOutput out = allocation.mix(request(0), request.tail<3>());
        ASSERT_FALSE(out.report.saturated) << layout.name << " " << i;
        const Vec6 wrench = forward(layout.rotors, out.rotor_speeds_radps);
        const Vec4 error = controlled(wrench) - request;
        EXPECT_LT(std::abs(error(0)), 1e-9 * u_ref) << layout.name;
        EXPECT_LT(error.segment<2>(1).cwiseAbs().maxCoeff(), 1e-9 * u_ref * arm) << layout.name;
        EXPECT_LT(std::abs(error(3)), 1e-9 * yaw_ref) << layout.name;
        EXPECT_LT((out.report.lateral_force_B_N - wrench.head<2>()).norm(), 1e-9 * u_ref);
        if (layout.rotors.size() == 4) {  // B square: the speeds are unique
          const AllocationOutput again =
              allocation.mix(controlled(wrench)(0), controlled(wrench).tail<3>());
          EXPECT_LT((again.rotor_speeds_radps - out.rotor_speeds_radps).cwiseAbs().maxCoeff(),
                    1e-9 * 500);
        }
      }
    }
  }
}

TEST(RotorAllocation, TiltedHexaReportsParasiticLateralForce) {
  const std::vector<RotorGeometry> rotors = sideways_tilted_hexa();
  const RotorAllocation allocation(rotors);
  const double u = reference_thrust(rotors);
  // u and τ are still produced; the lateral force reported is what the rotors do: by hand from
  // the axes (0, σ_i sin 20°, −cos 20°), F_x = 0 and F_y = ρ sin 20° Σ σ_i w_i². (Even hover
  // needs unequal speeds: the reactions −σ_i c a_i all have the pitch part −c sin 20°.)
  for (const Vec3& tau : {Vec3(0.0, 0.0, 0.0), Vec3(0.08, -0.05, 0.05), Vec3(0.0, 0.0, -0.1)}) {
    const AllocationOutput out = allocation.mix(u, tau);
    ASSERT_FALSE(out.report.saturated);
    const Vec6 wrench = forward(rotors, out.rotor_speeds_radps);
    EXPECT_LT((controlled(wrench) - Vec4(u, tau(0), tau(1), tau(2))).cwiseAbs().maxCoeff(), 1e-9);
    double spin_weighted_s = 0.0;
    for (int i = 0; i < 6; ++i) {
      spin_weighted_s += rotors[i].spin_sign * std::pow(out.rotor_speeds_radps(i), 2);
    }
    const Eigen::Vector2d expected(0.0, kRho * std::sin(deg(20)) * spin_weighted_s);
    EXPECT_LT((out.report.lateral_force_B_N - expected).norm(), 1e-12 * u);
    if (tau(2) != 0.0) {  // yaw, made by the σ-pattern, pushes sideways: a real force [N]
      EXPECT_GT(std::abs(out.report.lateral_force_B_N.y()), 0.1) << tau.transpose();
    }
  }
}

TEST(RotorAllocation, ArmTiltedHexaAddsYawAuthorityWithoutLateralForce) {
  // Tilt ±20° about each arm, towards the spin: (r × a)_z = 0.25 sin 20° σ, so each rotor's yaw
  // moment per w² is ρ 0.25 sin 20° + c cos 20° (reaction and lever add). The lateral force
  // ρ sin 20° Σ σ_i s_i (−sin ψ_i, cos ψ_i) is orthogonal to the rows of B (1, sin ψ, cos ψ, σ)
  // on this ring, so no allocation in the row space of B (all of them: s = B⁺w) makes any.
  const std::vector<RotorGeometry> rotors = ring(6, 0.25, 0, 20);
  const RotorAllocation allocation(rotors);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(allocation.effectiveness()(3, i) * rotors[i].spin_sign,
                kRho * 0.25 * std::sin(deg(20)) + kDrag * std::cos(deg(20)), 1e-18);
  }
  const double u = reference_thrust(rotors);
  const AllocationOutput out = allocation.mix(u, Vec3(0.08, -0.05, 0.3));
  EXPECT_LT((controlled(forward(rotors, out.rotor_speeds_radps)) - Vec4(u, 0.08, -0.05, 0.3))
                .cwiseAbs()
                .maxCoeff(),
            1e-9);
  EXPECT_LT(out.report.lateral_force_B_N.norm(), 1e-12 * u);
}

TEST(RotorAllocation, RefusesRankDeficientLayoutsNamingTheRotors) {
  // All spins equal: yaw tied to thrust.
  std::vector<RotorGeometry> same_spin = ring(4, 0.21, 45);
  for (RotorGeometry& r : same_spin) r.spin_sign = -1.0;
  std::string message = layout_error(same_spin, 10.0);
  expect_contains(message, "no independent yaw moment");
  expect_contains(message, "cw seen from above");
  for (int i = 1; i <= 4; ++i) expect_contains(message, "arm_" + std::to_string(i) + "_link");
  EXPECT_THROW(RotorAllocation{same_spin}, RotorLayoutError);

  // X quad with the spins of adjacent rotors equal (+ + − −): the yaw pattern is the roll pattern.
  std::vector<RotorGeometry> adjacent = ring(4, 0.21, 45);
  adjacent[1].spin_sign = 1.0;
  adjacent[2].spin_sign = -1.0;
  message = layout_error(adjacent, 10.0);
  expect_contains(message, "no independent yaw moment (roll moment and yaw moment are tied");
  for (int i = 1; i <= 4; ++i) expect_contains(message, "arm_" + std::to_string(i) + "_link");

  // Hubs on the x axis: no roll moment.
  std::vector<RotorGeometry> collinear;
  for (int i = 0; i < 4; ++i) {
    collinear.push_back(rotor(i + 1, {-0.3 + 0.2 * i, 0, 0}, {0, 0, -1}, i % 2 ? -1.0 : 1.0));
  }
  message = layout_error(collinear, 10.0);
  expect_contains(message, "no roll moment");
  expect_contains(message, "lie on the x axis");
  for (int i = 1; i <= 4; ++i) expect_contains(message, "arm_" + std::to_string(i) + "_link");

  // Hubs coincident off the origin: no roll moment, pitch tied to thrust.
  std::vector<RotorGeometry> coincident = ring(4, 0.21, 45);
  for (RotorGeometry& r : coincident) r.position_B_m = Vec3(0.1, 0.0, -0.02);
  message = layout_error(coincident, 10.0);
  expect_contains(message, "no roll moment");
  expect_contains(message, "no independent pitch moment");
  expect_contains(message, "coincide");
  for (int i = 1; i <= 4; ++i) expect_contains(message, "arm_" + std::to_string(i) + "_link");
}

TEST(RotorAllocation, RefusesALayoutWithoutHoverMargin) {
  // "+" Pelican, hover 11.772 N: w_h = sqrt(11.772/(4ρ)) = 404.35 rad/s. A +δ roll moment,
  // δ = 0.05·11.772·0.21 = 0.1236 N m, needs s_2 = w_h² + δ/(2lρ) = 179850 → 424.09 rad/s.
  const double hover_N = kVehicle.mass_kg * kVehicle.gravity_mps2;
  std::string message = layout_error(plus_quad_rotors(kVehicle, {0.0, 400.0}), hover_N);
  expect_contains(message, "cannot hover");
  for (int i = 1; i <= 4; ++i) {
    expect_contains(message, "rotor " + std::to_string(i) + " (rotor_" + std::to_string(i) +
                                 ") needs 404.4 rad/s > max 400");
  }
  message = layout_error(plus_quad_rotors(kVehicle, {0.0, 420.0}), hover_N);
  expect_contains(message, "+0.1236 N m roll moment");
  expect_contains(message, "rotor 2 (rotor_2) needs 424.1 rad/s > max 420");
  EXPECT_EQ(layout_error(plus_quad_rotors(kVehicle, {0.0, 430.0}), hover_N), "");
  // A minimum speed above hover is refused as well.
  message = layout_error(plus_quad_rotors(kVehicle, {410.0, 838.0}), hover_N);
  expect_contains(message, "needs 404.4 rad/s < min 410");
}

TEST(RotorAllocation, RefusesUnequalHoverNamingMostAndLeastLoadedRotors) {
  // Hexa with rotor 6's spin flipped (+ − + − + +). Minimum-norm hover by hand: s_i = λ0 + λ1
  // cos ψ_i + λ2 sin ψ_i + λ3 σ_i with Σs = S, Σ s cos ψ = Σ s sin ψ = Σ σ s = 0 gives
  // s/S = (5/36, 1/4, 1/18, 1/4, 5/36, 1/6): rotors 2 and 4 carry 25 %, rotor 3 5.556 %.
  std::vector<RotorGeometry> rotors = ring(6, 0.25, 0);
  rotors[5].spin_sign = 1.0;
  const std::string message = layout_error(rotors, reference_thrust(rotors));
  expect_contains(message, "strongly unequal");
  EXPECT_TRUE(message.find("rotor 2 (arm_2_link) carries 25 %") != std::string::npos ||
              message.find("rotor 4 (arm_4_link) carries 25 %") != std::string::npos)
      << message;
  expect_contains(message, "rotor 3 (arm_3_link) 5.556 %");
  expect_contains(message, "max/min 4.5");
  // The same hexa with the standard spins passes.
  EXPECT_EQ(layout_error(ring(6, 0.25, 0), reference_thrust(rotors)), "");
}

// Brute force on the decomposition s = t g + α p + β q from `decompose`: the β in [0, 1] that
// fit at (t, α) form an interval (one pair of bounds per rotor); the box is widened by 1e-9 s_max
// to absorb rounding in values recovered from a result.
struct Search {
  Decomposition d;
  Eigen::VectorXd p, q;
  Search(const std::vector<RotorGeometry>& rotors, const Vec3& tau) : d(decompose(rotors)) {
    p = d.B_pinv.middleCols<2>(1) * tau.head<2>();
    q = d.B_pinv.col(3) * tau(2);
  }
  // Largest feasible β at (t, α), −1 if none.
  double max_beta(double t, double alpha) const {
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < d.g.size(); ++i) {
      const double slack = 1e-9 * d.s_max(i), base = t * d.g(i) + alpha * p(i);
      const double s_lo = d.s_min(i) - slack - base, s_hi = d.s_max(i) + slack - base;
      if (q(i) == 0.0) {
        if (s_lo > 0.0 || s_hi < 0.0) return -1.0;
        continue;
      }
      lo = std::max(lo, std::min(s_lo / q(i), s_hi / q(i)));
      hi = std::min(hi, std::max(s_lo / q(i), s_hi / q(i)));
    }
    return lo <= hi ? hi : -1.0;
  }
  // Largest α on a grid of 1e-4 for which some β fits at t.
  double grid_alpha(double t) const {
    for (int k = 10000; k >= 0; --k) {
      if (max_beta(t, k * 1e-4) >= 0.0) return k * 1e-4;
    }
    return -1.0;
  }
};

TEST(RotorAllocation, ThrustFirstKeepsThrustAndScalesRollPitchTogether) {
  const std::vector<RotorGeometry> rotors = ring(6, 0.25, 30);
  const RotorAllocation allocation(rotors, MixerPriority::thrust_roll_pitch_yaw);
  const double u = 0.9 * reference_thrust(rotors) * (kMaxSpeed * kMaxSpeed) / (500.0 * 500.0);
  const Vec3 tau(1.5, -1.0, 0.02);  // roll/pitch far beyond what fits at 90 % of full thrust
  const AllocationOutput out = allocation.mix(u, tau);
  const Vec4 achieved = controlled(forward(rotors, out.rotor_speeds_radps));
  EXPECT_TRUE(out.report.saturated);
  EXPECT_NEAR(achieved(0), u, 1e-9 * u);  // thrust kept exactly
  const double ratio = achieved(1) / tau(0);
  EXPECT_GT(ratio, 0.05);
  EXPECT_LT(ratio, 0.9);
  EXPECT_NEAR(achieved(2) / tau(1), ratio, 1e-9);  // torque direction kept
  const Search search(rotors, tau);
  const double alpha = search.grid_alpha(u);
  EXPECT_GE(ratio, alpha - 1e-9);  // maximal: no feasible grid point above it
  EXPECT_LT(ratio, alpha + 1e-4 + 1e-9);
  EXPECT_NEAR(achieved(3) / tau(2), search.max_beta(u, ratio), 1e-6);
  expect_within_limits(out.rotor_speeds_radps, rotors);
}

TEST(RotorAllocation, YawIsGivenUpFirst) {
  const std::vector<RotorGeometry> rotors = ring(4, 0.21, 45);  // X quad
  const RotorAllocation allocation(rotors, MixerPriority::thrust_roll_pitch_yaw);
  const double u = reference_thrust(rotors);
  const Vec3 tau(0.2, 0.15, -1.0);  // yaw far beyond 4 c (w_max² − w_min²)/2 ≈ 1.3 N m at hover
  const AllocationOutput out = allocation.mix(u, tau);
  const Vec4 achieved = controlled(forward(rotors, out.rotor_speeds_radps));
  EXPECT_TRUE(out.report.saturated);
  EXPECT_EQ(out.report.roll_pitch_scale, 1.0);
  EXPECT_NEAR(achieved(0), u, 1e-9 * u);
  EXPECT_NEAR(achieved(1), tau(0), 1e-9);
  EXPECT_NEAR(achieved(2), tau(1), 1e-9);
  const double beta = achieved(3) / tau(2);
  EXPECT_GT(beta, 0.0);
  EXPECT_LT(beta, 1.0);
  // Largest β on a grid of 1e-4 that fits at (u, α = 1).
  const Search search(rotors, tau);
  double grid_beta = -1.0;
  for (int k = 10000; k >= 0 && grid_beta < 0.0; --k) {
    const Eigen::VectorXd s = u * search.d.g + search.p + k * 1e-4 * search.q;
    if ((s.array() >= search.d.s_min.array()).all() &&
        (s.array() <= search.d.s_max.array()).all()) {
      grid_beta = k * 1e-4;
    }
  }
  EXPECT_GE(beta, grid_beta - 1e-9);
  EXPECT_LT(beta, grid_beta + 1e-4);
  EXPECT_TRUE(std::any_of(out.report.rotor_at_limit.begin(), out.report.rotor_at_limit.begin() + 4,
                          [](bool b) { return b; }));
}

TEST(RotorAllocation, RollPitchFirstKeepsTorqueAndMovesThrustTheLeast) {
  const std::vector<RotorGeometry> rotors = ring(6, 0.25, 30);
  const RotorAllocation allocation(rotors, MixerPriority::roll_pitch_thrust_yaw);
  const double u = 0.95 * reference_thrust(rotors) * (kMaxSpeed * kMaxSpeed) / (500.0 * 500.0);
  const Vec3 tau(1.5, -1.0, 0.05);
  const AllocationOutput out = allocation.mix(u, tau);
  const Vec4 achieved = controlled(forward(rotors, out.rotor_speeds_radps));
  EXPECT_TRUE(out.report.saturated);
  EXPECT_NEAR(achieved(1), tau(0), 1e-9);  // roll/pitch kept whole
  EXPECT_NEAR(achieved(2), tau(1), 1e-9);
  EXPECT_LT(achieved(0), 0.95 * u);  // thrust given up
  const Search search(rotors, tau);
  const double t = achieved(0);
  ASSERT_GE(search.max_beta(t, 1.0), 0.0);
  const double step = 1e-6 * u;  // one step closer to the request is infeasible
  EXPECT_LT(search.max_beta(t + step, 1.0), 0.0);
  EXPECT_NEAR(achieved(3) / tau(2), search.max_beta(t, 1.0), 1e-6);
}

TEST(RotorAllocation, LimitsAlwaysHoldAndReportIsConsistent) {
  std::mt19937 rng(34);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const Layout& layout : layouts()) {
    const double u_ref = reference_thrust(layout.rotors), arm = mean_arm(layout.rotors);
    for (MixerPriority priority :
         {MixerPriority::thrust_roll_pitch_yaw, MixerPriority::roll_pitch_thrust_yaw}) {
      const RotorAllocation allocation(layout.rotors, priority);
      for (int i = 0; i < 1000; ++i) {
        const Vec4 request(u_ref * (1.5 + 2.0 * unit(rng)), 0.5 * u_ref * arm * unit(rng),
                           0.5 * u_ref * arm * unit(rng), 0.02 * u_ref * unit(rng));
        const AllocationOutput out = allocation.mix(request(0), request.tail<3>());
        expect_within_limits(out.rotor_speeds_radps, layout.rotors);
        const AllocationReport& r = out.report;
        const Vec4 achieved = controlled(forward(layout.rotors, out.rotor_speeds_radps));
        EXPECT_LT((r.achieved - achieved).cwiseAbs().maxCoeff(), 1e-12 * u_ref) << layout.name;
        EXPECT_LT((r.requested - r.achieved - r.given_up).cwiseAbs().maxCoeff(), 1e-12 * u_ref);
        if (!r.saturated) {
          EXPECT_LT(r.given_up.cwiseAbs().maxCoeff(), 1e-9 * u_ref);
        }
        for (int k = 1; k < 4; ++k) {  // torques never reversed nor enlarged
          EXPECT_GE(r.achieved(k) * r.requested(k), -1e-12) << layout.name;
          EXPECT_LE(std::abs(r.achieved(k)), std::abs(r.requested(k)) + 1e-9) << layout.name;
        }
      }
    }
  }
}

TEST(RotorAllocation, NonFiniteRequestGivesMinimumSpeedAndFlag) {
  const RotorAllocation allocation(ring(8, 0.3, 22.5));
  const AllocationOutput out = allocation.mix(10.0, Vec3(0.0, std::nan(""), 0.0));
  EXPECT_TRUE(out.report.input_invalid);
  EXPECT_TRUE(out.report.saturated);
  EXPECT_EQ(out.rotor_speeds_radps.size(), 8);
  EXPECT_LT((out.rotor_speeds_radps.array() - kMinSpeed).abs().maxCoeff(), 1e-12);
}

TEST(RotorAllocation, ValidatesRotorsAndNormalisesAxes) {
  EXPECT_THROW(RotorAllocation{ring(3, 0.2, 0)}, check::ParameterError);
  EXPECT_THROW(RotorAllocation{ring(kMaxRotors + 2, 0.2, 0)}, check::ParameterError);
  EXPECT_NO_THROW(RotorAllocation{ring(kMaxRotors, 0.2, 0)});
  std::vector<RotorGeometry> rotors = ring(4, 0.21, 45);
  rotors[2].thrust_axis_B = Vec3::Zero();
  try {
    RotorAllocation{rotors};
    FAIL() << "zero thrust axis accepted";
  } catch (const check::ParameterError& e) {
    expect_contains(e.what(), "rotor 3 (arm_3_link).thrust_axis_B");
  }
  rotors[2].thrust_axis_B = Vec3(0, 0, -2.5);
  rotors[1].spin_sign = 0.5;
  EXPECT_THROW(RotorAllocation{rotors}, check::ParameterError);
  rotors[1].spin_sign = -1.0;
  const RotorAllocation allocation(rotors);
  EXPECT_EQ(allocation.rotors()[2].thrust_axis_B, Vec3(0, 0, -1));
  EXPECT_LT((allocation.effectiveness() - RotorAllocation(ring(4, 0.21, 45)).effectiveness())
                .cwiseAbs()
                .maxCoeff(),
            1e-20);
  EXPECT_THROW(allocation.wrench_from_speeds(RotorVector::Zero(5)), std::invalid_argument);
  EXPECT_THROW(check_rotor_layout(rotors, -1.0), check::ParameterError);
}

TEST(RotorAllocation, MixDoesNotAllocate) {
#if defined(AEROWRENCH_COUNT_MALLOC)
  const auto mallocs_during = [](const auto& call) {
    g_mallocs = 0;
    g_count_mallocs = true;
    call();
    g_count_mallocs = false;
    return g_mallocs;
  };
  // The counter sees an allocation when there is one.
  EXPECT_GT(mallocs_during([] { Eigen::VectorXd(32).setZero(); }), 0);
  const std::vector<RotorGeometry> rotors = ring(8, 0.3, 22.5);
  const double u = reference_thrust(rotors);
  for (MixerPriority priority :
       {MixerPriority::thrust_roll_pitch_yaw, MixerPriority::roll_pitch_thrust_yaw}) {
    const RotorAllocation allocation(rotors, priority);
    double sum = 0.0;
    EXPECT_EQ(mallocs_during([&] {
                for (const Vec3& tau : {Vec3(0.1, -0.2, 0.01), Vec3(5.0, 3.0, 2.0)}) {
                  const AllocationOutput out = allocation.mix(u, tau);
                  sum += out.rotor_speeds_radps.sum() +
                         allocation.wrench_from_speeds(out.rotor_speeds_radps)(0);
                }
                sum += allocation.mix(std::nan(""), Vec3::Zero()).rotor_speeds_radps.sum();
              }),
              0);
    EXPECT_GT(sum, 0.0);
  }
#else
  GTEST_SKIP() << "malloc is not countable here (not glibc, or a sanitizer owns it)";
#endif
}

}  // namespace
}  // namespace aerowrench::control
