// aerowrench._aerowrench: the compiled half of the `aerowrench` package (docs/python.md).
#include "bindings.hpp"

PYBIND11_MODULE(_aerowrench, m) {
  m.doc() = "aerowrench co-simulation: scenarios, runs, batches and step-by-step control";
  aerowrench::python::bind_errors(m);
  aerowrench::python::bind_scenario(m);
  aerowrench::python::bind_run(m);
  aerowrench::python::bind_batch(m);
  aerowrench::python::bind_simulation(m);
}
