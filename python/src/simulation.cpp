#include "simulation.hpp"

#include <stdexcept>

#include "command.hpp"
#include "json_to_python.hpp"
#include "log_arrays.hpp"
#include "observation.hpp"

namespace py = pybind11;

namespace aerowrench::python {

Simulation::Simulation(const experiment::Scenario& scenario, std::optional<unsigned long long> seed,
                       std::optional<bool> compensation, std::optional<double> duration_s,
                       std::string out_dir)
    : scenario_(scenario) {
  if (seed) scenario_.seed = *seed;
  if (duration_s) {
    if (!(*duration_s > 0)) throw py::value_error("duration_s: expected > 0 [s]");
    scenario_.duration_s = *duration_s;
  }
  options_.compensation = compensation;
  options_.out_dir = out_dir;
  options_.keep_rows = true;  // log_arrays() of the rows
  py::gil_scoped_release release;
  run_ = std::make_unique<experiment::ScenarioRun>(scenario_, options_);
}

runtime::CoSimulation& Simulation::co_simulation() const { return run_->co_simulation(); }

int Simulation::rotor_count() const { return co_simulation().rotor_count(); }

std::vector<std::string> Simulation::servo_joints() const {
  return co_simulation().logged_joint_names();
}

const runtime::ControllerStackConfig& Simulation::controller_config() const {
  return co_simulation().controller_config();
}

py::dict Simulation::reset() {
  {
    py::gil_scoped_release release;
    outcome_.reset();
    observation_ = nullptr;
    if (started_run_) {
      run_.reset();
      run_ = std::make_unique<experiment::ScenarioRun>(scenario_, options_);
    }
    started_run_ = true;
    started_ = std::chrono::steady_clock::now();
    runtime::CoSimulation& cs = run_->co_simulation();
    cs.start(run_->duration_s(), run_->reference(), run_->sink());
    observation_ = cs.begin_period();
    if (!observation_) finish();
  }
  if (!observation_) throw std::runtime_error("Simulation.reset: the run ended at t = 0");
  py::dict obs = observation_dict(*observation_);
  last_observation_ = obs;
  return obs;
}

void Simulation::finish() {
  runtime::CoSimulation& cs = run_->co_simulation();
  const runtime::RunStatus status = cs.finish();
  const double wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  outcome_ = run_->finish(status, wall_time_s);
}

py::tuple Simulation::step(const py::handle& command) {
  if (!started_run_) throw std::logic_error("Simulation.step: call reset() first");
  if (outcome_) throw std::logic_error("Simulation.step: the run is over; reset() starts another");
  runtime::CoSimulation& cs = run_->co_simulation();
  const StepCommand parsed =
      parse_step_command(command, cs.rotor_count(), static_cast<int>(servo_joints().size()));
  {
    py::gil_scoped_release release;
    cs.end_period(parsed.command, parsed.servo_targets);
    observation_ = cs.begin_period();
    if (!observation_) finish();
  }
  py::dict info;
  info["done"] = outcome_.has_value();
  if (outcome_) {
    info["t_s"] = outcome_->status.sim_time_s;
    info["status"] = outcome_->status.status;
    info["reason"] = outcome_->status.reason;
    info["summary"] = to_python(outcome_->summary);
    return py::make_tuple(last_observation_, info);
  }
  py::dict obs = observation_dict(*observation_);
  last_observation_ = obs;
  info["t_s"] = observation_->t_s;
  info["status"] = "ok";
  info["reason"] = "";
  return py::make_tuple(obs, info);
}

py::object Simulation::summary() {
  if (!started_run_) throw std::logic_error("Simulation.summary: call reset() first");
  if (!outcome_) {
    py::gil_scoped_release release;
    finish();
  }
  return to_python(outcome_->summary);
}

py::dict Simulation::log() const {
  const runtime::CoSimulation& cs = co_simulation();
  return log_arrays(run_->rows(),
                    runtime::LogLayout{cs.rotor_count(), cs.logged_joint_names(),
                                       cs.logs_tool_position(), cs.logs_physical_wrench()});
}

}  // namespace aerowrench::python
