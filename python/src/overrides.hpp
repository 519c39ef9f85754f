#pragma once
// A Python dict of scenario keys and values → the CLI's --set overrides "key.path=value".

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace aerowrench::python {

// Each value becomes YAML text: bool true/false, int and float as Python's repr (full
// precision), str as it is (YAML, as after --set key=), lists and tuples as a flow sequence of
// the same. Raises ValueError (a TypeError for a non-dict) for other values.
std::vector<std::string> overrides_from_dict(const pybind11::object& overrides);

}  // namespace aerowrench::python
