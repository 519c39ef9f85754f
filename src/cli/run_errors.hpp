#pragma once
// Runs a subcommand's body and maps the errors of bad input to a message on stderr and exit
// code 2 (commands.hpp); any other exception is reported and gives exit code 1.

#include <exception>
#include <iostream>

#include "check/parameter_check.hpp"
#include "cli/commands.hpp"
#include "experiment/yaml_reader.hpp"
#include "sim/model/model_error.hpp"
#include "sim/model/vehicle_config.hpp"

namespace aerowrench::cli {

template <class Body>
int guarded(Body body) {
  try {
    return body();
  } catch (const experiment::ScenarioError& e) {
    std::cerr << "error: " << e.what() << "\n";
  } catch (const sim::ModelError& e) {
    std::cerr << "error: " << e.what() << "\n";
  } catch (const sim::VehicleConfigError& e) {
    std::cerr << "error: " << e.what() << "\n";
  } catch (const std::invalid_argument& e) {  // check::ParameterError and validate() messages
    std::cerr << "error: " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "aerowrench: " << e.what() << "\n";
    return kExitRunFailed;
  }
  return kExitBadInput;
}

}  // namespace aerowrench::cli
