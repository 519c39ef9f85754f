#include "sim/model/robot.hpp"

#include <BulletCollision/BroadphaseCollision/btBroadphaseProxy.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "check/parameter_check.hpp"
#include "sim/model/collision_shapes.hpp"
#include "sim/model/model_error.hpp"
#include "sim/world/bullet_conversions.hpp"

namespace aerowrench::sim {
namespace {

std::string where(const UrdfModel& model, const std::string& what) {
  return model.source_path.string() + ": " + what;
}

// Mass, principal moments and the principal COM frame X_LC of one link.
struct LinkMass {
  double mass_kg = 0.0;
  btVector3 principal_moments{0.0, 0.0, 0.0};  // [kg m²]
  Eigen::Isometry3d X_LC = Eigen::Isometry3d::Identity();
};

LinkMass link_mass(const Inertial* inertial_or_null) {
  LinkMass out;
  if (inertial_or_null == nullptr) return out;  // a massless frame: COM frame = link frame
  const Inertial& inertial = *inertial_or_null;
  out.mass_kg = inertial.mass_kg;
  // I_I = rot · diag · rotᵀ; the Jacobi rotations compose to a proper rotation.
  btMatrix3x3 inertia = to_bullet(inertial.I_I);
  btMatrix3x3 rot;
  inertia.diagonalize(rot, 1e-14, 64);
  out.principal_moments = btVector3(inertia[0][0], inertia[1][1], inertia[2][2]);
  out.X_LC = inertial.X_LI;
  out.X_LC.linear() = inertial.X_LI.linear() * to_eigen(rot);
  return out;
}

// The rigid bodies Bullet gets. With merging, a link on a fixed joint is carried by its parent's
// body, so each body is rooted at the root link or at a link whose joint moves; without merging
// every link is a body. Bodies are numbered like their root links (parents first).
struct BodyLayout {
  std::vector<int> root_link;           // per body: the link that roots it, ascending
  std::vector<int> body_of_link;        // per link: its body (0 = the base)
  std::vector<Eigen::Isometry3d> X_RL;  // per link: link frame in its body's root link frame
};

BodyLayout body_layout(const UrdfModel& model, bool merge_fixed_links) {
  BodyLayout out;
  const std::size_t n = model.links.size();
  out.body_of_link.assign(n, 0);
  out.X_RL.assign(n, Eigen::Isometry3d::Identity());
  out.root_link.push_back(0);
  for (std::size_t k = 1; k < n; ++k) {
    const Joint& joint = model.joints[k - 1];
    const auto parent = static_cast<std::size_t>(joint.parent_link);
    if (merge_fixed_links && !joint.moving()) {
      out.body_of_link[k] = out.body_of_link[parent];
      out.X_RL[k] = out.X_RL[parent] * joint.X_PJ;  // a fixed joint's frame is the child frame
    } else {
      out.body_of_link[k] = static_cast<int>(out.root_link.size());
      out.root_link.push_back(static_cast<int>(k));
    }
  }
  return out;
}

// Mass properties of one body: a single link's own, or those of several links rigidly joined,
// combined in the root link frame R (parallel-axis theorem with each link's rotated inertia):
//   m = Σ m_k,  c = Σ m_k c_k / m,  I_c = Σ R_k I_k R_kᵀ + m_k (|d_k|² 1 − d_k d_kᵀ),  d_k = c_k −
//   c.
LinkMass body_mass(const UrdfModel& model, const BodyLayout& layout, int body) {
  std::vector<std::size_t> members;
  for (std::size_t k = 0; k < model.links.size(); ++k) {
    if (layout.body_of_link[k] == body) members.push_back(k);
  }
  if (members.size() == 1) {
    const Link& link = model.links[members.front()];
    return link_mass(link.inertial ? &*link.inertial : nullptr);
  }
  Inertial combined;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const std::size_t k : members) {
    const std::optional<Inertial>& inertial = model.links[k].inertial;
    if (!inertial) continue;
    combined.mass_kg += inertial->mass_kg;
    moment += inertial->mass_kg * (layout.X_RL[k] * inertial->X_LI.translation());
  }
  if (combined.mass_kg <= 0.0) return link_mass(nullptr);
  const Eigen::Vector3d c_R = moment / combined.mass_kg;
  Eigen::Matrix3d I_R = Eigen::Matrix3d::Zero();
  for (const std::size_t k : members) {
    const std::optional<Inertial>& inertial = model.links[k].inertial;
    if (!inertial) continue;
    const Eigen::Matrix3d R_RI = layout.X_RL[k].linear() * inertial->X_LI.linear();
    const Eigen::Vector3d d = layout.X_RL[k] * inertial->X_LI.translation() - c_R;
    I_R += R_RI * inertial->I_I * R_RI.transpose() +
           inertial->mass_kg * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  combined.X_LI.translation() = c_R;
  combined.I_I = 0.5 * (I_R + I_R.transpose());
  return link_mass(&combined);
}

// Mass of the root link and the links fixed to it [kg]: the base body with merged fixed links,
// and what a floating base carries directly without merging.
double root_body_mass_kg(const UrdfModel& model) {
  std::vector<bool> in_root_body(model.links.size(), false);
  in_root_body[0] = true;
  double mass = model.links[0].inertial ? model.links[0].inertial->mass_kg : 0.0;
  for (const Joint& joint : model.joints) {
    const auto child = static_cast<std::size_t>(joint.child_link);
    in_root_body[child] =
        !joint.moving() && in_root_body[static_cast<std::size_t>(joint.parent_link)];
    if (in_root_body[child] && model.links[child].inertial) {
      mass += model.links[child].inertial->mass_kg;
    }
  }
  return mass;
}

// True for links welded to the world: the root of a fixed base and links joined to it only by
// fixed joints.
std::vector<bool> static_links(const UrdfModel& model, bool fixed_base) {
  std::vector<bool> result(model.links.size(), false);
  result[0] = fixed_base;
  for (const Joint& joint : model.joints) {
    result[static_cast<std::size_t>(joint.child_link)] =
        !joint.moving() && result[static_cast<std::size_t>(joint.parent_link)];
  }
  return result;
}

btQuaternion quaternion_of(const Eigen::Isometry3d& X) {
  return to_bullet(Eigen::Quaterniond(X.linear()).normalized());
}

// Link COM world transforms from the multibody's current coordinates (the recursion of
// btMultiBody::forwardKinematics, without writing to the multibody).
std::vector<btTransform> com_transforms(const btMultiBody& mb) {
  const int n = mb.getNumLinks();
  std::vector<btQuaternion> world_to_local(static_cast<std::size_t>(n + 1));
  std::vector<btVector3> origin(static_cast<std::size_t>(n + 1));
  world_to_local[0] = mb.getWorldToBaseRot();
  origin[0] = mb.getBasePos();
  for (int k = 0; k < n; ++k) {
    const std::size_t parent = static_cast<std::size_t>(mb.getParent(k) + 1);
    const std::size_t self = static_cast<std::size_t>(k + 1);
    world_to_local[self] = mb.getParentToLocalRot(k) * world_to_local[parent];
    origin[self] = origin[parent] + quatRotate(world_to_local[self].inverse(), mb.getRVector(k));
  }
  std::vector<btTransform> result(static_cast<std::size_t>(n + 1));
  for (std::size_t i = 0; i < result.size(); ++i) {
    result[i] = btTransform(world_to_local[i].inverse(), origin[i]);
  }
  return result;
}

// COM frame pose in W of body `body` (Bullet index + 1): its collider's transform, which Bullet
// updates at the end of every step and Robot::update_kinematics() after every set_*.
const btTransform& body_pose_W(const btMultiBody& mb, std::size_t body) {
  const btMultiBodyLinkCollider* collider =
      body == 0 ? mb.getBaseCollider() : mb.getLink(static_cast<int>(body) - 1).m_collider;
  return collider->getWorldTransform();
}

// X_WC · X_CL with 3×3 products (Eigen's generic Isometry product costs several times more; this
// runs for every link and rotor at every step).
Eigen::Isometry3d compose(const btTransform& X_WC, const Eigen::Isometry3d& X_CL) {
  const Eigen::Matrix3d R_WC = to_eigen(X_WC.getBasis());
  Eigen::Isometry3d X_WL;
  X_WL.linear().noalias() = R_WC * X_CL.linear();
  X_WL.translation().noalias() = R_WC * X_CL.translation();
  X_WL.translation() += to_eigen(X_WC.getOrigin());
  X_WL.makeAffine();
  return X_WL;
}

// A floating base must carry mass: Bullet would move a massless root body freely.
void check_floating_base_mass(const UrdfModel& model) {
  if (root_body_mass_kg(model) != 0.0) return;
  throw ModelError(where(model, "link '" + model.links[0].name +
                                    "': massless floating base (neither the root link nor a "
                                    "link fixed to it has mass): massless link would move "
                                    "freely: give it an <inertial> or load the robot with "
                                    "a fixed base"));
}

// Sets up Bullet link `k` of `mb`: its mass `m` and the joint that moves it relative to Bullet
// link `bullet_parent`, from the URDF joint and the COM frames X_LC of the joint's parent and
// child links.
void setup_link(btMultiBody& mb, int k, const LinkMass& m, int bullet_parent, const Joint& joint,
                const Eigen::Isometry3d& X_LC_parent, const Eigen::Isometry3d& X_LC_child) {
  // The joint frame J (= child link frame at q = 0) seen from the parent body's COM frame, and
  // from the child body's COM frame.
  const Eigen::Isometry3d X_CpJ = X_LC_parent.inverse() * joint.X_PJ;
  const Eigen::Isometry3d X_CcJ = X_LC_child.inverse();
  const btQuaternion rot_parent_to_this = quaternion_of(X_CcJ) * quaternion_of(X_CpJ).inverse();
  const btVector3 parent_com_to_pivot = to_bullet(Eigen::Vector3d(X_CpJ.translation()));
  const btVector3 pivot_to_com = -to_bullet(Eigen::Vector3d(X_CcJ.translation()));
  const btVector3 axis = to_bullet(Eigen::Vector3d(X_CcJ.linear() * joint.axis_J));
  switch (joint.type) {
    case JointType::revolute:
    case JointType::continuous:
      mb.setupRevolute(k, m.mass_kg, m.principal_moments, bullet_parent, rot_parent_to_this, axis,
                       parent_com_to_pivot, pivot_to_com, /*disableParentCollision=*/true);
      break;
    case JointType::prismatic:
      mb.setupPrismatic(k, m.mass_kg, m.principal_moments, bullet_parent, rot_parent_to_this, axis,
                        parent_com_to_pivot, pivot_to_com, /*disableParentCollision=*/true);
      break;
    case JointType::fixed:
      mb.setupFixed(k, m.mass_kg, m.principal_moments, bullet_parent, rot_parent_to_this,
                    parent_com_to_pivot, pivot_to_com);
      break;
  }
}

// Broadphase group and mask of a collider: none for a body without geometry (never paired),
// static for a body welded to the world (never paired with another static one), else all.
struct CollisionFilter {
  int group = btBroadphaseProxy::DefaultFilter;
  int mask = btBroadphaseProxy::AllFilter;
};

CollisionFilter collision_filter(bool has_geometry, bool is_static) {
  if (!has_geometry) return {0, 0};
  if (is_static) {
    return {btBroadphaseProxy::StaticFilter,
            btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter};
  }
  return {};
}

}  // namespace

// The Bullet bodies: the links each carries, and per body (0 the base, b Bullet link b − 1) its
// mass, principal moments and COM frame in its root link's frame.
struct Robot::BodyPlan {
  BodyLayout layout;
  std::vector<LinkMass> masses;
};

void RobotOptions::validate() const {
  if (!X_WB.matrix().allFinite()) {
    throw std::invalid_argument("robot.X_WB: expected a finite pose");
  }
  const Eigen::Matrix3d R = X_WB.linear();
  if (!(R.transpose() * R).isApprox(Eigen::Matrix3d::Identity(), 1e-9) || R.determinant() < 0.0) {
    throw std::invalid_argument("robot.X_WB: the rotation part is not a rotation matrix");
  }
  check::require_positive("robot.friction_smoothing_velocity", friction_smoothing_velocity);
}

Robot::Robot(btMultiBodyDynamicsWorld& world, const WorldSettings& settings, UrdfModel model,
             const RobotOptions& options)
    : world_(world), model_(std::move(model)), options_(options) {
  options_.validate();
  if (!options_.fixed_base) check_floating_base_mass(model_);
  const BodyPlan plan = plan_bodies();
  build_multibody(plan, settings);
  add_colliders(plan, settings);
  if (options_.enforce_joint_limits) add_joint_limits();
  joint_dynamics_torques_ = Eigen::VectorXd::Zero(model_.joint_count());
}

Robot::BodyPlan Robot::plan_bodies() {
  BodyPlan plan{body_layout(model_, options_.merge_fixed_links), {}};
  const BodyLayout& layout = plan.layout;
  const int n_bodies = static_cast<int>(layout.root_link.size());
  body_root_link_ = layout.root_link;
  plan.masses.reserve(static_cast<std::size_t>(n_bodies));
  for (int b = 0; b < n_bodies; ++b) plan.masses.push_back(body_mass(model_, layout, b));
  for (int k = 0; k < model_.link_count(); ++k) {
    const auto link = static_cast<std::size_t>(k);
    const int body = layout.body_of_link[link];
    const Eigen::Isometry3d& X_RC = plan.masses[static_cast<std::size_t>(body)].X_LC;
    X_LC_.push_back(layout.root_link[static_cast<std::size_t>(body)] == k
                        ? X_RC
                        : Eigen::Isometry3d(layout.X_RL[link].inverse() * X_RC));
    body_of_link_.push_back(body - 1);
    X_CL_.push_back(X_LC_.back().inverse());
  }
  for (const Joint& joint : model_.joints) {
    const int body = layout.body_of_link[static_cast<std::size_t>(joint.child_link)];
    const bool own_body = layout.root_link[static_cast<std::size_t>(body)] == joint.child_link;
    bullet_joint_.push_back(own_body ? body - 1 : -1);
  }
  return plan;
}

void Robot::build_multibody(const BodyPlan& plan, const WorldSettings& settings) {
  const std::vector<LinkMass>& masses = plan.masses;
  const int n_bodies = static_cast<int>(masses.size());
  multibody_ = std::make_unique<btMultiBody>(n_bodies - 1, masses[0].mass_kg,
                                             masses[0].principal_moments, options_.fixed_base,
                                             /*canSleep=*/false);
  for (int b = 1; b < n_bodies; ++b) {
    const auto child = static_cast<std::size_t>(plan.layout.root_link[static_cast<std::size_t>(b)]);
    const Joint& joint = model_.joints[child - 1];
    const auto parent = static_cast<std::size_t>(joint.parent_link);
    setup_link(*multibody_, b - 1, masses[static_cast<std::size_t>(b)], body_of_link_[parent],
               joint, X_LC_[parent], X_LC_[child]);
  }
  multibody_->setHasSelfCollision(options_.self_collision);
  multibody_->finalizeMultiDof();
  multibody_->setLinearDamping(settings.linear_damping);
  multibody_->setAngularDamping(settings.angular_damping);
  multibody_->setMaxCoordinateVelocity(settings.max_coordinate_velocity);
  multibody_->setCanSleep(false);
  multibody_->setBaseWorldTransform(to_bullet(options_.X_WB * X_LC_[0]));
  world_.addMultiBody(multibody_.get());
}

// A collider for the base and every body: a compound of the collision shapes of its links,
// placed in the body's COM frame (X_CG = X_LC⁻¹ · X_LG). A body without geometry gets an empty
// compound in no collision group, so that constraints on it are still solved (their island
// comes from the collider) while the broadphase never pairs it. With compound_aabb_trees the
// children sit in a dynamic AABB tree: Bullet then tests a pair of colliders child against
// child only where the boxes overlap, instead of every child of one against the other's box
// (the merged base of pelican_arm_pendulum has 12 children and 5 self-collision pairs).
void Robot::add_colliders(const BodyPlan& plan, const WorldSettings& settings) {
  const std::vector<bool> is_static = static_links(model_, options_.fixed_base);
  const std::vector<btTransform> X_WC = com_transforms(*multibody_);
  const int n_bodies = static_cast<int>(plan.layout.root_link.size());
  shape_links_.resize(static_cast<std::size_t>(n_bodies));
  for (int b = 0; b < n_bodies; ++b) {
    const auto body = static_cast<std::size_t>(b);
    std::shared_ptr<btCompoundShape> compound =
        body_shape(b, plan, is_static, settings.collision_margin_m);
    auto collider = std::make_unique<btMultiBodyLinkCollider>(multibody_.get(), b - 1);
    collider->setCollisionShape(compound.get());
    collider->setWorldTransform(X_WC[body]);
    collider->setFriction(settings.contact_friction);
    collider->setRestitution(settings.contact_restitution);
    collider->setActivationState(DISABLE_DEACTIVATION);
    const int root = plan.layout.root_link[body];
    const CollisionFilter filter =
        collision_filter(!shape_links_[body].empty(), is_static[static_cast<std::size_t>(root)]);
    world_.addCollisionObject(collider.get(), filter.group, filter.mask);
    if (b == 0) {
      multibody_->setBaseCollider(collider.get());
    } else {
      multibody_->getLink(b - 1).m_collider = collider.get();
    }
    shapes_.push_back(std::move(compound));
    colliders_.push_back(std::move(collider));
  }
  update_kinematics();
}

std::shared_ptr<btCompoundShape> Robot::body_shape(int body, const BodyPlan& plan,
                                                   const std::vector<bool>& is_static,
                                                   double margin_m) {
  const std::vector<int>& body_of_link = plan.layout.body_of_link;
  std::vector<int>& shape_links = shape_links_[static_cast<std::size_t>(body)];
  for (int k = 0; k < model_.link_count(); ++k) {
    if (body_of_link[static_cast<std::size_t>(k)] != body) continue;
    const std::size_t n = model_.links[static_cast<std::size_t>(k)].collisions.size();
    shape_links.insert(shape_links.end(), n, k);
  }
  auto compound = std::make_shared<btCompoundShape>(options_.compound_aabb_trees,
                                                    static_cast<int>(shape_links.size()));
  for (int k = 0; k < model_.link_count(); ++k) {
    if (body_of_link[static_cast<std::size_t>(k)] != body) continue;
    const Link& link = model_.links[static_cast<std::size_t>(k)];
    for (const Collision& collision : link.collisions) {
      std::shared_ptr<btCollisionShape> shape;
      try {
        shape = make_collision_shape(collision.geometry, is_static[static_cast<std::size_t>(k)],
                                     margin_m);
      } catch (const ModelError& e) {
        throw collision_mesh_error(model_, link, e);
      }
      compound->addChildShape(
          to_bullet(X_LC_[static_cast<std::size_t>(k)].inverse() * collision.X_LG), shape.get());
      shapes_.push_back(std::move(shape));
    }
  }
  return compound;
}

void Robot::add_joint_limits() {
  for (int j = 0; j < model_.joint_count(); ++j) {
    const Joint& joint = model_.joints[static_cast<std::size_t>(j)];
    const bool limited =
        (joint.type == JointType::revolute || joint.type == JointType::prismatic) &&
        joint.limits.has_position_limits;
    if (!limited) continue;
    auto constraint = std::make_unique<btMultiBodyJointLimitConstraint>(
        multibody_.get(), bullet_joint_[static_cast<std::size_t>(j)], joint.limits.lower,
        joint.limits.upper);
    world_.addMultiBodyConstraint(constraint.get());
    limit_constraints_.push_back(std::move(constraint));
  }
}

Robot::~Robot() {
  for (auto& constraint : limit_constraints_) world_.removeMultiBodyConstraint(constraint.get());
  for (auto& collider : colliders_) world_.removeCollisionObject(collider.get());
  world_.removeMultiBody(multibody_.get());
}

void Robot::check_link(int link) const {
  if (link < 0 || link >= link_count()) {
    throw std::invalid_argument(where(model_, "link index " + std::to_string(link) +
                                                  " out of range [0, " +
                                                  std::to_string(link_count()) + ")"));
  }
}

void Robot::check_joint(int joint) const {
  if (joint < 0 || joint >= joint_count()) {
    throw std::invalid_argument(where(model_, "joint index " + std::to_string(joint) +
                                                  " out of range [0, " +
                                                  std::to_string(joint_count()) + ")"));
  }
}

int Robot::bullet_link_index(int link) const {
  check_link(link);
  return body_of_link_[static_cast<std::size_t>(link)];
}

int Robot::bullet_joint_index(int joint) const {
  check_joint(joint);
  return bullet_joint_[static_cast<std::size_t>(joint)];
}

int Robot::link_of_collider_child(int bullet_link, int child_shape) const {
  if (bullet_link < -1 || bullet_link >= multibody_->getNumLinks()) {
    throw std::invalid_argument(where(model_, "Bullet link index " + std::to_string(bullet_link) +
                                                  " out of range [-1, " +
                                                  std::to_string(multibody_->getNumLinks()) + ")"));
  }
  const auto body = static_cast<std::size_t>(bullet_link + 1);
  const std::vector<int>& shape_links = shape_links_[body];
  if (child_shape < 0 || child_shape >= static_cast<int>(shape_links.size())) {
    return body_root_link_[body];
  }
  return shape_links[static_cast<std::size_t>(child_shape)];
}

void Robot::update_kinematics() {
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  multibody_->forwardKinematics(world_to_local, local_origin);
  multibody_->updateCollisionObjectWorldTransforms(world_to_local, local_origin);
}

// ---- State -------------------------------------------------------------------------------

RobotState Robot::state() const {
  RobotState s;
  s.X_WB = base_pose_W();
  s.v_WB = base_linear_velocity_W();
  s.w_WB = base_angular_velocity_W();
  s.q = joint_positions();
  s.qd = joint_velocities();
  return s;
}

void Robot::set_state(const RobotState& state) {
  if (state.q.size() != joint_count() || state.qd.size() != joint_count()) {
    throw std::invalid_argument(
        where(model_, "set_state: q and qd need " + std::to_string(joint_count()) + " entries"));
  }
  for (int j = 0; j < joint_count(); ++j) {
    if (!model_.joints[static_cast<std::size_t>(j)].moving()) continue;
    const int k = bullet_joint_[static_cast<std::size_t>(j)];
    multibody_->setJointPos(k, state.q[j]);
    multibody_->setJointVel(k, state.qd[j]);
  }
  set_base_pose_W(state.X_WB);  // updates kinematics
  set_base_velocity_W(state.v_WB, state.w_WB);
}

Eigen::Isometry3d Robot::base_pose_W() const {
  return compose(multibody_->getBaseWorldTransform(), X_CL_[0]);
}

Eigen::Vector3d Robot::base_angular_velocity_W() const {
  return to_eigen(multibody_->getBaseOmega());
}

Eigen::Vector3d Robot::base_linear_velocity_W() const {
  // v_o = v_c + ω × (p_o − p_c), with p_o − p_c = R_WC p_CL (the link origin in the COM frame)
  const Eigen::Vector3d c_to_o_W =
      to_eigen(multibody_->getBaseWorldTransform().getBasis()) * X_CL_[0].translation();
  return to_eigen(multibody_->getBaseVel()) + base_angular_velocity_W().cross(c_to_o_W);
}

Robot::BaseMotionW Robot::base_motion_W() const {
  const btTransform X_WC = multibody_->getBaseWorldTransform();
  const Eigen::Vector3d c_to_o_W = to_eigen(X_WC.getBasis()) * X_CL_[0].translation();  // p_o − p_c
  BaseMotionW m;
  m.X_WB = compose(X_WC, X_CL_[0]);
  m.omega_W_radps = to_eigen(multibody_->getBaseOmega());
  m.v_W_mps = to_eigen(multibody_->getBaseVel()) +
              m.omega_W_radps.cross(c_to_o_W);  // v_c + ω × (p_o − p_c)
  return m;
}

void Robot::set_base_pose_W(const Eigen::Isometry3d& X_WB) {
  multibody_->setBaseWorldTransform(to_bullet(X_WB * X_LC_[0]));
  update_kinematics();
}

void Robot::set_base_velocity_W(const Eigen::Vector3d& v_WB, const Eigen::Vector3d& w_WB) {
  if (options_.fixed_base) {
    if (v_WB.norm() != 0.0 || w_WB.norm() != 0.0) {
      throw std::invalid_argument(
          where(model_, "the base is fixed; it cannot be given a velocity"));
    }
    return;
  }
  const Eigen::Vector3d p_c = to_eigen(multibody_->getBasePos());
  const Eigen::Vector3d p_o = base_pose_W().translation();
  multibody_->setBaseOmega(to_bullet(w_WB));
  multibody_->setBaseVel(to_bullet(Eigen::Vector3d(v_WB + w_WB.cross(p_c - p_o))));
}

Eigen::Isometry3d Robot::link_pose_W(int link) const {
  check_link(link);
  const auto body = static_cast<std::size_t>(body_of_link_[static_cast<std::size_t>(link)] + 1);
  return compose(body_pose_W(*multibody_, body), X_CL_[static_cast<std::size_t>(link)]);
}

Eigen::Isometry3d Robot::link_pose_W(std::string_view link_name) const {
  return link_pose_W(link_index(link_name));
}

std::vector<Eigen::Isometry3d> Robot::link_poses_W() const {
  std::vector<Eigen::Isometry3d> X_WL(X_LC_.size());
  for (std::size_t i = 0; i < X_WL.size(); ++i) {
    const auto body = static_cast<std::size_t>(body_of_link_[i] + 1);
    X_WL[i] = compose(body_pose_W(*multibody_, body), X_CL_[i]);
  }
  return X_WL;
}

LinkVelocity Robot::link_velocity_W(int link) const {
  check_link(link);
  const int n = multibody_->getNumLinks();
  btAlignedObjectArray<btVector3> omega, vel;
  omega.resize(n + 1);
  vel.resize(n + 1);
  multibody_->compTreeLinkVelocities(&omega[0], &vel[0]);  // in each body's COM frame
  const int body = body_of_link_[static_cast<std::size_t>(link)] + 1;
  const btTransform& X_WC = body_pose_W(*multibody_, static_cast<std::size_t>(body));
  const Eigen::Vector3d w = to_eigen(X_WC.getBasis() * omega[body]);
  const Eigen::Vector3d v_c = to_eigen(X_WC.getBasis() * vel[body]);
  const Eigen::Isometry3d X_WL = compose(X_WC, X_CL_[static_cast<std::size_t>(link)]);
  return {v_c + w.cross(X_WL.translation() - to_eigen(X_WC.getOrigin())), w};
}

Eigen::Vector3d Robot::link_angular_velocity_W(int link) const {
  return link_velocity_W(link).w_W_radps;
}

Eigen::Vector3d Robot::link_linear_velocity_W(int link) const {
  return link_velocity_W(link).v_W_mps;
}

double Robot::joint_position(int joint) const {
  check_joint(joint);
  if (!model_.joints[static_cast<std::size_t>(joint)].moving()) return 0.0;
  return multibody_->getJointPos(bullet_joint_[static_cast<std::size_t>(joint)]);
}

double Robot::joint_position(std::string_view joint_name) const {
  return joint_position(joint_index(joint_name));
}

double Robot::joint_velocity(int joint) const {
  check_joint(joint);
  if (!model_.joints[static_cast<std::size_t>(joint)].moving()) return 0.0;
  return multibody_->getJointVel(bullet_joint_[static_cast<std::size_t>(joint)]);
}

double Robot::joint_velocity(std::string_view joint_name) const {
  return joint_velocity(joint_index(joint_name));
}

Eigen::VectorXd Robot::joint_positions() const {
  Eigen::VectorXd q(joint_count());
  for (int j = 0; j < joint_count(); ++j) q[j] = joint_position(j);
  return q;
}

Eigen::VectorXd Robot::joint_velocities() const {
  Eigen::VectorXd qd(joint_count());
  for (int j = 0; j < joint_count(); ++j) qd[j] = joint_velocity(j);
  return qd;
}

void Robot::set_joint_position(int joint, double q) {
  check_joint(joint);
  if (!model_.joints[static_cast<std::size_t>(joint)].moving()) return;
  multibody_->setJointPos(bullet_joint_[static_cast<std::size_t>(joint)], q);
  update_kinematics();
}

void Robot::set_joint_velocity(int joint, double qd) {
  check_joint(joint);
  if (!model_.joints[static_cast<std::size_t>(joint)].moving()) return;
  multibody_->setJointVel(bullet_joint_[static_cast<std::size_t>(joint)], qd);
}

void Robot::set_joint_positions(const Eigen::VectorXd& q) {
  if (q.size() != joint_count()) {
    throw std::invalid_argument(where(
        model_, "set_joint_positions: expected " + std::to_string(joint_count()) + " entries"));
  }
  for (int j = 0; j < joint_count(); ++j) {
    if (model_.joints[static_cast<std::size_t>(j)].moving()) {
      multibody_->setJointPos(bullet_joint_[static_cast<std::size_t>(j)], q[j]);
    }
  }
  update_kinematics();
}

void Robot::set_joint_velocities(const Eigen::VectorXd& qd) {
  if (qd.size() != joint_count()) {
    throw std::invalid_argument(where(
        model_, "set_joint_velocities: expected " + std::to_string(joint_count()) + " entries"));
  }
  for (int j = 0; j < joint_count(); ++j) {
    if (model_.joints[static_cast<std::size_t>(j)].moving()) {
      multibody_->setJointVel(bullet_joint_[static_cast<std::size_t>(j)], qd[j]);
    }
  }
}

// ---- Loads -------------------------------------------------------------------------------

void Robot::apply_force_W(int link, const Eigen::Vector3d& f_W, const Eigen::Vector3d& p_W) {
  const int k = bullet_link_index(link);
  const btVector3 f = to_bullet(f_W);
  if (k < 0) {
    const btVector3 r = to_bullet(p_W) - multibody_->getBasePos();
    multibody_->addBaseForce(f);
    multibody_->addBaseTorque(r.cross(f));
  } else {
    const btVector3 r = to_bullet(p_W) - multibody_->localPosToWorld(k, btVector3(0, 0, 0));
    multibody_->addLinkForce(k, f);
    multibody_->addLinkTorque(k, r.cross(f));
  }
}

void Robot::apply_torque_W(int link, const Eigen::Vector3d& tau_W) {
  const int k = bullet_link_index(link);
  if (k < 0) {
    multibody_->addBaseTorque(to_bullet(tau_W));
  } else {
    multibody_->addLinkTorque(k, to_bullet(tau_W));
  }
}

Robot::LinkPoint Robot::link_point(int link, const Eigen::Vector3d& p_L_m) const {
  check_link(link);
  const Eigen::Isometry3d& X_CL = X_CL_[static_cast<std::size_t>(link)];
  LinkPoint point;
  point.link = link;
  point.bullet_link = body_of_link_[static_cast<std::size_t>(link)];
  point.lever_C_m = X_CL * p_L_m;  // from the origin of C, the body's centre of mass
  point.z_C = X_CL.linear().col(2);
  return point;
}

Robot::LinkPointW Robot::link_point_W(const LinkPoint& point) const {
  const btTransform& X_WC =
      body_pose_W(*multibody_, static_cast<std::size_t>(point.bullet_link + 1));
  const Eigen::Matrix3d R_WC = to_eigen(X_WC.getBasis());
  LinkPointW at;
  at.lever_W_m.noalias() = R_WC * point.lever_C_m;
  at.z_W.noalias() = R_WC * point.z_C;
  at.point_W_m = at.lever_W_m + to_eigen(X_WC.getOrigin());
  return at;
}

void Robot::apply_wrench_W(const LinkPoint& point, const LinkPointW& at,
                           const Eigen::Vector3d& f_W_N, const Eigen::Vector3d& tau_W_Nm) {
  // Bullet takes a body's torque about its centre of mass, the origin of C.
  const btVector3 f = to_bullet(f_W_N);
  const Eigen::Vector3d torque_W_Nm = at.lever_W_m.cross(f_W_N) + tau_W_Nm;
  const btVector3 torque = to_bullet(torque_W_Nm);
  if (point.bullet_link < 0) {
    multibody_->addBaseForce(f);
    multibody_->addBaseTorque(torque);
  } else {
    multibody_->addLinkForce(point.bullet_link, f);
    multibody_->addLinkTorque(point.bullet_link, torque);
  }
}

void Robot::apply_joint_torque(int joint, double tau) {
  check_joint(joint);
  if (!model_.joints[static_cast<std::size_t>(joint)].moving()) {
    throw std::invalid_argument(
        where(model_, "joint '" + model_.joints[static_cast<std::size_t>(joint)].name +
                          "' is fixed; it takes no joint torque"));
  }
  multibody_->addJointTorque(bullet_joint_[static_cast<std::size_t>(joint)], tau);
}

void Robot::apply_joint_dynamics() {
  for (int j = 0; j < joint_count(); ++j) {
    const Joint& joint = model_.joints[static_cast<std::size_t>(j)];
    double tau = 0.0;
    if (joint.moving() && (joint.damping > 0.0 || joint.friction > 0.0)) {
      const int k = bullet_joint_[static_cast<std::size_t>(j)];
      const double qd = multibody_->getJointVel(k);
      tau = -joint.damping * qd -
            joint.friction * std::tanh(qd / options_.friction_smoothing_velocity);
      multibody_->addJointTorque(k, tau);
    }
    joint_dynamics_torques_[j] = tau;
  }
}

// ---- Mass properties ---------------------------------------------------------------------

namespace {

double bullet_mass(const btMultiBody& mb, int k) {
  return k < 0 ? mb.getBaseMass() : mb.getLinkMass(k);
}

btVector3 bullet_inertia(const btMultiBody& mb, int k) {
  return k < 0 ? mb.getBaseInertia() : mb.getLinkInertia(k);
}

}  // namespace

double Robot::total_mass_kg() const {
  double total = 0.0;
  for (int k = -1; k < multibody_->getNumLinks(); ++k) total += bullet_mass(*multibody_, k);
  return total;
}

Eigen::Vector3d Robot::com_W() const {
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  double total = 0.0;
  for (int k = -1; k < multibody_->getNumLinks(); ++k) {
    const double m = bullet_mass(*multibody_, k);
    moment += m * to_eigen(body_pose_W(*multibody_, static_cast<std::size_t>(k + 1)).getOrigin());
    total += m;
  }
  return total > 0.0 ? Eigen::Vector3d(moment / total) : Eigen::Vector3d::Zero();
}

Eigen::Matrix3d Robot::inertia_about_com_W() const {
  const Eigen::Vector3d c = com_W();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (int k = -1; k < multibody_->getNumLinks(); ++k) {
    const auto i = static_cast<std::size_t>(k + 1);
    const double m = bullet_mass(*multibody_, k);
    const Eigen::Matrix3d R = to_eigen(body_pose_W(*multibody_, i).getBasis());
    const Eigen::Vector3d d = to_eigen(body_pose_W(*multibody_, i).getOrigin()) - c;
    const Eigen::Matrix3d diagonal = to_eigen(bullet_inertia(*multibody_, k)).asDiagonal();
    inertia += R * diagonal * R.transpose() +
               m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return inertia;
}

std::vector<BodyMotion> Robot::body_motions_W() const {
  std::vector<BodyMotion> bodies;
  body_motions_W(bodies);
  return bodies;
}

void Robot::body_motions_W(std::vector<BodyMotion>& bodies) const {
  const int n = multibody_->getNumLinks();
  // Per thread, so that a call every physics step allocates nothing after the first.
  thread_local btAlignedObjectArray<btVector3> omega, vel;
  omega.resize(n + 1);
  vel.resize(n + 1);
  multibody_->compTreeLinkVelocities(&omega[0], &vel[0]);  // in each body's COM frame
  bodies.resize(static_cast<std::size_t>(n + 1));
  for (int k = -1; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k + 1);
    const btTransform& X_WC = body_pose_W(*multibody_, i);
    const Eigen::Matrix3d R_WC = to_eigen(X_WC.getBasis());
    BodyMotion& b = bodies[i];
    b.mass_kg = bullet_mass(*multibody_, k);
    b.c_W_m = to_eigen(X_WC.getOrigin());
    b.v_W_mps = R_WC * to_eigen(vel[k + 1]);
    b.h_W_Nms =
        R_WC * to_eigen(bullet_inertia(*multibody_, k)).cwiseProduct(to_eigen(omega[k + 1]));
  }
}

btMultiBodyLinkCollider& Robot::collider(int link) {
  return *colliders_[static_cast<std::size_t>(bullet_link_index(link) + 1)];
}

const btMultiBodyLinkCollider& Robot::collider(int link) const {
  return *colliders_[static_cast<std::size_t>(bullet_link_index(link) + 1)];
}

}  // namespace aerowrench::sim
