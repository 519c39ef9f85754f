#include "command.hpp"

#include <pybind11/numpy.h>

#include <cmath>
#include <string>

namespace py = pybind11;

namespace aerowrench::python {
namespace {

using Kind = runtime::ExternalCommand::Kind;

std::string expected_values(int n, const char* what) {
  return "expected " + std::to_string(n) + " finite " + what;
}

// Exactly n finite numbers, from a sequence or array.
Eigen::VectorXd read_vector(const py::handle& value, int n, const std::string& name,
                            const char* what) {
  py::array_t<double, py::array::c_style | py::array::forcecast> array;
  try {
    array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  } catch (const py::error_already_set&) {
  }
  if (!array || array.ndim() != 1 || array.shape(0) != n) {
    const std::string got =
        array ? "shape " + py::str(py::object(array.attr("shape"))).cast<std::string>()
              : py::repr(value).cast<std::string>();
    throw py::value_error(name + ": " + expected_values(n, what) + ", got " + got);
  }
  Eigen::VectorXd v(array.shape(0));
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    v[i] = array.at(i);
    if (!std::isfinite(v[i])) {
      throw py::value_error(name + ": " + expected_values(int(v.size()), what) + ", entry " +
                            std::to_string(i) + " is " + std::to_string(v[i]));
    }
  }
  return v;
}

double read_number(const py::handle& value, const std::string& name, const char* what) {
  double x = std::nan("");
  try {
    x = py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>();
  } catch (const py::error_already_set&) {
    throw py::value_error(name + ": expected a finite number " + what + ", got " +
                          py::repr(value).cast<std::string>());
  }
  if (!std::isfinite(x)) {
    throw py::value_error(name + ": expected a finite number " + what + ", got " +
                          std::to_string(x));
  }
  return x;
}

runtime::ExternalCommand rotor_speeds(const py::handle& value, int rotor_count) {
  runtime::ExternalCommand c;
  c.kind = Kind::rotor_speeds;
  const Eigen::VectorXd w =
      read_vector(value, rotor_count, "rotor_speeds_radps", "rotor speeds >= 0 [rad/s]");
  for (Eigen::Index i = 0; i < w.size(); ++i) {
    if (w[i] < 0) {
      throw py::value_error("rotor_speeds_radps: expected " + std::to_string(rotor_count) +
                            " finite rotor speeds >= 0 [rad/s], entry " + std::to_string(i) +
                            " is " + std::to_string(w[i]));
    }
  }
  c.rotor_speeds_radps = w;
  return c;
}

runtime::ExternalCommand thrust_torque(const py::handle& thrust, const py::handle& torque) {
  runtime::ExternalCommand c;
  c.kind = Kind::thrust_torque;
  c.thrust_N = read_number(thrust, "thrust_N", "u [N]");
  c.torque_B_Nm = read_vector(torque, 3, "torque_B_Nm", "torques [N m] in the paper body frame");
  return c;
}

}  // namespace

StepCommand parse_step_command(const py::handle& command, int rotor_count, int servo_count) {
  StepCommand out;
  if (command.is_none()) return out;
  if (py::isinstance<py::dict>(command)) {
    const py::dict d = py::reinterpret_borrow<py::dict>(command);
    int kinds = 0;
    for (const auto& [key, value] : d) {
      const std::string k = py::str(key).cast<std::string>();
      if (k == "rotor_speeds_radps") {
        out.command = rotor_speeds(value, rotor_count);
        ++kinds;
      } else if (k == "thrust_N") {
        if (!d.contains("torque_B_Nm")) {
          throw py::value_error("command: \"thrust_N\" needs \"torque_B_Nm\" (3 values [N m])");
        }
        out.command = thrust_torque(value, d["torque_B_Nm"]);
        ++kinds;
      } else if (k == "torque_B_Nm") {
        if (!d.contains("thrust_N")) {
          throw py::value_error("command: \"torque_B_Nm\" needs \"thrust_N\" (u [N])");
        }
      } else if (k == "wrench_B") {
        runtime::ExternalCommand c;
        c.kind = Kind::wrench;
        c.wrench_B =
            read_vector(value, 6, "wrench_B", "values [f N; tau N m] in the paper body frame");
        out.command = c;
        ++kinds;
      } else if (k == "servo_targets") {
        out.servo_targets =
            read_vector(value, servo_count, "servo_targets", "servo targets [rad or m]");
      } else {
        throw py::value_error("command: unknown key \"" + k +
                              "\"; expected rotor_speeds_radps, thrust_N with torque_B_Nm, "
                              "wrench_B, servo_targets");
      }
    }
    if (kinds > 1) {
      throw py::value_error(
          "command: expected one of rotor_speeds_radps, thrust_N with torque_B_Nm, wrench_B");
    }
    return out;
  }
  if (py::isinstance<py::tuple>(command) && py::len(command) == 2) {
    const py::tuple t = py::reinterpret_borrow<py::tuple>(command);
    out.command = thrust_torque(t[0], t[1]);
    return out;
  }
  out.command = rotor_speeds(command, rotor_count);
  return out;
}

}  // namespace aerowrench::python
