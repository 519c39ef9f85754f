// Loads a scenario of the installed share/aerowrench, flies half a second of it and prints the
// run's status: consumer [SCENARIO.yaml] (default: the paper's case study A).
#include <exception>
#include <filesystem>
#include <iostream>

#include "aerowrench/version.hpp"
#include "experiment/runner.hpp"
#include "experiment/scenario.hpp"

int main(int argc, char** argv) {
  namespace experiment = aerowrench::experiment;
  const std::filesystem::path file = argc > 1 ? std::filesystem::path(argv[1])
                                              : std::filesystem::path(CONSUMER_DATA_DIR) /
                                                    "experiments" / "paper" / "case_a_circle.yaml";
  try {
    const experiment::Scenario scenario = experiment::load_scenario(file, {"duration_s=0.5"});
    const experiment::RunOutcome outcome = experiment::run_scenario(scenario, {});
    std::cout << "aerowrench " << aerowrench::kVersion << " " << scenario.name << ": status "
              << outcome.status.status << ", sim_time_s " << outcome.status.sim_time_s << "\n";
    return outcome.status.status == "ok" ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "consumer: " << e.what() << "\n";
    return 2;
  }
}
