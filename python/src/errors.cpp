// The project's bad-input exceptions (the CLI's exit code 2, src/cli/run_errors.hpp) become
// aerowrench.ScenarioError, a ValueError, with the same file:line:key message (as there,
// std::invalid_argument counts as bad input); the rest get pybind11's defaults (RuntimeError).
// A bad command is a plain ValueError (command.cpp).
#include <pybind11/pybind11.h>

#include <exception>
#include <stdexcept>

#include "bindings.hpp"
#include "experiment/yaml_reader.hpp"
#include "sim/model/model_error.hpp"
#include "sim/model/vehicle_config.hpp"

namespace py = pybind11;

namespace aerowrench::python {

void bind_errors(py::module_& m) {
  static py::exception<experiment::ScenarioError> scenario_error(m, "ScenarioError",
                                                                 PyExc_ValueError);
  scenario_error.doc() =
      "Bad input: a scenario, sweep, URDF or vehicle file the CLI would refuse with exit code 2; "
      "the message names the file, line and key as the CLI's does.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const experiment::ScenarioError& e) {
      scenario_error(e.what());
    } catch (const sim::ModelError& e) {
      scenario_error(e.what());
    } catch (const sim::VehicleConfigError& e) {
      scenario_error(e.what());
    } catch (const std::invalid_argument& e) {  // check::ParameterError, validate() messages
      scenario_error(e.what());
    }
  });
}

}  // namespace aerowrench::python
