// aerowrench.Simulation (simulation.hpp) and what a controller needs to know of the vehicle.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "simulation.hpp"

namespace py = pybind11;

namespace aerowrench::python {

void bind_simulation(py::module_& m) {
  py::class_<Simulation>(m, "Simulation",
                         "A scenario flown one control period at a time (docs/python.md).")
      .def(py::init<const experiment::Scenario&, std::optional<unsigned long long>,
                    std::optional<bool>, std::optional<double>, std::string>(),
           py::arg("scenario"), py::arg("seed") = py::none(), py::arg("compensation") = py::none(),
           py::arg("duration_s") = py::none(), py::arg("out_dir") = "")
      .def("reset", &Simulation::reset, "Starts a fresh run; returns the observation at t = 0")
      .def("step", &Simulation::step, py::arg("command") = py::none(),
           "One control period: returns (obs, info). command: None (the passivity controller), "
           "rotor speeds [rad/s], (u [N], tau_B [N m]) or a dict (docs/python.md)")
      .def("summary", &Simulation::summary, "Ends the run; summary.json as a dict")
      .def("log", &Simulation::log, "The log rows so far as {column: numpy array}")
      .def_property_readonly("done", &Simulation::done)
      .def_property_readonly("scenario", &Simulation::scenario)
      .def_property_readonly("rotor_count", &Simulation::rotor_count)
      .def_property_readonly("servo_joints", &Simulation::servo_joints)
      .def_property_readonly(
          "period_s", [](const Simulation& s) { return s.scenario().sim.controller.period_s; })
      .def_property_readonly(
          "delay_periods",
          [](const Simulation& s) { return s.scenario().sim.controller.delay_periods; })
      .def_property_readonly(
          "nominal_mass_kg",
          [](const Simulation& s) { return s.controller_config().nominal.mass_kg; },
          "The mass the controller knows [kg]")
      .def_property_readonly(
          "gravity_mps2",
          [](const Simulation& s) { return s.controller_config().nominal.gravity_mps2; })
      .def_property_readonly(
          "nominal_inertia_B_kgm2",
          [](const Simulation& s) {
            return Eigen::Matrix3d(s.controller_config().nominal.inertia_body_kgm2);
          },
          "The inertia the controller knows, paper body frame [kg m^2]")
      .def_property_readonly(
          "rotor_speed_limits_radps",
          [](const Simulation& s) {
            const auto& rotors = s.controller_config().rotors;
            Eigen::MatrixXd limits(static_cast<Eigen::Index>(rotors.size()), 2);
            for (std::size_t i = 0; i < rotors.size(); ++i) {
              limits(Eigen::Index(i), 0) = rotors[i].min_speed_radps;
              limits(Eigen::Index(i), 1) = rotors[i].max_speed_radps;
            }
            return limits;
          },
          "Per rotor [min, max] as the controller knows them [rad/s]");
}

}  // namespace aerowrench::python
