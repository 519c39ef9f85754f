#include "observation.hpp"

#include <pybind11/numpy.h>

#include "runtime/period_log.hpp"

namespace py = pybind11;

namespace aerowrench::python {
namespace {

// A new float64 array holding a copy of v.
py::array_t<double> vector(const Eigen::VectorXd& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

// A body state in both conventions: W and the URDF body (z up), and the paper's Σi, Σb (z down).
py::dict state_dict(const runtime::BodyStateWorld& w, const runtime::BodyStatePaper& p) {
  py::dict d;
  d["p_W_m"] = vector(w.p_W_m);
  d["v_W_mps"] = vector(w.v_W_mps);
  const Eigen::Quaterniond& q = w.q_W_B;
  d["q_W_B_wxyz"] = vector(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()));
  d["omega_W_radps"] = vector(w.omega_W_radps);
  d["p_I_m"] = vector(p.p_I_m);
  d["p_dot_I_mps"] = vector(p.p_dot_I_mps);
  d["eta_rad"] = vector(p.eta_rad);
  d["eta_dot_radps"] = vector(p.eta_dot_radps);
  d["omega_B_radps"] = vector(p.omega_B_radps);
  return d;
}

}  // namespace

py::dict observation_dict(const runtime::PeriodObservation& obs) {
  py::dict d;
  d["t_s"] = obs.t_s;
  d["period_index"] = obs.period_index;
  d["sensed"] = state_dict(obs.measured, obs.measured_paper);
  py::dict estimate;
  estimate["wrench_paper"] = vector(obs.wrench_estimate);
  estimate["f_hat_I_N"] = vector(obs.wrench_estimate.head<3>());
  estimate["f_hat_W_N"] = vector(runtime::inertial_to_world(obs.wrench_estimate.head<3>()));
  estimate["tau_hat_eta_Nm"] = vector(obs.wrench_estimate.tail<3>());
  estimate["tau_hat_W_Nm"] =
      vector(runtime::moment_world(obs.wrench_estimate.tail<3>(), obs.measured_paper.eta_rad));
  d["estimate"] = estimate;
  py::dict reference;
  reference["p_W_m"] = vector(obs.reference.p_W_m);
  reference["v_W_mps"] = vector(obs.reference.v_W_mps);
  reference["a_W_mps2"] = vector(obs.reference.a_W_mps2);
  reference["yaw_W_rad"] = obs.reference.yaw_rad;
  reference["yaw_rate_W_radps"] = obs.reference.yaw_rate_radps;
  reference["yaw_accel_W_radps2"] = obs.reference.yaw_accel_radps2;
  reference["p_I_m"] = vector(runtime::world_to_inertial(obs.reference.p_W_m));
  reference["v_I_mps"] = vector(runtime::world_to_inertial(obs.reference.v_W_mps));
  reference["a_I_mps2"] = vector(runtime::world_to_inertial(obs.reference.a_W_mps2));
  reference["psi_rad"] = runtime::yaw_world_to_paper(obs.reference.yaw_rad);
  d["reference"] = reference;
  py::dict truth = state_dict(obs.truth, obs.truth_paper);
  truth["rotor_speeds_radps"] = vector(obs.rotor_speeds_radps);
  truth["joint_q"] = vector(obs.joint_q);
  d["truth"] = truth;
  return d;
}

}  // namespace aerowrench::python
