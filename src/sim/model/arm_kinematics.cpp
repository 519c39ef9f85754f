#include "sim/model/arm_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <kdl/chain.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "sim/model/model_error.hpp"
#include "sim/model/model_kinematics.hpp"

namespace aerowrench::sim {
namespace {

constexpr double kGeometryTolerance = 1e-9;  // [m] or [-], structure checks
constexpr double kResidualTolerance_m = 1e-9;
constexpr double kYawAxisRadius_m = 1e-9;
// Numeric solver: Levenberg–Marquardt iterations per run, and the joint increment below which a
// run stops [rad or m].
constexpr int kLmaMaxIterations = 200;
constexpr double kLmaJointIncrement = 1e-12;
// Numeric solver: a run iterates until |FK(q) − goal| < this × IkOptions::residual_tolerance_m.
constexpr double kLmaTargetFraction = 1e-6;

double wrap_to_pi(double angle) { return std::remainder(angle, 2.0 * std::numbers::pi); }

std::string vec_str(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return out.str();
}

}  // namespace

ArmKinematics::ArmKinematics(const UrdfModel& model, ArmChainSpec spec)
    : source_(model.source_path.string()), spec_(std::move(spec)) {
  if (spec_.joints.empty()) throw ModelError(source_ + ": arm chain: no joints given");
  if (!spec_.p_tool_L_m.allFinite()) {
    throw ModelError(source_ + ": arm chain: tool point " + vec_str(spec_.p_tool_L_m) +
                     " is not finite");
  }
  std::vector<int> chain;
  for (const std::string& name : spec_.joints) {
    const int j = model.joint_index(name);
    if (!model.joints[static_cast<std::size_t>(j)].moving()) {
      throw ModelError(source_ + ": arm chain: joint '" + name +
                       "' is fixed: expected a revolute, continuous or prismatic joint");
    }
    chain.push_back(j);
  }
  // Joints on the path root → last link, root first.
  std::vector<int> path;
  for (int link = model.joints[static_cast<std::size_t>(chain.back())].child_link;
       model.links[static_cast<std::size_t>(link)].parent_joint >= 0;) {
    const int j = model.links[static_cast<std::size_t>(link)].parent_joint;
    path.push_back(j);
    link = model.joints[static_cast<std::size_t>(j)].parent_link;
  }
  std::reverse(path.begin(), path.end());
  std::size_t next = 0;
  Eigen::Isometry3d X_fixed = Eigen::Isometry3d::Identity();
  for (const int j : path) {
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    if (!joint.moving()) {
      X_fixed = X_fixed * joint.X_PJ;
      continue;
    }
    if (next >= chain.size() || chain[next] != j) {
      throw ModelError(source_ + ": arm chain: joint '" + joint.name +
                       "' moves on the path from the root to the tool link but is not in the "
                       "chain (or the chain is out of order): expected " +
                       (next < chain.size() ? "'" + spec_.joints[next] + "'" : "no more joints"));
    }
    ChainJoint cj;
    cj.model_index = j;
    cj.name = joint.name;
    cj.type = joint.type;
    cj.X_prev_J = X_fixed * joint.X_PJ;
    cj.axis_J = joint.axis_J;
    const bool limited = joint.type != JointType::continuous && joint.limits.has_position_limits;
    cj.lower = limited ? joint.limits.lower : -std::numeric_limits<double>::infinity();
    cj.upper = limited ? joint.limits.upper : std::numeric_limits<double>::infinity();
    joints_.push_back(cj);
    X_fixed = Eigen::Isometry3d::Identity();
    ++next;
  }
  if (next != chain.size()) {
    throw ModelError(source_ + ": arm chain: joint '" + spec_.joints[next] +
                     "' is not on the path from the root to the tool link (chain out of order)");
  }
  resolve_tool_link(model);
  length_scale_m_ = 0.0;
  for (std::size_t i = 1; i < joints_.size(); ++i) {
    length_scale_m_ += joints_[i].X_prev_J.translation().norm();
  }
  length_scale_m_ += p_tool_C_m_.norm();
  for (const ChainJoint& cj : joints_) {
    if (cj.type == JointType::prismatic && std::isfinite(cj.lower) && std::isfinite(cj.upper)) {
      length_scale_m_ += std::max(std::abs(cj.lower), std::abs(cj.upper));
    }
  }
  if (!(length_scale_m_ > 1e-6)) length_scale_m_ = 1.0;
  analyse_closed_form();
}

void ArmKinematics::resolve_tool_link(const UrdfModel& model) {
  const ChainJoint& last = joints_.back();
  const int child = model.joints[static_cast<std::size_t>(last.model_index)].child_link;
  const std::string& child_name = model.links[static_cast<std::size_t>(child)].name;
  if (spec_.tool_link.empty()) spec_.tool_link = child_name;
  const int tool = model.find_link(spec_.tool_link);
  if (tool < 0) {
    throw ModelError(source_ + ": arm chain: tool link '" + spec_.tool_link + "' does not exist");
  }
  // Joints from the tool link up to the last joint's child link, the tool link's first.
  std::vector<int> tail;
  int link = tool;
  while (link != child && model.links[static_cast<std::size_t>(link)].parent_joint >= 0) {
    tail.push_back(model.links[static_cast<std::size_t>(link)].parent_joint);
    link = model.joints[static_cast<std::size_t>(tail.back())].parent_link;
  }
  if (link != child) {
    throw ModelError(source_ + ": arm chain: tool link '" + spec_.tool_link +
                     "' is not attached to '" + child_name +
                     "', the child link of the last chain joint '" + last.name + "'");
  }
  X_C_L_ = Eigen::Isometry3d::Identity();
  for (auto j = tail.rbegin(); j != tail.rend(); ++j) {
    const Joint& joint = model.joints[static_cast<std::size_t>(*j)];
    if (joint.moving()) {
      throw ModelError(source_ + ": arm chain: tool link '" + spec_.tool_link + "' hangs from '" +
                       child_name + "' through the " + std::string(to_string(joint.type)) +
                       " joint '" + joint.name +
                       "': only fixed joints may follow the last chain joint '" + last.name + "'");
    }
    X_C_L_ = X_C_L_ * joint.X_PJ;
  }
  tool_link_offset_ = !tail.empty();
  p_tool_C_m_ = tool_link_offset_ ? Eigen::Vector3d(X_C_L_ * spec_.p_tool_L_m) : spec_.p_tool_L_m;
}

Eigen::Isometry3d ArmKinematics::tool_pose_B(const Eigen::VectorXd& q) const {
  if (q.size() != size()) {
    throw std::invalid_argument("ArmKinematics::tool_pose_B: " + std::to_string(q.size()) +
                                " joint positions given: expected " + std::to_string(size()));
  }
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < size(); ++i) {
    const ChainJoint& cj = joints_[static_cast<std::size_t>(i)];
    Joint joint;
    joint.type = cj.type;
    joint.X_PJ = cj.X_prev_J;
    joint.axis_J = cj.axis_J;
    X = X * joint_transform(joint, q[i]);
  }
  if (tool_link_offset_) X = X * X_C_L_;
  X.translation() = X * spec_.p_tool_L_m;
  return X;
}

Eigen::Matrix<double, 3, Eigen::Dynamic> ArmKinematics::position_jacobian_B(
    const Eigen::VectorXd& q) const {
  const Eigen::Vector3d p_tool = tool_position_B(q);
  Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, size());
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < size(); ++i) {
    const ChainJoint& cj = joints_[static_cast<std::size_t>(i)];
    X = X * cj.X_prev_J;  // joint frame before its motion
    const Eigen::Vector3d axis_B = X.linear() * cj.axis_J;
    if (cj.type == JointType::prismatic) {
      J.col(i) = axis_B;
      X.translation() += q[i] * axis_B;
    } else {
      J.col(i) = axis_B.cross(p_tool - X.translation());
      X.linear() = X.linear() * Eigen::AngleAxisd(q[i], cj.axis_J).toRotationMatrix();
    }
  }
  return J;
}

void ArmKinematics::analyse_closed_form() {
  ClosedForm& cf = closed_form_;
  auto fail = [&](const std::string& why) { cf.problem = why; };
  if (size() != 3) return fail("the chain has " + std::to_string(size()) + " joints, not 3");
  for (const ChainJoint& cj : joints_) {
    if (cj.type == JointType::prismatic) return fail("joint '" + cj.name + "' is prismatic");
  }
  // Joint frames (before their motion) and tool at q = 0.
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  Eigen::Vector3d o[3], u[3];
  for (int i = 0; i < 3; ++i) {
    X = X * joints_[static_cast<std::size_t>(i)].X_prev_J;
    o[i] = X.translation();
    u[i] = (X.linear() * joints_[static_cast<std::size_t>(i)].axis_J).normalized();
  }
  const Eigen::Vector3d tool = X * p_tool_C_m_;
  cf.u1 = u[0];
  cf.S = o[1];
  const Eigen::Vector3d off_axis = (o[1] - o[0]) - (o[1] - o[0]).dot(u[0]) * u[0];
  if (off_axis.norm() > kGeometryTolerance) {
    return fail("joint '" + joints_[1].name + "' is " + std::to_string(off_axis.norm()) +
                " m off the axis of '" + joints_[0].name + "'");
  }
  if (std::abs(u[0].dot(u[1])) > kGeometryTolerance) {
    return fail("the axes of '" + joints_[0].name + "' and '" + joints_[1].name +
                "' are not perpendicular");
  }
  if (u[1].cross(u[2]).norm() > kGeometryTolerance) {
    return fail("the axes of '" + joints_[1].name + "' and '" + joints_[2].name +
                "' are not parallel");
  }
  cf.u2 = u[1];
  cf.s3 = u[1].dot(u[2]) > 0.0 ? 1.0 : -1.0;
  cf.v = cf.u2.cross(cf.u1);
  cf.b2 = o[2] - o[1];
  cf.b3 = tool - o[2];
  if (std::abs(cf.b2.dot(cf.u2)) > kGeometryTolerance ||
      std::abs(cf.b3.dot(cf.u2)) > kGeometryTolerance) {
    return fail("the links after '" + joints_[1].name + "' leave the plane of the pitch joints");
  }
  cf.L2 = cf.b2.norm();
  cf.L3 = cf.b3.norm();
  if (cf.L2 < kGeometryTolerance || cf.L3 < kGeometryTolerance) {
    return fail("a link length of the planar pair is zero");
  }
  // Planar coordinates (a, c) = (x·v, x·u1); Rot(u2, θ) turns them by −θ.
  cf.phi2 = std::atan2(cf.b2.dot(cf.u1), cf.b2.dot(cf.v));
  cf.phi3 = std::atan2(cf.b3.dot(cf.u1), cf.b3.dot(cf.v));
  cf.min_reach = std::abs(cf.L2 - cf.L3);
  cf.max_reach = cf.L2 + cf.L3;
  cf.valid = true;
}

// The numeric solver of one inverse_kinematics() call (see the header).
struct ArmKinematics::NumericIk {
  // A joint position moved into its limits: `value` (revolute angles shifted by a multiple of
  // 2π, the one nearest the seed), or, when no shift is within them, the nearest limit
  // `value` with `outside` the shifted position nearest to them and `violation` > 0 its distance.
  struct Placed {
    double value = 0.0, outside = 0.0, violation = 0.0;
  };
  // One start's runs: the first ignores the limits; each next one locks the joints found outside.
  struct Attempt {
    bool reached = false;  // the first run reached the goal (limits ignored)
    double reached_m = std::numeric_limits<double>::infinity();        // its residual
    double within_limits_m = std::numeric_limits<double>::infinity();  // closest within limits
    std::string violation;  // the first run's joints outside the limits, with the numbers
    bool ok = false;
    Eigen::VectorXd q;  // ok: within the limits, residual <= tolerance
    double residual_m = 0.0;
  };

  NumericIk(const ArmKinematics& kinematics, const Eigen::Vector3d& goal_B,
            const Eigen::VectorXd& seed_q, const IkOptions& ik_options)
      : arm(kinematics),
        p_goal_B(goal_B),
        seed(seed_q),
        options(ik_options),
        n(kinematics.size()),
        alpha(spread_increments(kinematics.size())) {}

  const ArmKinematics& arm;
  const Eigen::Vector3d& p_goal_B;
  const Eigen::VectorXd& seed;
  const IkOptions& options;
  const int n;
  const std::vector<double> alpha;  // of spread_start()

  static KDL::Frame to_kdl(const Eigen::Isometry3d& X) {
    const Eigen::Matrix3d R = X.linear();
    const Eigen::Vector3d p = X.translation();
    return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                    R(2, 1), R(2, 2)),
                      KDL::Vector(p.x(), p.y(), p.z()));
  }

  // The motion of chain joint i at q_i (no joint origin).
  Eigen::Isometry3d motion(int i, double q_i) const {
    const ChainJoint& cj = arm.joints_[static_cast<std::size_t>(i)];
    Joint joint;
    joint.type = cj.type;
    joint.axis_J = cj.axis_J;
    return joint_transform(joint, q_i);
  }

  // The KDL chain root → tool point, the `locked` joints rigid at their q: a fixed segment to each
  // free joint's frame, the joint (axis through that frame's origin), and a fixed segment to the
  // tool point in the tool link's orientation.
  KDL::Chain chain(const Eigen::VectorXd& q, const std::vector<bool>& locked) const {
    KDL::Chain c;
    Eigen::Isometry3d X_pending = Eigen::Isometry3d::Identity();
    for (int i = 0; i < n; ++i) {
      const ChainJoint& cj = arm.joints_[static_cast<std::size_t>(i)];
      X_pending = X_pending * cj.X_prev_J;
      if (locked[static_cast<std::size_t>(i)]) {
        X_pending = X_pending * motion(i, q[i]);
        continue;
      }
      c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::Fixed), to_kdl(X_pending)));
      const KDL::Joint::JointType type =
          cj.type == JointType::prismatic ? KDL::Joint::TransAxis : KDL::Joint::RotAxis;
      c.addSegment(KDL::Segment(
          cj.name, KDL::Joint(cj.name, KDL::Vector::Zero(),
                              KDL::Vector(cj.axis_J.x(), cj.axis_J.y(), cj.axis_J.z()), type)));
      X_pending = Eigen::Isometry3d::Identity();
    }
    if (arm.tool_link_offset_) X_pending = X_pending * arm.X_C_L_;
    X_pending.translation() = X_pending * arm.spec_.p_tool_L_m;
    c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::Fixed), to_kdl(X_pending)));
    return c;
  }

  // One Levenberg–Marquardt run from q over the free joints; writes their result into q. Task
  // weights: position / length scale (so that the damping suits the chain's size), rotation 0.
  void run(Eigen::VectorXd& q, const std::vector<bool>& locked) const {
    const KDL::Chain c = chain(q, locked);
    const unsigned int free_joints = c.getNrOfJoints();
    if (free_joints == 0) return;
    const double w = 1.0 / arm.length_scale_m_;
    Eigen::Matrix<double, 6, 1> L;
    L << w, w, w, 0.0, 0.0, 0.0;
    KDL::ChainIkSolverPos_LMA lma(c, L, kLmaTargetFraction * options.residual_tolerance_m * w,
                                  kLmaMaxIterations, kLmaJointIncrement);
    KDL::JntArray q_init(free_joints), q_out(free_joints);
    unsigned int k = 0;
    for (int i = 0; i < n; ++i) {
      if (!locked[static_cast<std::size_t>(i)]) q_init(k++) = q[i];
    }
    lma.CartToJnt(q_init, KDL::Frame(KDL::Vector(p_goal_B.x(), p_goal_B.y(), p_goal_B.z())), q_out);
    k = 0;
    for (int i = 0; i < n; ++i) {
      if (!locked[static_cast<std::size_t>(i)]) q[i] = q_out(k++);
    }
  }

  double residual(const Eigen::VectorXd& q) const {
    const double r = (arm.tool_position_B(q) - p_goal_B).norm();
    return std::isfinite(r) ? r : std::numeric_limits<double>::infinity();
  }

  Placed place(int i, double q_i) const {
    const ChainJoint& cj = arm.joints_[static_cast<std::size_t>(i)];
    Placed placed;
    placed.value = q_i;
    if (cj.type == JointType::prismatic) {
      placed.outside = q_i;
      placed.value = std::clamp(q_i, cj.lower, cj.upper);
      placed.violation = std::abs(q_i - placed.value);
      return placed;
    }
    const double turn = 2.0 * std::numbers::pi;
    const double k_min = std::ceil((cj.lower - q_i) / turn);  // -inf without limits
    const double k_max = std::floor((cj.upper - q_i) / turn);
    const double k_seed = std::round((seed[i] - q_i) / turn);
    if (k_min <= k_max) {
      placed.value = std::clamp(q_i + std::clamp(k_seed, k_min, k_max) * turn, cj.lower, cj.upper);
      return placed;
    }
    const double below = q_i + k_max * turn, above = q_i + k_min * turn;
    const bool lower_nearer = cj.lower - below <= above - cj.upper;
    placed.outside = lower_nearer ? below : above;
    placed.value = lower_nearer ? cj.lower : cj.upper;
    placed.violation = std::abs(placed.outside - placed.value);
    return placed;
  }

  Attempt attempt(const Eigen::VectorXd& start) const {
    Attempt a;
    Eigen::VectorXd q = start;
    std::vector<bool> locked(static_cast<std::size_t>(n), false);
    const double tolerance = options.residual_tolerance_m;
    for (int round = 0;; ++round) {
      run(q, locked);
      const double reached = residual(q);
      Eigen::VectorXd q_placed = q;
      std::vector<int> outside;
      std::ostringstream violation;
      for (int i = 0; i < n; ++i) {
        if (locked[static_cast<std::size_t>(i)]) continue;
        const Placed placed = place(i, q[i]);
        q_placed[i] = placed.value;
        if (placed.violation > 0.0) {
          const ChainJoint& cj = arm.joints_[static_cast<std::size_t>(i)];
          outside.push_back(i);
          violation << (outside.size() > 1 ? ", " : "") << cj.name << " = " << placed.outside
                    << " outside [" << cj.lower << ", " << cj.upper << "]";
        }
      }
      a.within_limits_m = std::min(a.within_limits_m, residual(q_placed));
      if (round == 0) {
        a.reached_m = reached;
        a.reached = reached <= tolerance;
        a.violation = violation.str();
      }
      if (!(reached <= tolerance)) return a;
      if (outside.empty()) {
        a.residual_m = residual(q_placed);
        a.ok = a.residual_m <= tolerance;
        if (a.ok) a.q = q_placed;
        return a;
      }
      for (const int i : outside) locked[static_cast<std::size_t>(i)] = true;
      q = q_placed;
    }
  }

  // Start k >= 1: the R_d quasi-random sequence (M. Roberts, "The unreasonable effectiveness of
  // quasirandom sequences", 2018), t_i = frac(1/2 + k / φ^(i+1)) with φ^(n+1) = φ + 1, mapped
  // onto [lower, upper], onto [−π, π] for unlimited revolute joints; unlimited prismatic joints
  // start at the seed.
  static std::vector<double> spread_increments(int joints) {
    double phi = 2.0;  // the fixed point iteration φ ← (1 + φ)^(1/(n+1)) contracts
    for (int it = 0; it < 64; ++it) phi = std::pow(1.0 + phi, 1.0 / (joints + 1));
    std::vector<double> increments;
    for (int i = 0; i < joints; ++i) increments.push_back(std::pow(1.0 / phi, i + 1));
    return increments;
  }
  Eigen::VectorXd spread_start(int k) const {
    Eigen::VectorXd q(n);
    for (int i = 0; i < n; ++i) {
      const ChainJoint& cj = arm.joints_[static_cast<std::size_t>(i)];
      const double a = 0.5 + k * alpha[static_cast<std::size_t>(i)];
      const double t = a - std::floor(a);
      if (std::isfinite(cj.lower) && std::isfinite(cj.upper)) {
        q[i] = cj.lower + t * (cj.upper - cj.lower);
      } else if (cj.type == JointType::prismatic) {
        q[i] = seed[i];
      } else {
        q[i] = (2.0 * t - 1.0) * std::numbers::pi;
      }
    }
    return q;
  }

  IkResult solve() const {
    IkResult result;
    result.solver = IkSolver::numeric;
    if (!p_goal_B.allFinite() || !seed.allFinite()) {
      result.status = IkStatus::not_finite;
      result.reason = "goal " + vec_str(p_goal_B) + " or seed is not finite";
      return result;
    }
    const int starts = 1 + options.spread_starts;
    double best_distance = std::numeric_limits<double>::infinity();
    double closest_m = std::numeric_limits<double>::infinity();
    double within_limits_m = std::numeric_limits<double>::infinity();
    std::string violation;
    bool reached = false;
    for (int k = 0; k < starts; ++k) {
      const Attempt a = attempt(k == 0 ? seed : spread_start(k));
      closest_m = std::min(closest_m, a.reached_m);
      within_limits_m = std::min(within_limits_m, a.within_limits_m);
      if (a.reached && !reached) violation = a.violation;
      reached = reached || a.reached;
      if (!a.ok) continue;
      const double distance = (a.q - seed).norm();
      if (distance < best_distance) {
        best_distance = distance;
        result.q = a.q;
        result.residual_m = a.residual_m;
      }
    }
    if (result.q.size() > 0) {
      result.status = IkStatus::ok;
      return result;
    }
    std::ostringstream out;
    out << "goal " << vec_str(p_goal_B) << " m: ";
    if (reached) {
      result.status = IkStatus::beyond_joint_limits;
      result.closest_m = within_limits_m;
      out << "reached only outside the joint limits (" << violation << "); within them the tool "
          << "came no closer than " << within_limits_m << " m (" << starts << " starts)";
    } else {
      result.status = IkStatus::out_of_reach;
      result.closest_m = closest_m;
      out << "out of reach: the tool came no closer than " << closest_m << " m (" << starts
          << " starts, joint limits ignored; tolerance " << options.residual_tolerance_m << " m)";
    }
    result.reason = out.str();
    return result;
  }
};

IkResult ArmKinematics::inverse_kinematics(const Eigen::Vector3d& p_goal_B,
                                           const Eigen::VectorXd& seed,
                                           const IkOptions& options) const {
  if (seed.size() != size()) {
    throw std::invalid_argument("ArmKinematics::inverse_kinematics: seed has " +
                                std::to_string(seed.size()) + " entries: expected " +
                                std::to_string(size()));
  }
  if (options.spread_starts < 0 || !(options.residual_tolerance_m > 0.0) ||
      !std::isfinite(options.residual_tolerance_m)) {
    std::ostringstream out;
    out << "ArmKinematics::inverse_kinematics: options spread_starts = " << options.spread_starts
        << ", residual_tolerance_m = " << options.residual_tolerance_m
        << ": expected >= 0 and a finite value > 0 [m]";
    throw std::invalid_argument(out.str());
  }
  if (closed_form_.valid && !options.force_numeric) return closed_form_ik(p_goal_B, seed);
  return NumericIk(*this, p_goal_B, seed, options).solve();
}

IkResult ArmKinematics::closed_form_ik(const Eigen::Vector3d& p_goal_B,
                                       const Eigen::VectorXd& seed) const {
  const ClosedForm& cf = closed_form_;
  IkResult result;
  if (!p_goal_B.allFinite() || !seed.allFinite()) {
    result.status = IkStatus::not_finite;
    result.reason = "goal " + vec_str(p_goal_B) + " or seed is not finite";
    return result;
  }
  const Eigen::Vector3d d = p_goal_B - cf.S;
  const double h = d.dot(cf.u1);
  const double rho = std::hypot(d.dot(cf.v), d.dot(cf.u2));
  const double r = d.norm();
  const double k = (r * r - cf.L2 * cf.L2 - cf.L3 * cf.L3) / (2.0 * cf.L2 * cf.L3);
  if (std::abs(k) > 1.0 + 1e-12) {
    std::ostringstream out;
    out << "goal " << vec_str(p_goal_B) << " m is " << r << " m from the shoulder " << vec_str(cf.S)
        << ": the arm reaches " << cf.min_reach << " .. " << cf.max_reach << " m";
    result.status = IkStatus::out_of_reach;
    result.reason = out.str();
    return result;
  }
  const double beta0 = std::acos(std::clamp(k, -1.0, 1.0));
  const double psi = std::atan2(d.dot(cf.u2), d.dot(cf.v));

  std::vector<Eigen::Vector3d> candidates;
  const bool on_axis = rho < kYawAxisRadius_m;
  for (const double side : {1.0, -1.0}) {
    const double q1 = on_axis ? seed[0] : wrap_to_pi(side > 0 ? psi : psi + std::numbers::pi);
    const double a = on_axis ? 0.0 : side * rho;
    for (const double beta : {beta0, -beta0}) {
      const double q3 = cf.s3 * wrap_to_pi(cf.phi3 - cf.phi2 - beta);
      const double turn3 = -cf.s3 * q3;  // b3 turned by joint 3 in the (a, c) plane
      const double wa = cf.L2 * std::cos(cf.phi2) + cf.L3 * std::cos(cf.phi3 + turn3);
      const double wc = cf.L2 * std::sin(cf.phi2) + cf.L3 * std::sin(cf.phi3 + turn3);
      const double q2 = wrap_to_pi(std::atan2(wc, wa) - std::atan2(h, a));
      candidates.emplace_back(q1, q2, q3);
    }
    if (on_axis) break;  // the other side is the same set with q1 + π
  }

  double best_distance = std::numeric_limits<double>::infinity();
  std::string violation;
  for (const Eigen::Vector3d& base : candidates) {
    // Each angle, or it ± 2π, within its limits, nearest to the seed.
    Eigen::Vector3d q = base;
    bool within = true;
    for (int i = 0; i < 3 && within; ++i) {
      const ChainJoint& cj = joints_[static_cast<std::size_t>(i)];
      double chosen = std::numeric_limits<double>::quiet_NaN();
      for (const double turn : {0.0, 2.0 * std::numbers::pi, -2.0 * std::numbers::pi}) {
        const double value = base[i] + turn;
        if (value < cj.lower || value > cj.upper) continue;
        if (std::isnan(chosen) || std::abs(value - seed[i]) < std::abs(chosen - seed[i])) {
          chosen = value;
        }
      }
      if (std::isnan(chosen)) {
        within = false;
        if (violation.empty()) {
          std::ostringstream out;
          out << cj.name << " = " << base[i] << " outside [" << cj.lower << ", " << cj.upper << "]";
          violation = out.str();
        }
      } else {
        q[i] = chosen;
      }
    }
    if (!within) continue;
    const double distance = (q - seed).norm();
    if (distance < best_distance) {
      best_distance = distance;
      result.q = q;
    }
  }
  if (result.q.size() == 0) {
    result.status = IkStatus::beyond_joint_limits;
    result.reason = "goal " + vec_str(p_goal_B) + " m: every solution violates a joint limit (" +
                    violation + ")";
    return result;
  }
  result.residual_m = (tool_position_B(result.q) - p_goal_B).norm();
  if (!(result.residual_m <= kResidualTolerance_m)) {
    std::ostringstream out;
    out << "goal " << vec_str(p_goal_B) << " m: the closed-form solution misses it by "
        << result.residual_m << " m";
    result.status = IkStatus::numerical_failure;
    result.reason = out.str();
    result.q.resize(0);
    return result;
  }
  result.status = IkStatus::ok;
  return result;
}

}  // namespace aerowrench::sim
