// aerowrench.Scenario (a loaded scenario, experiment/scenario.hpp) and load_scenario().
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "experiment/scenario.hpp"
#include "overrides.hpp"

namespace py = pybind11;

namespace aerowrench::python {

void bind_scenario(py::module_& m) {
  using experiment::Scenario;
  py::class_<Scenario>(m, "Scenario",
                       "A scenario read from YAML (docs/scenario.md); load_scenario() makes one.")
      .def_property_readonly("name", [](const Scenario& s) { return s.name; })
      .def_property_readonly("description", [](const Scenario& s) { return s.description; })
      .def_property_readonly("file", [](const Scenario& s) { return s.file.string(); })
      .def_property_readonly(
          "sha256", [](const Scenario& s) { return s.sha256; },
          "SHA-256 of the scenario text and its overrides")
      .def_readwrite("seed", &Scenario::seed,
                     "The run's seed (every random stream derives from it)")
      .def_property(
          "duration_s",
          [](const Scenario& s) {
            return s.duration_s > 0 ? s.duration_s : s.trajectory.duration_s();
          },
          [](Scenario& s, double duration_s) {
            if (!(duration_s > 0)) throw py::value_error("duration_s: expected > 0 [s]");
            s.duration_s = duration_s;
          },
          "The run's length [s] (the trajectory's unless the scenario sets one)")
      .def_property_readonly(
          "period_s", [](const Scenario& s) { return s.sim.controller.period_s; },
          "The control period T [s]")
      .def_property_readonly(
          "physics_dt_s", [](const Scenario& s) { return s.sim.physics_dt_s; },
          "The physics step [s]")
      .def_property_readonly(
          "delay_periods", [](const Scenario& s) { return s.sim.controller.delay_periods; },
          "The compute delay d [control periods]")
      .def_property(
          "compensation",
          [](const Scenario& s) { return s.sim.controller.controller.compensate_estimated_wrench; },
          [](Scenario& s, bool on) {
            s.sim.controller.controller.compensate_estimated_wrench = on;
          },
          "Whether the passivity controller compensates the estimated wrench")
      .def("__copy__", [](const Scenario& s) { return Scenario(s); })
      .def("__repr__", [](const Scenario& s) {
        return "<aerowrench.Scenario " + s.name + " from " + s.file.string() + ">";
      });

  m.def(
      "load_scenario",
      [](const std::filesystem::path& path, const py::object& overrides) {
        const std::vector<std::string> sets = overrides_from_dict(overrides);
        py::gil_scoped_release release;
        return experiment::load_scenario(path, sets);
      },
      py::arg("path"), py::arg("overrides") = py::none(),
      "Reads a scenario YAML. overrides: {\"key.path\": value} as the CLI's --set key.path=value "
      "(docs/scenario.md). Raises ScenarioError (a ValueError) with the CLI's file:line:key "
      "message.");
}

}  // namespace aerowrench::python
