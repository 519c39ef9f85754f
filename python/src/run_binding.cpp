// aerowrench.run(): one scenario, as `aerowrench run` flies it (experiment::run_scenario).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <chrono>
#include <optional>

#include "bindings.hpp"
#include "experiment/runner.hpp"
#include "json_to_python.hpp"
#include "log_arrays.hpp"

namespace py = pybind11;

namespace aerowrench::python {

void bind_run(py::module_& m) {
  m.def(
      "run",
      [](const experiment::Scenario& scenario, std::optional<bool> compensation,
         const std::optional<std::filesystem::path>& out_dir, int cpus) {
        experiment::RunOptions options;
        options.compensation = compensation;
        if (out_dir) options.out_dir = *out_dir;
        options.cpus = cpus;
        options.keep_rows = true;  // returned as arrays
        std::optional<experiment::ScenarioRun> run;
        experiment::RunOutcome outcome;
        {
          py::gil_scoped_release release;
          run.emplace(scenario, options);
          // The steps of experiment::run_scenario, whose caller gets no rows.
          const auto wall_start = std::chrono::steady_clock::now();
          const runtime::RunStatus status =
              run->co_simulation().run(run->duration_s(), run->reference(), run->sink());
          const double wall_time_s =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
          outcome = run->finish(status, wall_time_s);
        }
        runtime::CoSimulation& co_simulation = run->co_simulation();
        const runtime::LogLayout layout{
            co_simulation.rotor_count(), co_simulation.logged_joint_names(),
            co_simulation.logs_tool_position(), co_simulation.logs_physical_wrench()};
        return py::make_tuple(to_python(outcome.summary), log_arrays(run->rows(), layout));
      },
      py::arg("scenario"), py::arg("compensation") = py::none(), py::arg("out_dir") = py::none(),
      py::arg("cpus") = 0,
      "Flies the scenario with the passivity controller; returns (summary, log): summary.json as "
      "a dict and the log as {column: numpy array} (docs/log-format.md). compensation: None "
      "keeps the scenario's, False is the CLI's --no-compensation. out_dir: also write log.csv "
      "and summary.json there. cpus: the CPUs the run may count on (0: the process's).");
}

}  // namespace aerowrench::python
