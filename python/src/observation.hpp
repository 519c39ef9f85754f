#pragma once
// A period's observation (runtime::PeriodObservation) → the `obs` dict of Simulation.step()
// (docs/python.md "Observation"): numpy float64 arrays, every name with its frame and unit.

#include <pybind11/pybind11.h>

#include "runtime/co_simulation.hpp"

namespace aerowrench::python {

// {"t_s", "period_index", "sensed", "estimate", "reference", "truth"}: "sensed" is what the
// sensors gave the controller, "estimate" the estimator's r_k from it, "truth" the simulator's
// state (not available to a controller on a real vehicle).
pybind11::dict observation_dict(const runtime::PeriodObservation& obs);

}  // namespace aerowrench::python
