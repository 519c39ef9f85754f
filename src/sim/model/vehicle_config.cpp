#include "sim/model/vehicle_config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <system_error>

#include "sim/model/input_file.hpp"
#include "sim/model/yaml_keys.hpp"

namespace aerowrench::sim {
namespace {

const std::vector<std::string> kTopKeys = {"model", "rotor_defaults", "rotors", "servos", "arms"};
const std::vector<std::string> kRotorKeys = {"link",
                                             "spin",
                                             "hub",
                                             "thrust_coeff_Ns2",
                                             "thrust_coeff_N_per_rpm2",
                                             "thrust_curve",
                                             "drag_coeff_Nms2",
                                             "drag_coeff_Nm_per_rpm2",
                                             "torque_curve",
                                             "min_speed_radps",
                                             "min_speed_rpm",
                                             "max_speed_radps",
                                             "max_speed_rpm",
                                             "time_constant_up_s",
                                             "time_constant_down_s"};
// Keys that give the same quantity in other units: at most one of each group per mapping.
const std::vector<std::vector<std::string>> kRotorAlternatives = {
    {"thrust_coeff_Ns2", "thrust_coeff_N_per_rpm2", "thrust_curve"},
    {"drag_coeff_Nms2", "drag_coeff_Nm_per_rpm2", "torque_curve"},
    {"min_speed_radps", "min_speed_rpm"},
    {"max_speed_radps", "max_speed_rpm"}};
const std::vector<std::string> kServoKeys = {"joint", "kp", "kd", "effort_limit", "velocity_limit"};
const std::vector<std::string> kArmKeys = {"name",         "joints", "tool_link",
                                           "tool_point_m", "home",   "gripper"};
const std::vector<std::string> kGripperKeys = {"finger_joints", "finger_links", "palm_link",
                                               "open_m", "max_force_N"};

constexpr double kRadpsPerRpm = 2.0 * 3.14159265358979323846 / 60.0;
// A rotor curve is fitted by k·w² (least squares); a worse fit than this is refused.
constexpr double kMaxCurveFitError = 0.1;  // rms residual / largest value [-]

SourceLocation location_of(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return {};
  return {mark.line + 1, mark.column + 1};
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

class Reader {
 public:
  explicit Reader(std::filesystem::path source) : source_(std::move(source)) {}

  [[noreturn]] void fail(SourceLocation at, const std::string& message) const {
    std::ostringstream out;
    out << source_.string();
    if (at.line > 0) out << ":" << at.line << ":" << at.column;
    out << ": " << message;
    throw VehicleConfigError(out.str());
  }

  // The value of a scalar node as written, for messages.
  static std::string text(const YAML::Node& node) {
    if (node.IsScalar()) return "'" + node.Scalar() + "'";
    if (node.IsMap()) return "a mapping";
    if (node.IsSequence()) return "a sequence";
    return "null";
  }

  void require_map(const YAML::Node& node, const std::string& key) const {
    if (!node.IsMap()) fail(location_of(node), key + " = " + text(node) + ": expected a mapping");
  }

  void check_keys(const YAML::Node& map, const std::vector<std::string>& allowed,
                  const std::string& where) const {
    for (const auto& item : map) {
      const std::string key = item.first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        fail(location_of(item.first), where + (where.empty() ? "" : ".") + key +
                                          ": unknown key: expected one of " + join(allowed));
      }
    }
  }

  double number(const YAML::Node& node, const std::string& key) const {
    double value = 0.0;
    bool ok = node.IsScalar();
    if (ok) {
      try {
        value = node.as<double>();
      } catch (const YAML::BadConversion&) {
        ok = false;
      }
    }
    if (!ok || !std::isfinite(value)) {
      fail(location_of(node), key + " = " + text(node) + ": expected a finite number");
    }
    return value;
  }

  std::vector<double> numbers(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence() || node.size() == 0) {
      fail(location_of(node), key + " = " + text(node) + ": expected a sequence of numbers");
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < node.size(); ++i) {
      out.push_back(number(node[i], key + "[" + std::to_string(i) + "]"));
    }
    return out;
  }

  Eigen::Vector3d vector3(const YAML::Node& node, const std::string& key) const {
    const std::vector<double> v = numbers(node, key);
    if (v.size() != 3) {
      fail(location_of(node), key + ": " + std::to_string(v.size()) + " numbers: expected 3");
    }
    return {v[0], v[1], v[2]};
  }

  std::vector<std::string> names(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence() || node.size() == 0) {
      fail(location_of(node), key + " = " + text(node) + ": expected a sequence of names");
    }
    std::vector<std::string> out;
    for (std::size_t i = 0; i < node.size(); ++i) {
      out.push_back(name(node[i], key + "[" + std::to_string(i) + "]"));
    }
    return out;
  }

  std::string name(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar() || node.Scalar().empty()) {
      fail(location_of(node), key + " = " + text(node) + ": expected a non-empty name");
    }
    return node.Scalar();
  }

  RotorHub hub(const YAML::Node& node, const std::string& key) const {
    if (node.IsScalar() && node.Scalar() == "link_origin") return RotorHub::link_origin;
    if (node.IsScalar() && node.Scalar() == "inertial_origin") return RotorHub::inertial_origin;
    fail(location_of(node), key + " = " + text(node) +
                                ": expected 'link_origin' (the rotor link's frame origin) or "
                                "'inertial_origin' (its <inertial> origin)");
  }

  SpinDirection spin(const YAML::Node& node, const std::string& key) const {
    if (node.IsScalar() && node.Scalar() == "ccw") return SpinDirection::counter_clockwise;
    if (node.IsScalar() && node.Scalar() == "cw") return SpinDirection::clockwise;
    fail(location_of(node),
         key + " = " + text(node) + ": expected 'ccw' or 'cw' (seen from above, +z of the link)");
  }

  // Runs a validate() whose message reads "<prefix>.<field> = ...", and on failure reports it at
  // the location of that field (or of the entry when the field came from defaults).
  void validated(const std::function<void()>& validate, const std::string& prefix,
                 const std::map<std::string, SourceLocation>& fields, SourceLocation entry) const {
    try {
      validate();
    } catch (const std::invalid_argument& e) {
      const std::string message = e.what();
      SourceLocation at = entry;
      const std::string head = prefix + ".";
      if (message.rfind(head, 0) == 0) {
        const std::string field = message.substr(head.size(), message.find(' ') - head.size());
        if (auto it = fields.find(field); it != fields.end()) at = it->second;
      }
      fail(at, message);
    }
  }

  const std::filesystem::path& source() const { return source_; }

 private:
  std::filesystem::path source_;
};

// k of the least-squares fit value ≈ k·w² through the points of a curve mapping
//   {speed_radps: [...] | speed_rpm: [...], <value_key>: [...]}.
double fit_quadratic_curve(const Reader& r, const YAML::Node& curve, const std::string& where,
                           const std::string& value_key) {
  r.require_map(curve, where);
  r.check_keys(curve, {"speed_radps", "speed_rpm", value_key}, where);
  if (curve["speed_radps"] && curve["speed_rpm"]) {
    r.fail(location_of(curve["speed_rpm"]),
           where + ": speed_radps and speed_rpm both given: expected one of them");
  }
  const char* speed_key = curve["speed_rpm"] ? "speed_rpm" : "speed_radps";
  if (!curve[speed_key]) r.fail(location_of(curve), where + ": expected speed_radps or speed_rpm");
  if (!curve[value_key]) r.fail(location_of(curve), where + "." + value_key + ": missing");
  std::vector<double> w = r.numbers(curve[speed_key], where + "." + speed_key);
  const std::vector<double> y = r.numbers(curve[value_key], where + "." + value_key);
  if (w.size() != y.size() || w.size() < 2) {
    r.fail(location_of(curve), where + ": " + std::to_string(w.size()) + " speeds and " +
                                   std::to_string(y.size()) +
                                   " values: expected the same number, >= 2");
  }
  double sum_w4 = 0.0, sum_yw2 = 0.0, y_max = 0.0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (w[i] < 0.0 || y[i] < 0.0) {
      r.fail(location_of(curve), where + ": point " + std::to_string(i) + " (" +
                                     std::to_string(w[i]) + ", " + std::to_string(y[i]) +
                                     "): expected speeds and values >= 0");
    }
    if (std::string(speed_key) == "speed_rpm") w[i] *= kRadpsPerRpm;
    sum_w4 += w[i] * w[i] * w[i] * w[i];
    sum_yw2 += y[i] * w[i] * w[i];
    y_max = std::max(y_max, y[i]);
  }
  if (!(sum_w4 > 0.0) || !(y_max > 0.0)) {
    r.fail(location_of(curve), where + ": every speed or every value is 0: nothing to fit");
  }
  const double k = sum_yw2 / sum_w4;
  double sum_squared_residual = 0.0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const double residual = y[i] - k * w[i] * w[i];
    sum_squared_residual += residual * residual;
  }
  const double rms = std::sqrt(sum_squared_residual / static_cast<double>(w.size()));
  if (rms > kMaxCurveFitError * y_max) {
    std::ostringstream out;
    out << where << ": not quadratic in the speed: the best fit " << value_key << " = " << k
        << "·w² (w in rad/s) leaves an rms residual of " << rms << " (" << 100.0 * rms / y_max
        << " % of the largest value): expected <= " << 100.0 * kMaxCurveFitError << " %";
    r.fail(location_of(curve), out.str());
  }
  return k;
}

// Applies the keys of `map` (rotor defaults or one rotor entry) to `rotor`. Keys of one
// kRotorAlternatives group are converted to the SI field they stand for.
void read_rotor_keys(const Reader& r, const YAML::Node& map, const std::string& where,
                     RotorParams& rotor, std::map<std::string, SourceLocation>& fields) {
  for (const auto& group : kRotorAlternatives) {
    const std::string* first = nullptr;
    for (const std::string& key : group) {
      if (!map[key]) continue;
      if (first) {
        r.fail(location_of(map[key]), where + "." + key + " and " + where + "." + *first +
                                          " give the same quantity: expected one of them");
      }
      first = &key;
    }
  }
  for (const auto& item : map) {
    const std::string key = item.first.Scalar();
    const std::string field = where + "." + key;
    const YAML::Node& value = item.second;
    const SourceLocation at = location_of(value);
    if (key == "link") {
      rotor.link = r.name(value, field);
    } else if (key == "spin") {
      rotor.spin = r.spin(value, field);
    } else if (key == "hub") {
      rotor.hub = r.hub(value, field);
    } else if (key == "thrust_coeff_Ns2") {
      rotor.thrust_coeff_Ns2 = r.number(value, field);
    } else if (key == "thrust_coeff_N_per_rpm2") {
      rotor.thrust_coeff_Ns2 = r.number(value, field) / (kRadpsPerRpm * kRadpsPerRpm);
    } else if (key == "thrust_curve") {
      rotor.thrust_coeff_Ns2 = fit_quadratic_curve(r, value, field, "thrust_N");
    } else if (key == "drag_coeff_Nms2") {
      rotor.drag_coeff_Nms2 = r.number(value, field);
    } else if (key == "drag_coeff_Nm_per_rpm2") {
      rotor.drag_coeff_Nms2 = r.number(value, field) / (kRadpsPerRpm * kRadpsPerRpm);
    } else if (key == "torque_curve") {
      rotor.drag_coeff_Nms2 = fit_quadratic_curve(r, value, field, "torque_Nm");
    } else if (key == "min_speed_radps") {
      rotor.min_speed_radps = r.number(value, field);
    } else if (key == "min_speed_rpm") {
      rotor.min_speed_radps = r.number(value, field) * kRadpsPerRpm;
    } else if (key == "max_speed_radps") {
      rotor.max_speed_radps = r.number(value, field);
    } else if (key == "max_speed_rpm") {
      rotor.max_speed_radps = r.number(value, field) * kRadpsPerRpm;
    } else if (key == "time_constant_up_s") {
      rotor.time_constant_up_s = r.number(value, field);
    } else if (key == "time_constant_down_s") {
      rotor.time_constant_down_s = r.number(value, field);
    }
    // validate() names the SI field; its message is located at whichever key gave it.
    for (const auto& group : kRotorAlternatives) {
      if (std::find(group.begin(), group.end(), key) != group.end()) fields[group.front()] = at;
    }
    fields[key] = at;
  }
}

void read_rotors(const Reader& r, const YAML::Node& root, VehicleConfig& config) {
  RotorParams defaults;
  std::map<std::string, SourceLocation> default_fields;
  if (const YAML::Node d = root["rotor_defaults"]) {
    r.require_map(d, "rotor_defaults");
    r.check_keys(d, kRotorKeys, "rotor_defaults");
    if (d["link"]) {
      r.fail(location_of(d["link"]),
             "rotor_defaults.link: a default link makes no sense: give "
             "each rotor its own link");
    }
    read_rotor_keys(r, d, "rotor_defaults", defaults, default_fields);
  }
  const YAML::Node rotors = root["rotors"];
  if (!rotors) r.fail({}, "rotors: missing: expected a sequence of rotors (rotor 1 first)");
  if (!rotors.IsSequence() || rotors.size() == 0) {
    r.fail(location_of(rotors),
           "rotors = " + Reader::text(rotors) + ": expected a non-empty sequence of rotors");
  }
  for (std::size_t i = 0; i < rotors.size(); ++i) {
    const YAML::Node entry = rotors[i];
    const std::string where = "rotors[" + std::to_string(i) + "]";
    r.require_map(entry, where);
    r.check_keys(entry, kRotorKeys, where);
    for (const char* required : {"link", "spin"}) {
      if (!entry[required]) {
        r.fail(location_of(entry), where + "." + required + ": missing");
      }
    }
    RotorParams rotor = defaults;
    std::map<std::string, SourceLocation> fields = default_fields;
    read_rotor_keys(r, entry, where, rotor, fields);
    r.validated([&] { rotor.validate(where); }, where, fields, location_of(entry));
    config.rotors.push_back(rotor);
    config.rotor_locations.push_back(location_of(entry));
  }
}

void read_servos(const Reader& r, const YAML::Node& root, VehicleConfig& config) {
  const YAML::Node servos = root["servos"];
  if (!servos || servos.IsNull()) return;
  if (!servos.IsSequence()) {
    r.fail(location_of(servos), "servos = " + Reader::text(servos) + ": expected a sequence");
  }
  for (std::size_t i = 0; i < servos.size(); ++i) {
    const YAML::Node entry = servos[i];
    const std::string where = "servos[" + std::to_string(i) + "]";
    r.require_map(entry, where);
    r.check_keys(entry, kServoKeys, where);
    for (const auto& key : kServoKeys) {
      if (!entry[key]) r.fail(location_of(entry), where + "." + key + ": missing");
    }
    ServoParams servo;
    servo.joint = r.name(entry["joint"], where + ".joint");
    servo.kp = r.number(entry["kp"], where + ".kp");
    servo.kd = r.number(entry["kd"], where + ".kd");
    servo.effort_limit = r.number(entry["effort_limit"], where + ".effort_limit");
    servo.velocity_limit = r.number(entry["velocity_limit"], where + ".velocity_limit");
    std::map<std::string, SourceLocation> fields;
    for (const auto& key : kServoKeys) fields[key] = location_of(entry[key]);
    r.validated([&] { servo.validate(where); }, where, fields, location_of(entry));
    config.servos.push_back(servo);
    config.servo_locations.push_back(location_of(entry));
  }
}

GripperConfig read_gripper(const Reader& r, const YAML::Node& node, const std::string& where) {
  r.require_map(node, where);
  r.check_keys(node, kGripperKeys, where);
  GripperConfig g;
  if (!node["finger_joints"]) r.fail(location_of(node), where + ".finger_joints: missing");
  g.finger_joints = r.names(node["finger_joints"], where + ".finger_joints");
  if (g.finger_joints.size() != 2) {
    r.fail(location_of(node["finger_joints"]),
           where + ".finger_joints: " + std::to_string(g.finger_joints.size()) +
               " joints: expected two (prismatic, positive opening)");
  }
  if (node["finger_links"]) {
    g.finger_links = r.names(node["finger_links"], where + ".finger_links");
    if (g.finger_links.size() != 2) {
      r.fail(location_of(node["finger_links"]),
             where + ".finger_links: " + std::to_string(g.finger_links.size()) +
                 " links: expected two, one per finger joint");
    }
  }
  if (node["palm_link"]) g.palm_link = r.name(node["palm_link"], where + ".palm_link");
  if (node["open_m"]) g.open_m = r.number(node["open_m"], where + ".open_m");
  if (node["max_force_N"]) {
    g.max_force_N = r.number(node["max_force_N"], where + ".max_force_N");
    if (!(g.max_force_N > 0.0)) {
      r.fail(location_of(node["max_force_N"]),
             where + ".max_force_N = " + std::to_string(g.max_force_N) + ": expected a value > 0");
    }
  }
  return g;
}

void read_arms(const Reader& r, const YAML::Node& root, VehicleConfig& config) {
  const YAML::Node arms = root["arms"];
  if (!arms || arms.IsNull()) return;
  if (!arms.IsSequence()) {
    r.fail(location_of(arms), "arms = " + Reader::text(arms) + ": expected a sequence of arms");
  }
  for (std::size_t i = 0; i < arms.size(); ++i) {
    const YAML::Node entry = arms[i];
    const std::string where = "arms[" + std::to_string(i) + "]";
    r.require_map(entry, where);
    r.check_keys(entry, kArmKeys, where);
    ArmConfig arm;
    arm.location = location_of(entry);
    arm.name = entry["name"] ? r.name(entry["name"], where + ".name") : "arm_" + std::to_string(i);
    for (const char* required : {"joints", "tool_point_m"}) {
      if (!entry[required]) r.fail(location_of(entry), where + "." + required + ": missing");
    }
    arm.joints = r.names(entry["joints"], where + ".joints");
    if (entry["tool_link"]) arm.tool_link = r.name(entry["tool_link"], where + ".tool_link");
    arm.tool_point_m = r.vector3(entry["tool_point_m"], where + ".tool_point_m");
    if (entry["home"]) {
      arm.home = r.numbers(entry["home"], where + ".home");
      if (arm.home.size() != arm.joints.size()) {
        r.fail(location_of(entry["home"]), where + ".home: " + std::to_string(arm.home.size()) +
                                               " values for " + std::to_string(arm.joints.size()) +
                                               " joints: expected one per joint");
      }
    }
    if (entry["gripper"]) arm.gripper = read_gripper(r, entry["gripper"], where + ".gripper");
    config.arms.push_back(std::move(arm));
  }
}

// The checks of check_vehicle_config() for one arm.
void check_arm(const Reader& r, const VehicleConfig& config, const UrdfModel& model,
               const ArmConfig& arm, const std::string& where) {
  const std::string urdf = model.source_path.string();
  const SourceLocation at = arm.location;
  const auto joint_named = [&](const std::string& name, const std::string& key) -> const Joint& {
    const int j = model.find_joint(name);
    if (j < 0) r.fail(at, key + " = '" + name + "': no such joint in " + urdf);
    return model.joints[static_cast<std::size_t>(j)];
  };
  const auto link_named = [&](const std::string& name, const std::string& key) {
    if (model.find_link(name) < 0) r.fail(at, key + " = '" + name + "': no such link in " + urdf);
  };
  for (std::size_t k = 0; k < arm.joints.size(); ++k) {
    const std::string key = where + ".joints[" + std::to_string(k) + "]";
    const Joint& joint = joint_named(arm.joints[k], key);
    if (!joint.moving()) {
      r.fail(at, key + " = '" + joint.name + "': the joint is fixed in " + urdf +
                     ": expected revolute, continuous or prismatic");
    }
    const bool servoed = std::any_of(config.servos.begin(), config.servos.end(),
                                     [&](const ServoParams& s) { return s.joint == joint.name; });
    if (!servoed) {
      r.fail(at, key + " = '" + joint.name + "': has no servo: expected an entry in servos");
    }
  }
  if (!arm.tool_link.empty()) link_named(arm.tool_link, where + ".tool_link");
  if (!arm.tool_point_m.allFinite()) r.fail(at, where + ".tool_point_m: expected finite numbers");
  if (!arm.gripper) return;
  const GripperConfig& g = *arm.gripper;
  const std::string gw = where + ".gripper";
  std::vector<int> parents;
  for (std::size_t k = 0; k < g.finger_joints.size(); ++k) {
    const std::string key = gw + ".finger_joints[" + std::to_string(k) + "]";
    const Joint& joint = joint_named(g.finger_joints[k], key);
    if (joint.type != JointType::prismatic) {
      r.fail(at, key + " = '" + joint.name + "': the joint is " +
                     std::string(to_string(joint.type)) + " in " + urdf +
                     ": expected prismatic (positive opening)");
    }
    if (!g.open_m && !joint.limits.has_position_limits) {
      r.fail(at, gw + ".open_m: not given and finger joint '" + joint.name +
                     "' has no position limits in " + urdf + " to take it from");
    }
    if (g.open_m && joint.limits.has_position_limits &&
        !(*g.open_m >= joint.limits.lower && *g.open_m <= joint.limits.upper)) {
      std::ostringstream out;
      out << gw << ".open_m = " << *g.open_m << ": outside the limits [" << joint.limits.lower
          << ", " << joint.limits.upper << "] m of finger joint '" << joint.name << "' in " << urdf;
      r.fail(at, out.str());
    }
    parents.push_back(joint.parent_link);
  }
  for (std::size_t k = 0; k < g.finger_links.size(); ++k) {
    link_named(g.finger_links[k], gw + ".finger_links[" + std::to_string(k) + "]");
  }
  if (!g.palm_link.empty()) {
    link_named(g.palm_link, gw + ".palm_link");
  } else if (parents.size() == 2 && parents[0] != parents[1]) {
    r.fail(at, gw + ".palm_link: not given and the finger joints have different parent links ('" +
                   model.links[static_cast<std::size_t>(parents[0])].name + "', '" +
                   model.links[static_cast<std::size_t>(parents[1])].name +
                   "'): expected the link the fingers slide on");
  }
}

}  // namespace

VehicleConfig parse_vehicle_config(const std::string& yaml_text,
                                   const std::filesystem::path& source_path) {
  const Reader r(source_path);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    r.fail({e.mark.line + 1, e.mark.column + 1}, "YAML syntax error: " + e.msg);
  }
  if (const std::optional<YamlKeyProblem> problem = find_key_problem(root)) {
    const std::string key = problem->key_path.empty() ? "" : "key '" + problem->key_path + "': ";
    r.fail({problem->line, problem->column}, key + problem->message);
  }
  if (!root.IsMap()) r.fail(location_of(root), "expected a mapping with the key rotors");
  r.check_keys(root, kTopKeys, "");

  VehicleConfig config;
  config.source_path = source_path;
  if (const YAML::Node model = root["model"]) {
    const std::string file = r.name(model, "model");
    std::filesystem::path path(file);
    if (path.is_relative()) path = std::filesystem::absolute(source_path).parent_path() / path;
    path = path.lexically_normal();
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error)) {
      r.fail(location_of(model),
             "model = '" + file + "': no such file (looked for " + path.string() + ")");
    }
    config.model_path = path;
  }
  read_rotors(r, root, config);
  read_servos(r, root, config);
  read_arms(r, root, config);
  return config;
}

VehicleConfig load_vehicle_config(const std::filesystem::path& yaml_path) {
  InputFile input = read_input_file(yaml_path, kMaxYamlInputBytes, "a vehicle file");
  if (!input.error.empty())
    throw VehicleConfigError(yaml_path.string() + ": cannot open the vehicle file: it " +
                             input.error);
  return parse_vehicle_config(input.text, yaml_path);
}

void check_vehicle_config(const VehicleConfig& config, const UrdfModel& model) {
  const Reader r(config.source_path);
  const std::string urdf = model.source_path.string();
  std::set<std::string> seen;
  for (std::size_t i = 0; i < config.rotors.size(); ++i) {
    const RotorParams& rotor = config.rotors[i];
    const std::string where = "rotors[" + std::to_string(i) + "].link = '" + rotor.link + "'";
    if (model.find_link(rotor.link) < 0) {
      r.fail(config.rotor_locations[i], where + ": no such link in " + urdf);
    }
    if (!seen.insert(rotor.link).second) {
      r.fail(config.rotor_locations[i], where + ": used by an earlier rotor as well");
    }
  }
  seen.clear();
  for (std::size_t i = 0; i < config.servos.size(); ++i) {
    const ServoParams& servo = config.servos[i];
    const SourceLocation at = config.servo_locations[i];
    const std::string where = "servos[" + std::to_string(i) + "]";
    const std::string named = where + ".joint = '" + servo.joint + "'";
    const int j = model.find_joint(servo.joint);
    if (j < 0) r.fail(at, named + ": no such joint in " + urdf);
    if (!seen.insert(servo.joint).second) r.fail(at, named + ": used by an earlier servo as well");
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    if (!joint.moving()) {
      r.fail(at, named + ": the joint is " + std::string(to_string(joint.type)) + " in " + urdf +
                     ": expected revolute, continuous or prismatic");
    }
    auto check_limit = [&](const char* key, double value, double urdf_limit, const char* tag) {
      if (urdf_limit > 0.0 && value > urdf_limit) {
        std::ostringstream out;
        out.precision(12);
        out << where << "." << key << " = " << value << ": exceeds the <limit " << tag << "=\""
            << urdf_limit << "\"> of joint '" << servo.joint << "' in " << urdf;
        r.fail(at, out.str());
      }
    };
    check_limit("effort_limit", servo.effort_limit, joint.limits.effort, "effort");
    check_limit("velocity_limit", servo.velocity_limit, joint.limits.velocity, "velocity");
  }
  for (std::size_t i = 0; i < config.arms.size(); ++i) {
    check_arm(r, config, model, config.arms[i], "arms[" + std::to_string(i) + "]");
  }
}

}  // namespace aerowrench::sim
