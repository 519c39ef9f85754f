#pragma once
// A run's log rows → {column name: 1-D float64 numpy array}, the columns of log.csv
// (runtime/log_columns.hpp, docs/log-format.md) in order, one entry per row.

#include <pybind11/pybind11.h>

#include <vector>

#include "runtime/log_columns.hpp"
#include "runtime/log_row.hpp"

namespace aerowrench::python {

pybind11::dict log_arrays(const std::vector<runtime::LogRow>& rows,
                          const runtime::LogLayout& layout);

}  // namespace aerowrench::python
