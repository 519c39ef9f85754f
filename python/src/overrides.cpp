#include "overrides.hpp"

namespace py = pybind11;

namespace aerowrench::python {
namespace {

std::string yaml_text(const py::handle& value, const std::string& key) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)) {
    return py::repr(value).cast<std::string>();
  }
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    std::string text = "[";
    for (const py::handle item : value) {
      text += (text.size() > 1 ? ", " : "") + yaml_text(item, key);
    }
    return text + "]";
  }
  // numpy scalars and the like: their float value.
  if (py::hasattr(value, "__float__"))
    return py::repr(py::float_(py::reinterpret_borrow<py::object>(value))).cast<std::string>();
  throw py::value_error("overrides[" + key + "]: expected a bool, number, str or list, got " +
                        py::repr(value).cast<std::string>());
}

}  // namespace

std::vector<std::string> overrides_from_dict(const py::object& overrides) {
  std::vector<std::string> out;
  if (overrides.is_none()) return out;
  if (!py::isinstance<py::dict>(overrides)) {
    throw py::type_error("overrides: expected a dict {\"key.path\": value}");
  }
  for (const auto& [key, value] : overrides.cast<py::dict>()) {
    const std::string name = py::str(key).cast<std::string>();
    out.push_back(name + "=" + yaml_text(value, name));
  }
  return out;
}

}  // namespace aerowrench::python
