#include "log_arrays.hpp"

#include <pybind11/numpy.h>

namespace py = pybind11;

namespace aerowrench::python {

py::dict log_arrays(const std::vector<runtime::LogRow>& rows, const runtime::LogLayout& layout) {
  const std::vector<std::string> names = runtime::log_column_names(layout);
  const auto n_rows = static_cast<py::ssize_t>(rows.size());
  std::vector<py::array_t<double>> columns;
  std::vector<double*> data;
  for (std::size_t c = 0; c < names.size(); ++c) {
    columns.emplace_back(n_rows);
    data.push_back(columns.back().mutable_data());
  }
  std::vector<double> values;
  for (py::ssize_t r = 0; r < n_rows; ++r) {
    values.clear();
    runtime::append_log_values(rows[static_cast<std::size_t>(r)], layout, values);
    for (std::size_t c = 0; c < names.size(); ++c) data[c][r] = values[c];
  }
  py::dict log;
  for (std::size_t c = 0; c < names.size(); ++c) log[py::str(names[c])] = columns[c];
  return log;
}

}  // namespace aerowrench::python
