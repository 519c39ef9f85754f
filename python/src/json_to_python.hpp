#pragma once
// nlohmann::json → the same structure in Python (dict, list, str, int, float, bool, None).

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace aerowrench::python {

pybind11::object to_python(const nlohmann::json& value);

}  // namespace aerowrench::python
