#pragma once
// Kinematics of a serial arm on the vehicle, straight from the UrdfModel (no Bullet): forward
// kinematics of any chain of revolute, continuous and prismatic joints from the root link (the
// vehicle base frame B) to a tool point fixed in a tool link, and inverse kinematics of the tool
// position for any such chain.
//
// Frames: everything is in the root link frame B of the URDF (the vehicle base, x forward,
// y left, z up). World-frame goals are converted by the caller: p_B = X_WB⁻¹ · p_W.
//
// Inverse kinematics (position only) picks one of two solvers:
//  - closed form, for the shipped structure (3 joints: yaw + two parallel pitch joints). Let u1
//    be joint 1's axis, S the origin of joint 2 (on joint 1's axis line), u2 the common axis of
//    joints 2 and 3 at q1 = 0 (⟂ u1), b2 = (joint 3 origin − S), b3 = (tool − joint 3 origin)
//    at q = 0, both ⟂ u2; then p_tool(q) = S + Rot(u1, q1) · Rot(u2, q2) · (b2 + Rot(u2, q3) · b3).
//    The goal's height along u1 and distance ρ from the yaw axis give the arm's plane (q1 = yaw
//    to the goal, or that + π reaching over) and the law of cosines gives q3 (elbow either way)
//    and q2. Of the up to four solutions (each angle also ±2π) those within the limits are kept
//    and the one nearest the seed is returned. A goal on the yaw axis (ρ < 1e-9 m) keeps the
//    seed's q1. Residual ≤ 1e-9 m.
//  - numeric, for every other chain (or IkOptions::force_numeric): KDL's Levenberg–Marquardt
//    solver (ChainIkSolverPos_LMA; Nocedal & Wright, Numerical Optimization, 1999, ch. 10) with
//    position-only task weights, run from the seed and from IkOptions::spread_starts
//    deterministic starts spread over the joint limits. A run that reaches the goal outside the
//    limits shifts revolute angles by 2π into them; joints still outside are locked at their
//    nearest limit and the rest re-solved (at most one round per joint). Of the solutions within
//    the limits with |FK(q) − goal| ≤ IkOptions::residual_tolerance_m the one nearest the seed is
//    returned; no run reaching the goal gives out_of_reach (with the closest distance any run
//    came to, limits ignored), runs reaching it only outside the limits give
//    beyond_joint_limits. Chains of fewer than 3 joints reach a surface or curve: goals on it
//    are solved, goals off it are out_of_reach.
// Every returned solution is checked by this class's forward kinematics; nothing else is ever
// returned.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <string>
#include <vector>

#include "sim/model/urdf_model.hpp"

namespace aerowrench::sim {

struct ArmChainSpec {
  std::vector<std::string> joints;  // moving joints from the root outwards, in chain order
  // The link L whose frame holds the tool point: the last joint's child link (empty), or a link
  // attached to it through fixed joints only (a flange or "tool0" frame).
  std::string tool_link;
  // Tool point in the URDF frame of the tool link L [m].
  Eigen::Vector3d p_tool_L_m = Eigen::Vector3d::Zero();
};

enum class IkStatus { ok, out_of_reach, beyond_joint_limits, not_finite, numerical_failure };

enum class IkSolver { closed_form, numeric };

struct IkOptions {
  // Use the numeric solver even when the chain has the closed-form structure (e.g. to compare
  // the two on the shipped arm).
  bool force_numeric = false;
  // Numeric solver: starts besides the seed, spread over the joint limits (>= 0).
  int spread_starts = 8;
  // Numeric solver: a solution is accepted when |FK(q) − goal| <= this [m] (> 0); each run
  // iterates until a millionth of it (or its steps vanish).
  double residual_tolerance_m = 1e-6;
};

struct IkResult {
  IkStatus status = IkStatus::not_finite;
  IkSolver solver = IkSolver::closed_form;
  Eigen::VectorXd q;      // joint positions of the chain (status ok only; empty otherwise)
  std::string reason;     // why not, with the numbers (empty when ok)
  double residual_m = 0;  // |FK(q) − goal| of the returned solution [m]
  // Numeric solver, status out_of_reach: the closest any run came to the goal, joint limits
  // ignored; beyond_joint_limits: the closest within the limits [m]. NaN otherwise.
  double closest_m = std::numeric_limits<double>::quiet_NaN();

  bool ok() const { return status == IkStatus::ok; }
};

class ArmKinematics {
 public:
  // Resolves the chain in `model`: every joint must exist and move, each must be on the path
  // from the root to the last joint's child link, in order, the other joints on that path must
  // be fixed, and the tool link must hang from the last joint's child through fixed joints
  // only. Throws ModelError naming the file and the joint or link otherwise.
  ArmKinematics(const UrdfModel& model, ArmChainSpec spec);

  int size() const { return static_cast<int>(joints_.size()); }
  // The spec as given, with tool_link filled in when it was empty.
  const ArmChainSpec& spec() const { return spec_; }
  // Index of chain joint i in the UrdfModel.
  int model_joint(int i) const { return joints_.at(static_cast<std::size_t>(i)).model_index; }
  // Position limits of chain joint i ([rad] or [m]; ±infinity without limits).
  double lower_limit(int i) const { return joints_.at(static_cast<std::size_t>(i)).lower; }
  double upper_limit(int i) const { return joints_.at(static_cast<std::size_t>(i)).upper; }

  // X_BT: the tool link's orientation and the tool point, in the root frame B, for chain
  // joint positions q (size() entries).
  Eigen::Isometry3d tool_pose_B(const Eigen::VectorXd& q) const;
  Eigen::Vector3d tool_position_B(const Eigen::VectorXd& q) const {
    return tool_pose_B(q).translation();
  }
  // ∂p_tool_B/∂q (3 × size()), analytic.
  Eigen::Matrix<double, 3, Eigen::Dynamic> position_jacobian_B(const Eigen::VectorXd& q) const;

  // True when the chain has the yaw + two parallel pitch structure of the header (checked at
  // construction with a tolerance of 1e-9): inverse_kinematics() then uses the closed form.
  bool has_closed_form_ik() const { return closed_form_.valid; }
  // Why not, when has_closed_form_ik() is false.
  const std::string& closed_form_problem() const { return closed_form_.problem; }

  // Tool position goal p_goal_B [m] in the root frame; seed: size() joint positions used to pick
  // among solutions (nearest in the Euclidean norm), as the first start of the numeric solver
  // and as q1 on the yaw axis (closed form). Deterministic: the same arguments give the same
  // bits. Throws std::invalid_argument when seed has the wrong size or options are invalid.
  IkResult inverse_kinematics(const Eigen::Vector3d& p_goal_B, const Eigen::VectorXd& seed,
                              const IkOptions& options = {}) const;

  // Closed-form structure only (0 otherwise): reach of the planar pair (|b2| − |b3|,
  // |b2| + |b3|) measured from S [m], and S itself.
  double min_reach_m() const { return closed_form_.min_reach; }
  double max_reach_m() const { return closed_form_.max_reach; }
  const Eigen::Vector3d& shoulder_B() const { return closed_form_.S; }

 private:
  struct ChainJoint {
    int model_index = -1;
    std::string name;
    JointType type = JointType::fixed;
    // Joint frame in the previous chain joint's child link (the root for the first joint),
    // fixed joints in between folded in.
    Eigen::Isometry3d X_prev_J = Eigen::Isometry3d::Identity();
    Eigen::Vector3d axis_J = Eigen::Vector3d::UnitZ();
    double lower = 0.0, upper = 0.0;
  };
  struct ClosedForm {
    bool valid = false;
    std::string problem;
    Eigen::Vector3d u1, u2, v, S, b2, b3;
    double s3 = 1.0;  // +1 when joint 3's axis is u2, −1 when it is −u2
    double L2 = 0, L3 = 0, phi2 = 0, phi3 = 0, min_reach = 0, max_reach = 0;
  };
  struct NumericIk;  // the KDL solver (arm_kinematics.cpp)
  void resolve_tool_link(const UrdfModel& model);
  void analyse_closed_form();
  IkResult closed_form_ik(const Eigen::Vector3d& p_goal_B, const Eigen::VectorXd& seed) const;

  std::string source_;  // the URDF file, for messages
  ArmChainSpec spec_;
  std::vector<ChainJoint> joints_;
  // Fixed joints from the last joint's child link C to the tool link L (identity, and unused,
  // when L is C), and the tool point in C.
  bool tool_link_offset_ = false;
  Eigen::Isometry3d X_C_L_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d p_tool_C_m_ = Eigen::Vector3d::Zero();
  double length_scale_m_ = 1.0;  // the chain's size: scales the numeric solver's task weights
  ClosedForm closed_form_;
};

}  // namespace aerowrench::sim
