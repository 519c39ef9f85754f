#include "runtime/physical_wrench.hpp"

#include "control/euler_kinematics.hpp"
#include "sim/world/contact_loads.hpp"

namespace aerowrench::runtime {
namespace {

// A force and a moment about the base link origin o (where the nominal model puts the centre of
// mass), W.
struct WrenchAtBase {
  Vec3 force_W_N = Vec3::Zero();
  Vec3 moment_W_Nm = Vec3::Zero();

  void add(const Vec3& f_W_N, const Vec3& p_W_m, const Vec3& o_W_m) {
    force_W_N += f_W_N;
    moment_W_Nm += (p_W_m - o_W_m).cross(f_W_N);
  }
};

// [f Σi; Qᵀ τ_B] of a W force and moment, with QT_RT = Q(η)ᵀ R(η)ᵀ of the base's attitude.
control::Vec6 to_estimator_coordinates(const WrenchAtBase& w, const control::Mat3& QT_RT) {
  control::Vec6 out;
  out.head<3>() = world_to_inertial(w.force_W_N);
  out.tail<3>() = QT_RT * world_to_inertial(w.moment_W_Nm);  // (9)
  return out;
}

// The moving links (and an attached object) over one step: the base's load on them from their
// momentum,
//   F = ΔP/dt − m g − F_ext,   M_o = ΔH_O/dt − Σ c_i × m_i g − M_ext,O − o × F,
// with ΔH_O = Σ m_i c_i × Δv_i + Δ(I_i ω_i) (positions at the step's start, where Bullet
// evaluates the loads); its reaction on the base is the joints part.
class MovingLinksMomentum {
 public:
  explicit MovingLinksMomentum(const Vec3& gravity_W_mps2) : gravity_W_mps2_(gravity_W_mps2) {}

  // A load on the links other than gravity and the base's: force at a point, or a pure moment.
  void add_external(const Vec3& force_W_N, const Vec3& moment_about_W_origin_Nm) {
    external_force_W_ += force_W_N;
    external_moment_O_W_ += moment_about_W_origin_Nm;
  }
  // One body's motion at the step's start and end, and its contact loads.
  void add_body(const sim::BodyMotion& b0, const sim::BodyMotion& b1,
                const sim::BodyLoad& contact) {
    const Vec3 dp = b0.mass_kg * (b1.v_W_mps - b0.v_W_mps);
    momentum_change_W_ += dp;
    angular_momentum_change_O_W_ += b0.c_W_m.cross(dp) + (b1.h_W_Nms - b0.h_W_Nms);
    first_moment_W_kgm_ += b0.mass_kg * b0.c_W_m;
    mass_kg_ += b0.mass_kg;
    add_external(contact.force_W_N, contact.moment_about_W_origin_Nm);
  }
  // The reaction on the base about o over a step of dt_s [s].
  WrenchAtBase reaction_on_base(const Vec3& o_W_m, double dt_s) const {
    const Vec3 base_on_links_W =
        momentum_change_W_ / dt_s - mass_kg_ * gravity_W_mps2_ - external_force_W_;
    WrenchAtBase reaction;
    reaction.force_W_N = -base_on_links_W;
    const Vec3 gravity_moment_O_W = first_moment_W_kgm_.cross(gravity_W_mps2_);  // Σ c_i × m_i g
    reaction.moment_W_Nm = -(angular_momentum_change_O_W_ / dt_s - gravity_moment_O_W -
                             external_moment_O_W_ - o_W_m.cross(base_on_links_W));
    return reaction;
  }

 private:
  Vec3 gravity_W_mps2_;
  Vec3 momentum_change_W_ = Vec3::Zero();
  Vec3 angular_momentum_change_O_W_ = Vec3::Zero();
  Vec3 first_moment_W_kgm_ = Vec3::Zero();  // Σ m_i c_i
  Vec3 external_force_W_ = Vec3::Zero();
  Vec3 external_moment_O_W_ = Vec3::Zero();  // about the world origin
  double mass_kg_ = 0.0;
};

}  // namespace

PhysicalWrenchSplit::PhysicalWrenchSplit(const Eigen::Vector3d& gravity_W_mps2)
    : gravity_W_mps2_(gravity_W_mps2) {}

void PhysicalWrenchSplit::begin_period(double thrust_cmd_N, const Vec3& torque_cmd_B_Nm,
                                       const sim::Robot& robot, const sim::SceneObjects* objects,
                                       int carried_object) {
  thrust_cmd_N_ = thrust_cmd_N;
  torque_cmd_B_Nm_ = torque_cmd_B_Nm;
  // Between periods nothing but a physics step moves the robot: the last step's end motion is
  // the period's start.
  if (!bodies_at_last_step_end_) robot.body_motions_W(bodies_);
  objects_ = objects;
  carried_index_ = objects != nullptr ? carried_object : -1;
  if (carried_index_ >= 0) carried_ = objects->motion_W(carried_index_);
  for (control::Vec6& part : integral_) part.setZero();
  commanded_integral_.setZero();
  base_inertial_integral_.setZero();
  duration_s_ = 0.0;
}

void PhysicalWrenchSplit::add_step(const StepStatePaper& state_at_start,
                                   const std::vector<sim::RotorLoad>& rotors,
                                   const AppliedWrench& aero, sim::World& world,
                                   const sim::Robot& robot, double dt_s) {
  robot.body_motions_W(bodies_after_);
  sim::contact_loads_on_bodies(world, robot, dt_s, contacts_);
  const std::vector<sim::BodyLoad>& contacts = contacts_;
  const sim::BodyMotion& base0 = bodies_[0];
  const sim::BodyMotion& base1 = bodies_after_[0];
  const Vec3 o_W = inertial_to_world(state_at_start.p_I_m);

  // The base: rotors on it, the disturbances, its contacts; the rotors elsewhere load the links.
  WrenchAtBase on_base_rotors, on_base_aero, on_base_contacts;
  MovingLinksMomentum links(gravity_W_mps2_);
  if (rotor_on_base_.size() != rotors.size()) {  // the rotor links are fixed over a run
    rotor_on_base_.resize(rotors.size());
    for (std::size_t r = 0; r < rotors.size(); ++r) {
      rotor_on_base_[r] = robot.bullet_link_index(rotors[r].link) < 0 ? 1 : 0;
    }
  }
  for (std::size_t r = 0; r < rotors.size(); ++r) {
    const sim::RotorLoad& rotor = rotors[r];
    if (rotor_on_base_[r] != 0) {
      on_base_rotors.add(rotor.force_W_N, rotor.point_W_m, o_W);
      on_base_rotors.moment_W_Nm += rotor.torque_W_Nm;
    } else {
      links.add_external(rotor.force_W_N,
                         rotor.point_W_m.cross(rotor.force_W_N) + rotor.torque_W_Nm);
    }
  }
  on_base_aero.add(aero.force_W_N, aero.point_W_m, o_W);
  on_base_aero.moment_W_Nm += aero.torque_W_Nm;
  on_base_contacts.force_W_N = contacts[0].force_W_N;
  on_base_contacts.moment_W_Nm =
      contacts[0].moment_about_W_origin_Nm - o_W.cross(contacts[0].force_W_N);

  for (std::size_t i = 1; i < bodies_.size(); ++i) {
    links.add_body(bodies_[i], bodies_after_[i], contacts[i]);
  }
  // An attached object moves with the links: its contacts (with the fingers they cancel) and its
  // weight are theirs, and the attachment constraint is internal.
  if (carried_index_ >= 0) {
    const sim::BodyMotion carried_after = objects_->motion_W(carried_index_);
    links.add_body(carried_, carried_after, objects_->contact_load_W(carried_index_, dt_s));
    carried_ = carried_after;
  }
  const WrenchAtBase on_base_joints = links.reaction_on_base(o_W, dt_s);

  // The base's own rigid-body terms b about o: F_b = m_b(p̈_c − g) and
  // dH_b/dt + (c − o) × F_b, H_b about its centre of mass c.
  WrenchAtBase base_inertial;
  base_inertial.force_W_N =
      base0.mass_kg * ((base1.v_W_mps - base0.v_W_mps) / dt_s - gravity_W_mps2_);
  base_inertial.moment_W_Nm =
      (base1.h_W_Nms - base0.h_W_Nms) / dt_s + (base0.c_W_m - o_W).cross(base_inertial.force_W_N);

  const control::Mat3& Q = state_at_start.Q;
  const control::Mat3 QT_RT = Q.transpose() * state_at_start.R_I_B.transpose();
  control::Vec6 commanded;  // c = [−u R i₃; Qᵀ τ]
  commanded.head<3>() = -thrust_cmd_N_ * state_at_start.R_I_B.col(2);
  commanded.tail<3>() = Q.transpose() * torque_cmd_B_Nm_;
  integral_[source_index(WrenchSource::joints)] +=
      dt_s * to_estimator_coordinates(on_base_joints, QT_RT);
  integral_[source_index(WrenchSource::aero)] +=
      dt_s * to_estimator_coordinates(on_base_aero, QT_RT);
  integral_[source_index(WrenchSource::contacts)] +=
      dt_s * to_estimator_coordinates(on_base_contacts, QT_RT);
  integral_[source_index(WrenchSource::actuator)] +=
      dt_s * (to_estimator_coordinates(on_base_rotors, QT_RT) - commanded);
  commanded_integral_ += dt_s * commanded;
  base_inertial_integral_ += dt_s * to_estimator_coordinates(base_inertial, QT_RT);
  duration_s_ += dt_s;
  bodies_.swap(bodies_after_);
  bodies_at_last_step_end_ = true;
}

WrenchSplit PhysicalWrenchSplit::end_period(const control::Vec6& unknown_wrench) const {
  WrenchSplit parts;
  for (std::size_t i = 0; i < kWrenchSourceCount; ++i) parts[i] = integral_[i] / duration_s_;
  // mismatch = n − b, with n = w_u + c.
  parts[source_index(WrenchSource::mismatch)] =
      unknown_wrench + (commanded_integral_ - base_inertial_integral_) / duration_s_;
  return parts;
}

}  // namespace aerowrench::runtime
