#include "control/rotor_allocation.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace aerowrench::control {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr const char* kComponentName[4] = {"thrust", "roll moment", "pitch moment", "yaw moment"};

struct Interval {
  double lo = -kInf;
  double hi = kInf;
};

// The value nearest `v` in [lo, hi]; lo when the interval is empty (by rounding only).
double clamp_into(double v, const Interval& x) { return std::clamp(v, x.lo, std::max(x.lo, x.hi)); }

// The x for which some y in `y_box` satisfies lo_i <= a_i x + b_i y <= hi_i for every rotor i:
// Fourier–Motzkin elimination of y (every lower bound on y below every upper bound), exact.
// Rows with a_i = b_i = 0 and pairs whose condition does not involve x (bounds parallel to within
// 1e-12 of their slopes, i.e. to rounding, as rotors 2 and 4 of the "+" are) are constant: they
// hold at the previous step's solution by construction (up to rounding) and are skipped.
Interval feasible_x(const RotorVector& a, const RotorVector& b, const RotorVector& lo,
                    const RotorVector& hi, const Interval& y_box) {
  struct Affine {
    double c, d;  // c + d x
  };
  std::array<Affine, kMaxRotors + 1> lower, upper;
  int n_lower = 0, n_upper = 0;
  if (std::isfinite(y_box.lo)) lower[n_lower++] = {y_box.lo, 0.0};
  if (std::isfinite(y_box.hi)) upper[n_upper++] = {y_box.hi, 0.0};
  Interval x;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    if (b(i) != 0.0) {  // y >= or <= (lo_i − a_i x)/b_i and (hi_i − a_i x)/b_i
      const Affine from_lo{lo(i) / b(i), -a(i) / b(i)}, from_hi{hi(i) / b(i), -a(i) / b(i)};
      lower[n_lower++] = b(i) > 0.0 ? from_lo : from_hi;
      upper[n_upper++] = b(i) > 0.0 ? from_hi : from_lo;
    } else if (a(i) > 0.0) {
      x.lo = std::max(x.lo, lo(i) / a(i));
      x.hi = std::min(x.hi, hi(i) / a(i));
    } else if (a(i) < 0.0) {
      x.lo = std::max(x.lo, hi(i) / a(i));
      x.hi = std::min(x.hi, lo(i) / a(i));
    }
  }
  for (int j = 0; j < n_lower; ++j) {
    for (int k = 0; k < n_upper; ++k) {  // lower_j(x) <= upper_k(x)  ⇔  slope x <= room
      const double slope = lower[j].d - upper[k].d, room = upper[k].c - lower[j].c;
      if (std::abs(slope) <= 1e-12 * (std::abs(lower[j].d) + std::abs(upper[k].d))) continue;
      if (slope > 0.0) x.hi = std::min(x.hi, room / slope);
      if (slope < 0.0) x.lo = std::max(x.lo, room / slope);
    }
  }
  return x;
}

std::string format_number(double v) {
  std::ostringstream out;
  out.precision(4);
  out << v;
  return out.str();
}

std::string format_vec(const Vec3& v) {
  std::ostringstream out;
  out.precision(4);
  out << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return out.str();
}

std::string rotor_label(const std::vector<RotorGeometry>& rotors, int i) {
  return std::to_string(i + 1) + " (" + rotors[i].name + ")";
}

// "rotors 1 (a), 2 (b) and 3 (c)"
std::string rotor_list(const std::vector<RotorGeometry>& rotors) {
  std::string text = "rotors ";
  const int n = static_cast<int>(rotors.size());
  for (int i = 0; i < n; ++i) {
    if (i > 0) text += i + 1 == n ? " and " : ", ";
    text += rotor_label(rotors, i);
  }
  return text;
}

std::string join_names(const std::vector<int>& components) {
  std::string text;
  for (std::size_t k = 0; k < components.size(); ++k) {
    if (k > 0) text += k + 1 == components.size() ? " and " : ", ";
    text += kComponentName[components[k]];
  }
  return text;
}

// The likely geometric cause of a rank-deficient B, naming the rotors.
std::string rank_cause(const std::vector<RotorGeometry>& rotors) {
  const int n = static_cast<int>(rotors.size());
  bool same_spin = true, parallel_axes = true, upright = true;
  Vec3 mean = Vec3::Zero();
  for (const RotorGeometry& r : rotors) mean += r.position_B_m / n;
  Eigen::Matrix3Xd spread(3, n);
  for (int i = 0; i < n; ++i) {
    same_spin = same_spin && rotors[i].spin_sign == rotors[0].spin_sign;
    parallel_axes =
        parallel_axes && rotors[i].thrust_axis_B.dot(rotors[0].thrust_axis_B) > 1 - 1e-9;
    upright = upright && rotors[i].thrust_axis_B.z() < -1 + 1e-9;
    spread.col(i) = rotors[i].position_B_m - mean;
  }
  std::string causes;
  if (same_spin && parallel_axes) {
    const bool ccw = rotors[0].spin_sign > 0;
    causes +=
        "; the spins of " + rotor_list(rotors) + " are all " +
        (upright ? (ccw ? "ccw seen from above" : "cw seen from above") : (ccw ? "+1" : "-1")) +
        " (no pair of propellers turning opposite ways)";
  }
  const Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(spread, Eigen::ComputeFullU);
  const Vec3 sigma = svd.singularValues();
  if (sigma(0) < 1e-6) {
    causes += "; the hubs of " + rotor_list(rotors) + " coincide at " + format_vec(mean) + " m";
  } else if (sigma(1) < 1e-6 * sigma(0)) {
    const Vec3 d = svd.matrixU().col(0);
    std::string line = "one line through " + format_vec(mean) + " m along " + format_vec(d);
    for (int axis = 0; axis < 3; ++axis) {
      const Vec3 off_axis = mean - mean(axis) * Vec3::Unit(axis);
      if (std::abs(d(axis)) > 1 - 1e-9 && off_axis.norm() < 1e-6) {
        line = std::string("the ") + "xyz"[axis] + " axis";
      }
    }
    causes += "; the hubs of " + rotor_list(rotors) + " all lie on " + line;
  }
  if (!causes.empty()) return causes;
  std::ostringstream list;
  list << "; rotors:";
  for (int i = 0; i < n; ++i) {
    list << " " << rotor_label(rotors, i) << " r = " << format_vec(rotors[i].position_B_m)
         << " m, a = " << format_vec(rotors[i].thrust_axis_B) << ", spin " << rotors[i].spin_sign
         << (i + 1 < n ? ";" : "");
  }
  return list.str();
}

// Check (a): B with unit-norm rows must have σ_min/σ_max >= kLayoutRankTolerance. Returns B⁺.
AllocationMatrix rank_checked_pseudo_inverse(const EffectivenessMatrix& B,
                                             const std::vector<RotorGeometry>& rotors) {
  const Vec4 row_norm = B.rowwise().norm();
  const Vec4 scale = (row_norm.array() > 0.0).select(row_norm.cwiseInverse(), 1.0);
  const Eigen::MatrixXd B_scaled = scale.asDiagonal() * B;  // rows [u τφ τθ τψ] of unit norm
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(B_scaled, Eigen::ComputeFullU | Eigen::ComputeThinV);
  const Vec4 sigma = svd.singularValues();
  const double threshold = kLayoutRankTolerance * sigma(0);
  if (sigma(3) < threshold) {
    const int rank = static_cast<int>((sigma.array() >= threshold).count());
    const Eigen::MatrixXd null = svd.matrixU().rightCols(4 - rank);  // left null vectors
    std::vector<int> tied;
    std::string what;
    for (int k = 0; k < 4; ++k) {
      const double weight = null.row(k).norm();  // 1: row k is zero; 0: component k is free
      if (weight > 1 - 1e-6) {
        what += std::string(what.empty() ? "" : ", ") + "no " + kComponentName[k];
      } else if (weight > 0.1) {
        tied.push_back(k);
      }
    }
    if (!tied.empty()) {
      what += std::string(what.empty() ? "" : ", ") + "no independent " +
              kComponentName[tied.back()] + " (" + join_names(tied) + " are tied to each other)";
    }
    std::ostringstream message;
    message.precision(3);
    message << "rotor layout cannot produce every wrench component: " << what << "; B has rank "
            << rank << " < 4 (singular values of the row-normalised B: "
            << sigma.transpose().format(Eigen::IOFormat(3, 0, ", ", "", "", "", "(", ")"))
            << ", threshold " << kLayoutRankTolerance << " relative)" << rank_cause(rotors);
    throw RotorLayoutError(message.str());
  }
  const Eigen::MatrixXd pinv_scaled = svd.matrixV() * sigma.cwiseInverse().asDiagonal() *
                                      svd.matrixU().transpose();  // (D B)⁺ = B⁺ D⁻¹
  return pinv_scaled * scale.asDiagonal();
}

}  // namespace

void RotorGeometry::validate(std::string_view prefix) const {
  const std::string p = std::string(prefix) + " (" + name + ")";
  if (!position_B_m.allFinite()) {
    throw check::ParameterError(p + ".position_B_m = " + format_vec(position_B_m) +
                                ": expected finite");
  }
  const double axis_norm = thrust_axis_B.norm();
  if (!(axis_norm > 0.0) || !std::isfinite(axis_norm)) {
    throw check::ParameterError(p + ".thrust_axis_B = " + format_vec(thrust_axis_B) +
                                ": expected a finite non-zero direction");
  }
  if (spin_sign != 1.0 && spin_sign != -1.0) {
    throw check::ParameterError(p + ".spin_sign = " + format_number(spin_sign) +
                                ": expected +1 or -1");
  }
  check::require_positive(p + ".thrust_coeff_Ns2", thrust_coeff_Ns2);
  check::require_in_closed_range(p + ".drag_coeff_Nms2", drag_coeff_Nms2, 0.0,
                                 std::numeric_limits<double>::max());
  check::require_in_closed_range(p + ".min_speed_radps", min_speed_radps, 0.0,
                                 std::numeric_limits<double>::max());
  check::require_in_open_range(p + ".max_speed_radps", max_speed_radps, min_speed_radps, kInf);
}

RotorAllocation::RotorAllocation(std::vector<RotorGeometry> rotors, MixerPriority priority)
    : rotors_(std::move(rotors)), priority_(priority) {
  const int n = rotor_count();
  if (n < 4 || n > kMaxRotors) {
    throw check::ParameterError("RotorAllocation: " + std::to_string(n) +
                                " rotors: expected 4 to " + std::to_string(kMaxRotors));
  }
  B_full_.resize(6, n);
  s_min_.resize(n);
  s_max_.resize(n);
  for (int i = 0; i < n; ++i) {
    RotorGeometry& r = rotors_[i];
    r.validate("rotor " + std::to_string(i + 1));
    r.thrust_axis_B.normalize();
    const Vec3 force = r.thrust_coeff_Ns2 * r.thrust_axis_B;  // f_i / s_i
    B_full_.col(i) << force, r.position_B_m.cross(force) -
                                 r.spin_sign * r.drag_coeff_Nms2 * r.thrust_axis_B;  // m_i / s_i
    s_min_(i) = r.min_speed_radps * r.min_speed_radps;
    s_max_(i) = r.max_speed_radps * r.max_speed_radps;
  }
  B_.resize(4, n);
  B_.row(0) = -B_full_.row(2);                   // u = −e_zᵀ Σ f_i   (3a)
  B_.bottomRows<3>() = B_full_.bottomRows<3>();  // τ = Σ m_i   (3b)-(3d)
  B_pinv_ = rank_checked_pseudo_inverse(B_, rotors_);
  thrust_direction_ = B_pinv_.col(0);
}

Vec6 RotorAllocation::full_wrench_from_speeds(const RotorVector& rotor_speeds_radps) const {
  if (rotor_speeds_radps.size() != rotor_count()) {
    throw std::invalid_argument("RotorAllocation: " + std::to_string(rotor_speeds_radps.size()) +
                                " rotor speeds for " + std::to_string(rotor_count()) + " rotors");
  }
  return B_full_ * rotor_speeds_radps.cwiseAbs2();
}

Vec4 RotorAllocation::wrench_from_speeds(const RotorVector& rotor_speeds_radps) const {
  const Vec6 full = full_wrench_from_speeds(rotor_speeds_radps);
  return Vec4(-full(2), full(3), full(4), full(5));  // (3a)-(3d) generalised
}

AllocationOutput RotorAllocation::mix(double thrust_N, const Vec3& torque_B_Nm) const {
  AllocationOutput out;
  AllocationReport& report = out.report;
  report.requested = Vec4(thrust_N, torque_B_Nm(0), torque_B_Nm(1), torque_B_Nm(2));
  const int n = rotor_count();
  const auto finish = [&](const RotorVector& s) {
    out.rotor_speeds_radps = s.cwiseSqrt();
    const Vec6 full = B_full_ * s;
    report.achieved = Vec4(-full(2), full(3), full(4), full(5));
    report.given_up = report.requested - report.achieved;
    report.lateral_force_B_N = full.head<2>();
    for (int i = 0; i < n; ++i) {
      const double tolerance = 1e-12 * s_max_(i);
      report.rotor_at_limit[i] = s(i) <= s_min_(i) + tolerance || s(i) >= s_max_(i) - tolerance;
    }
  };
  if (!report.requested.allFinite()) {
    report.input_invalid = true;
    report.saturated = true;
    finish(s_min_);
    return out;
  }

  // s = t g + α p + β q: thrust, roll/pitch and yaw parts of B⁺[u τφ τθ τψ]ᵀ.
  const RotorVector& g = thrust_direction_;
  const RotorVector p = B_pinv_.middleCols<2>(1) * torque_B_Nm.head<2>();
  const RotorVector q = B_pinv_.col(3) * torque_B_Nm(2);
  const RotorVector none = RotorVector::Zero(n);
  const Interval unbounded, unit{0.0, 1.0};
  double t = 0.0, alpha = 1.0;
  if (priority_ == MixerPriority::thrust_roll_pitch_yaw) {
    t = clamp_into(thrust_N, feasible_x(g, none, s_min_, s_max_, unbounded));
    // Margins around t g, which lies in the box (clipped at 0 against rounding).
    const RotorVector below = (s_min_ - t * g).cwiseMin(0.0),
                      above = (s_max_ - t * g).cwiseMax(0.0);
    alpha = std::clamp(feasible_x(p, q, below, above, unit).hi, 0.0, 1.0);
  } else {
    alpha = std::clamp(feasible_x(p, g, s_min_, s_max_, unbounded).hi, 0.0, 1.0);
    t = clamp_into(thrust_N, feasible_x(g, q, s_min_ - alpha * p, s_max_ - alpha * p, unit));
  }
  const RotorVector base = t * g + alpha * p;
  Interval beta_range = feasible_x(q, none, s_min_ - base, s_max_ - base, unbounded);
  beta_range = {std::max(beta_range.lo, 0.0), std::min(beta_range.hi, 1.0)};
  const double beta = clamp_into(1.0, beta_range);

  report.thrust_scale_N = t;
  report.roll_pitch_scale = alpha;
  report.yaw_scale = beta;
  report.saturated = t != thrust_N || alpha < 1.0 || beta < 1.0;
  finish((base + beta * q).cwiseMax(s_min_).cwiseMin(s_max_));  // the clamp is rounding only
  return out;
}

void check_rotor_layout(const std::vector<RotorGeometry>& rotors, double hover_thrust_N) {
  check::require_positive("hover_thrust_N", hover_thrust_N);
  const RotorAllocation allocation(rotors);  // validation and (a)
  const std::vector<RotorGeometry>& r = allocation.rotors();
  const int n = allocation.rotor_count();
  const AllocationMatrix& B_pinv = allocation.pseudo_inverse();

  // (c) balance of the rotor thrusts ρ_i s_i at hover.
  const RotorVector s_hover = B_pinv.col(0) * hover_thrust_N;
  RotorVector thrust(n);
  double mean_distance_m = 0.0, yaw_moment_sum_Nm = 0.0;
  for (int i = 0; i < n; ++i) {
    thrust(i) = r[i].thrust_coeff_Ns2 * s_hover(i);
    mean_distance_m += r[i].position_B_m.norm() / n;
    yaw_moment_sum_Nm += std::abs(allocation.full_effectiveness()(5, i) * s_hover(i));
  }
  int most = 0, least = 0;
  const double max_thrust = thrust.maxCoeff(&most), min_thrust = thrust.minCoeff(&least);
  if (!(max_thrust <= kLayoutMaxHoverImbalance * min_thrust)) {
    const auto share = [&](int i) {
      return format_number(100.0 * thrust(i) / thrust.sum()) + " %";
    };
    throw RotorLayoutError(
        "rotor layout needs strongly unequal rotors to hover at u = " +
        format_number(hover_thrust_N) + " N: rotor " + rotor_label(r, most) + " carries " +
        share(most) + " of the hover thrust, rotor " + rotor_label(r, least) + " " + share(least) +
        (min_thrust > 0.0 ? " (max/min " + format_number(max_thrust / min_thrust) + ")"
                          : " (it would have to pull the wrong way)") +
        ", limit " + format_number(kLayoutMaxHoverImbalance) +
        "; the spins may not cancel the yaw reaction, or the rotor order/positions do not match "
        "the layout");
  }

  // (b) hover and ±δ moments around it inside the limits.
  const double delta_rp_Nm = kLayoutMomentMargin * hover_thrust_N * mean_distance_m;
  const double delta_yaw_Nm = kLayoutMomentMargin * yaw_moment_sum_Nm;
  const auto require_unsaturated = [&](const Vec3& torque_B_Nm, const std::string& what) {
    if (!allocation.mix(hover_thrust_N, torque_B_Nm).report.saturated) return;
    const RotorVector s =
        B_pinv * Vec4(hover_thrust_N, torque_B_Nm(0), torque_B_Nm(1), torque_B_Nm(2));
    std::string rotors_out;
    for (int i = 0; i < n; ++i) {
      const std::string needs =
          s(i) < 0.0 ? "negative thrust" : format_number(std::sqrt(s(i))) + " rad/s";
      if (s(i) > r[i].max_speed_radps * r[i].max_speed_radps) {
        rotors_out += "; rotor " + rotor_label(r, i) + " needs " + needs + " > max " +
                      format_number(r[i].max_speed_radps) + " rad/s";
      } else if (s(i) < r[i].min_speed_radps * r[i].min_speed_radps) {
        rotors_out += "; rotor " + rotor_label(r, i) + " needs " + needs + " < min " +
                      format_number(r[i].min_speed_radps) + " rad/s";
      }
    }
    throw RotorLayoutError("rotor layout cannot " + what + " at u = " +
                           format_number(hover_thrust_N) + " N inside the rotor speed limits" +
                           (rotors_out.empty() ? "; rotors at their limits" : rotors_out));
  };
  require_unsaturated(Vec3::Zero(), "hover");
  for (int k = 0; k < 3; ++k) {
    const double delta = k < 2 ? delta_rp_Nm : delta_yaw_Nm;
    const std::string scale =
        k < 2
            ? format_number(100 * kLayoutMomentMargin) + " % of hover thrust x mean hub distance " +
                  format_number(mean_distance_m) + " m"
            : format_number(100 * kLayoutMomentMargin) + " % of the rotors' yaw moments at hover";
    for (double sign : {1.0, -1.0}) {
      require_unsaturated(sign * delta * Vec3::Unit(k),
                          std::string("add a ") + (sign > 0 ? "+" : "-") + format_number(delta) +
                              " N m " + kComponentName[k + 1] + " (" + scale + ") to hover");
    }
  }
}

std::vector<RotorGeometry> plus_quad_rotors(const VehicleParams& vehicle,
                                            const RotorLimits& limits) {
  vehicle.validate();
  limits.validate();
  const double l = vehicle.arm_length_m;
  const Vec3 position[4] = {
      {-l, 0, 0}, {0, -l, 0}, {l, 0, 0}, {0, l, 0}};  // back, left, front, right
  const double spin[4] = {1.0, -1.0, 1.0, -1.0};
  std::vector<RotorGeometry> rotors(4);
  for (int i = 0; i < 4; ++i) {
    rotors[i] = {"rotor_" + std::to_string(i + 1),
                 position[i],
                 Vec3(0, 0, -1),
                 spin[i],
                 vehicle.thrust_coeff_Ns2,
                 vehicle.drag_coeff_Nms2,
                 limits.min_speed_radps,
                 limits.max_speed_radps};
  }
  return rotors;
}

}  // namespace aerowrench::control
