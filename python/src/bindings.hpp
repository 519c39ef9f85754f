#pragma once
// The parts of the aerowrench._aerowrench module, one function each (module.cpp calls them in
// this order: the exception classes first, as the others raise them).

#include <pybind11/pybind11.h>

namespace aerowrench::python {

void bind_errors(pybind11::module_& m);      // errors.cpp: ScenarioError and the translation
void bind_scenario(pybind11::module_& m);    // scenario_binding.cpp: Scenario, load_scenario
void bind_run(pybind11::module_& m);         // run_binding.cpp: run
void bind_batch(pybind11::module_& m);       // batch_binding.cpp: batch
void bind_simulation(pybind11::module_& m);  // simulation_binding.cpp: Simulation

}  // namespace aerowrench::python
