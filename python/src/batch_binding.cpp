// aerowrench.batch(): a sweep over the batch machinery (experiment/batch.hpp, docs/batch.md):
// each run in a forked child with its timeout, DIR/results.csv, --resume.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <cstdlib>
#include <optional>

#include "bindings.hpp"
#include "experiment/batch.hpp"
#include "experiment/results_table.hpp"
#include "overrides.hpp"
#include "runtime/lockstep_worker.hpp"

namespace py = pybind11;

namespace aerowrench::python {
namespace {

// A results.csv column as a float64 array when every field reads as a number ("" as NaN),
// else as a list of str.
py::object results_column(const experiment::ResultsTable& table, std::size_t c) {
  py::array_t<double> numbers(static_cast<py::ssize_t>(table.rows.size()));
  double* out = numbers.mutable_data();
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const std::string& field = table.rows[r][c];
    if (field.empty()) {
      out[r] = std::nan("");
      continue;
    }
    char* end = nullptr;
    out[r] = std::strtod(field.c_str(), &end);
    if (end != field.c_str() + field.size()) {
      py::list texts;
      for (const auto& row : table.rows) texts.append(py::str(row[c]));
      return texts;
    }
  }
  return numbers;
}

}  // namespace

void bind_batch(py::module_& m) {
  m.def(
      "batch",
      [](const std::filesystem::path& sweep_path, const std::filesystem::path& out_dir,
         std::size_t jobs, const py::object& overrides, bool resume,
         std::optional<double> timeout_s) {
        const std::vector<std::string> sets = overrides_from_dict(overrides);
        experiment::BatchResult result;
        experiment::ResultsTable table;
        {
          py::gil_scoped_release release;
          const experiment::Sweep sweep = experiment::load_sweep(sweep_path, sets);
          experiment::BatchOptions options;
          options.out_dir = out_dir;
          options.jobs =
              jobs > 0 ? jobs : static_cast<std::size_t>(runtime::cpus_of_this_process());
          options.resume = resume;
          options.timeout_s = timeout_s;
          result = experiment::run_batch(sweep, options);
          table = experiment::read_results(out_dir / "results.csv");
        }
        py::dict results;
        for (std::size_t c = 0; c < table.header.size(); ++c) {
          results[py::str(table.header[c])] = results_column(table, c);
        }
        py::dict d;
        d["total"] = result.total;
        d["ran"] = result.ran;
        d["skipped"] = result.skipped;
        d["recovered"] = result.recovered;
        d["failed"] = result.failed;
        d["stopped"] = result.stopped;
        d["results"] = results;
        return d;
      },
      py::arg("sweep"), py::arg("out_dir"), py::arg("jobs") = 0, py::arg("overrides") = py::none(),
      py::arg("resume") = false, py::arg("timeout_s") = py::none(),
      "Runs a sweep YAML (docs/batch.md) as `aerowrench batch` does, each run in a forked child, "
      "into out_dir (results.csv, runs/<id>/). jobs: children at once (0: one per CPU). "
      "overrides: {\"key.path\": value} for every run. Returns the counts and results.csv as "
      "{column: numpy array (numbers) or list (text)}.");
}

}  // namespace aerowrench::python
