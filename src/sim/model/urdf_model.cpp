#include "sim/model/urdf_model.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <mutex>
#include <sstream>
#include <system_error>

#include "sim/model/input_file.hpp"
#include "sim/model/model_error.hpp"
#include "sim/model/xml_text.hpp"

namespace aerowrench::sim {
namespace {

// ---- Messages --------------------------------------------------------------------------------

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
  throw ModelError(file.string() + ": " + what);
}

std::string link_ref(const std::string& name) { return "link '" + name + "'"; }
std::string joint_ref(const std::string& name) { return "joint '" + name + "'"; }

std::string number(double value) {
  std::ostringstream out;
  out.precision(9);
  out << value;
  return out.str();
}

// Collects what urdfdom reports through console_bridge while it parses, so that its reasons for
// rejecting a file end up in the ModelError instead of on stderr. console_bridge's handler is a
// process-wide setting: the mutex keeps concurrent parses from seeing each other's handler.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      if (!errors_.empty()) errors_ += "; ";
      errors_ += text;
    }
  }
  // urdfdom reports some problems (an unparsable mass, a bad collision element) as errors but
  // still returns a model, with the offending value zeroed or the element dropped: every
  // reported error is therefore treated as fatal.
  const std::string& errors() const { return errors_; }

 private:
  std::string errors_;
};

std::mutex& urdfdom_mutex() {
  static std::mutex mutex;
  return mutex;
}

urdf::ModelInterfaceSharedPtr parse_with_urdfdom(const std::string& xml,
                                                 const std::filesystem::path& file) {
  std::lock_guard lock(urdfdom_mutex());
  CapturingHandler handler;
  console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr parsed;
  std::string exception_text;
  try {
    parsed = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    exception_text = e.what();
  }
  console_bridge::useOutputHandler(previous);
  if (!parsed || !handler.errors().empty()) {
    std::string reason = handler.errors();
    if (!exception_text.empty()) reason += (reason.empty() ? "" : "; ") + exception_text;
    if (reason.empty()) reason = "no reason given";
    fail(file, "not a valid URDF (urdfdom: " + reason + ")");
  }
  return parsed;
}

// ---- Before urdfdom: xacro source and XML syntax ------------------------------------------

bool ends_with(const std::string& text, std::string_view suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// `text` with every XML comment blanked out (newlines kept, so that offsets keep their lines).
std::string without_comments(const std::string& text) {
  std::string out = text;
  for (std::size_t start = out.find("<!--"); start != std::string::npos;
       start = out.find("<!--", start)) {
    const std::size_t close = out.find("-->", start + 4);
    const std::size_t end = close == std::string::npos ? out.size() : close + 3;
    for (std::size_t i = start; i < end; ++i) {
      if (out[i] != '\n') out[i] = ' ';
    }
    start = end;
  }
  return out;
}

int line_of(const std::string& text, std::size_t offset) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
}

// Why the file is xacro source rather than URDF ("" when it is not): the first unexpanded
// substitution ${...} or $(...) outside comments, otherwise the first xacro namespace declaration
// or element, otherwise a name ending in .xacro.
std::string xacro_evidence(const std::string& xml, const std::filesystem::path& file) {
  const std::string text = without_comments(xml);
  const std::size_t substitution = std::min(text.find("${"), text.find("$("));
  if (substitution != std::string::npos) {
    const char close = text[substitution + 1] == '{' ? '}' : ')';
    const std::size_t stop = text.find_first_of(std::string(1, close) + "\n\"'<", substitution);
    std::string shown =
        text.substr(substitution, (stop == std::string::npos ? text.size() : stop) - substitution);
    if (stop != std::string::npos && text[stop] == close) shown += close;
    if (shown.size() > 60) shown = shown.substr(0, 57) + "...";
    return "line " + std::to_string(line_of(text, substitution)) + ": unexpanded substitution '" +
           shown + "'";
  }
  const std::size_t name_space = text.find("xmlns:xacro");
  const std::size_t element = text.find("<xacro:");
  if (name_space != std::string::npos || element != std::string::npos) {
    if (element < name_space) {
      const std::size_t end = text.find_first_of(" \t\r\n/>", element + 1);
      return "line " + std::to_string(line_of(text, element)) + ": element <" +
             text.substr(element + 1, end - element - 1) + ">";
    }
    return "line " + std::to_string(line_of(text, name_space)) +
           ": it declares the xacro namespace (xmlns:xacro)";
  }
  if (ends_with(file.filename().string(), ".xacro")) return "its name ends in .xacro";
  return "";
}

// "robot.urdf.xacro" -> "robot.urdf", "robot.xacro" -> "robot.urdf",
// "robot.urdf" -> "robot_expanded.urdf": the output file of the suggested xacro command.
std::string expanded_name(const std::filesystem::path& file) {
  std::string name = file.filename().string();
  if (ends_with(name, ".xacro")) {
    name.resize(name.size() - std::string_view(".xacro").size());
    return ends_with(name, ".urdf") ? name : name + ".urdf";
  }
  return file.stem().string() + "_expanded.urdf";
}

void reject_xacro(const std::string& xml, const std::filesystem::path& file) {
  const std::string evidence = xacro_evidence(xml, file);
  if (evidence.empty()) return;
  fail(file, "is a xacro file: expand it first, e.g. `xacro " + file.filename().string() + " > " +
                 expanded_name(file) + "` (" + evidence + ")");
}

// Parses the XML once for the checks below (urdfdom parses it again). A syntax error is reported
// with its line and column: urdfdom's own message for a truncated file names neither, and the
// partial tree TinyXML leaves behind looks like a robot with several roots.
const TiXmlElement& parse_xml(const std::string& xml, const std::filesystem::path& file,
                              TiXmlDocument& document) {
  document.Parse(xml.c_str());
  if (document.Error() && document.ErrorId() == TiXmlBase::TIXML_ERROR_DOCUMENT_EMPTY) {
    fail(file, "not a valid URDF: the file holds no XML element");
  }
  if (document.Error()) {
    // TinyXML gives no location when the text ran out inside an element.
    const int last_line = line_of(xml, xml.size());
    const int row = document.ErrorRow() > 0 ? document.ErrorRow() : last_line;
    std::string where = "line " + std::to_string(row);
    if (document.ErrorRow() > 0) where += ", column " + std::to_string(document.ErrorCol());
    if (row >= last_line) where += " (the end of the file: is it truncated?)";
    fail(file, "not a valid URDF: XML parse error at " + where + ": " + document.ErrorDesc());
  }
  const TiXmlElement* robot = document.RootElement();
  if (robot == nullptr) fail(file, "not a valid URDF: the file holds no XML element");
  if (robot->ValueStr() != "robot") {
    fail(file,
         "not a valid URDF: the root element is <" + robot->ValueStr() + ">, expected <robot>");
  }
  return *robot;
}

// Names of the top-level <joint> elements in file order (urdfdom keeps them in a std::map).
std::vector<std::string> joint_names_in_file_order(const TiXmlElement& robot) {
  std::vector<std::string> names;
  for (const TiXmlElement* joint = robot.FirstChildElement("joint"); joint != nullptr;
       joint = joint->NextSiblingElement("joint")) {
    if (const char* name = joint->Attribute("name")) names.emplace_back(name);
  }
  return names;
}

// Attributes that hold numbers in URDF (and its common extensions).
bool is_numeric_attribute(const std::string& name) {
  static const char* const names[] = {"xyz",
                                      "rpy",
                                      "value",
                                      "ixx",
                                      "ixy",
                                      "ixz",
                                      "iyy",
                                      "iyz",
                                      "izz",
                                      "size",
                                      "radius",
                                      "length",
                                      "scale",
                                      "lower",
                                      "upper",
                                      "effort",
                                      "velocity",
                                      "damping",
                                      "friction",
                                      "rising",
                                      "falling",
                                      "multiplier",
                                      "offset",
                                      "k_position",
                                      "k_velocity",
                                      "soft_lower_limit",
                                      "soft_upper_limit",
                                      "reference_position"};
  for (const char* n : names) {
    if (name == n) return true;
  }
  return false;
}

// True when some whitespace-separated token of `value` reads as a number that is not finite
// (nan, inf, infinity in any case and sign, or a literal that overflows a double).
bool has_non_finite_number(const std::string& value) {
  std::istringstream tokens(value);
  std::string token;
  while (tokens >> token) {
    char* end = nullptr;
    const double x = std::strtod(token.c_str(), &end);
    if (end != token.c_str() && *end == '\0' && !std::isfinite(x)) return true;
  }
  return false;
}

// urdfdom reads "nan" and "inf" without complaint in some places and with a message that names
// no link in others, so every numeric attribute is checked first, with its owner in the message:
// "link 'arm': <inertial><inertia> iyy = 'nan': not a finite number".
void reject_non_finite_numbers(const TiXmlElement& element, const std::filesystem::path& file,
                               const std::string& owner, const std::string& path) {
  std::string own = owner;
  std::string here = path;
  const std::string tag = element.ValueStr();
  const char* name = element.Attribute("name");
  if ((tag == "link" || tag == "joint") && name != nullptr) {
    own = tag + " '" + name + "'";
    here.clear();
  } else {
    here += "<" + tag + ">";
  }
  for (const TiXmlAttribute* a = element.FirstAttribute(); a != nullptr; a = a->Next()) {
    if (is_numeric_attribute(a->Name()) && has_non_finite_number(a->ValueStr())) {
      fail(file, (own.empty() ? std::string("robot") : own) + ": " + here +
                     (here.empty() ? "" : " ") + a->Name() + " = '" + a->ValueStr() +
                     "': not a finite number");
    }
  }
  for (const TiXmlElement* child = element.FirstChildElement(); child != nullptr;
       child = child->NextSiblingElement()) {
    reject_non_finite_numbers(*child, file, own, here);
  }
}

void check_numbers_are_finite(const TiXmlElement& robot, const std::filesystem::path& file) {
  for (const TiXmlElement* child = robot.FirstChildElement(); child != nullptr;
       child = child->NextSiblingElement()) {
    reject_non_finite_numbers(*child, file, "", "");
  }
}

// The tree structure, checked on the XML before urdfdom builds its tree: urdfdom's own messages
// for these cases name no file and sometimes not the joint, and it stops at the first two roots.
void check_tree_structure(const TiXmlElement& robot, const std::filesystem::path& file) {
  std::vector<std::string> links;
  for (const TiXmlElement* l = robot.FirstChildElement("link"); l != nullptr;
       l = l->NextSiblingElement("link")) {
    if (const char* name = l->Attribute("name")) links.emplace_back(name);
  }
  const auto has_link = [&](const std::string& name) {
    return std::find(links.begin(), links.end(), name) != links.end();
  };
  const auto link_attribute = [](const TiXmlElement& joint, const char* tag) -> std::string {
    const TiXmlElement* e = joint.FirstChildElement(tag);
    const char* name = e ? e->Attribute("link") : nullptr;
    return name ? name : "";
  };
  std::map<std::string, std::string> parent_of;  // child link -> parent link
  std::map<std::string, std::string> joint_of;   // child link -> its joint
  for (const TiXmlElement* j = robot.FirstChildElement("joint"); j != nullptr;
       j = j->NextSiblingElement("joint")) {
    const char* joint_name = j->Attribute("name");
    const std::string owner = joint_ref(joint_name ? joint_name : "");
    const std::string parent = link_attribute(*j, "parent");
    const std::string child = link_attribute(*j, "child");
    if (parent.empty()) fail(file, owner + ": no <parent link=...>");
    if (child.empty()) fail(file, owner + ": no <child link=...>");
    if (!has_link(parent)) fail(file, owner + ": parent link '" + parent + "' does not exist");
    if (!has_link(child)) fail(file, owner + ": child link '" + child + "' does not exist");
    if (parent == child) {
      fail(file, owner + ": link '" + child + "' is its own parent (a cycle)");
    }
    const auto [it, inserted] = joint_of.emplace(child, joint_name ? joint_name : "");
    if (!inserted) {
      fail(file, link_ref(child) + ": child of two joints, '" + it->second + "' and '" +
                     (joint_name ? joint_name : "") +
                     "' (a kinematic loop; URDF describes trees only)");
    }
    parent_of[child] = parent;
  }
  std::vector<std::string> roots;
  for (const std::string& l : links) {
    if (!parent_of.count(l)) roots.push_back(l);
  }
  if (roots.empty() && !links.empty()) {
    fail(file, "no root link: every link is a child of a joint (the joints form a cycle)");
  }
  if (roots.size() > 1) {
    std::sort(roots.begin(), roots.end());
    std::string list;
    for (const std::string& r : roots) list += (list.empty() ? "'" : ", '") + r + "'";
    fail(file,
         "several root links (" + list + "); a robot must be one tree: join them with joints");
  }
  // With one root and one parent per link, a link that does not reach the root is on a cycle.
  for (const std::string& l : links) {
    std::string at = l;
    for (std::size_t hops = 0; parent_of.count(at); ++hops) {
      if (hops > links.size()) {
        fail(file, link_ref(l) + ": not connected to the root link '" + roots.front() +
                       "' (its joints form a cycle)");
      }
      at = parent_of.at(at);
    }
  }
}

// ---- Conversions and checks -------------------------------------------------------------------

bool finite(const urdf::Vector3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string text(const urdf::Vector3& v) {
  std::ostringstream out;
  out.precision(9);
  out << '(' << v.x << ", " << v.y << ", " << v.z << ')';
  return out.str();
}

Eigen::Vector3d to_eigen(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

Eigen::Isometry3d to_eigen(const urdf::Pose& pose, const std::filesystem::path& file,
                           const std::string& owner, const std::string& element) {
  const urdf::Rotation& r = pose.rotation;
  if (!finite(pose.position) || !std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.z) ||
      !std::isfinite(r.w)) {
    fail(file, owner + ": " + element + " origin is not finite (xyz " + text(pose.position) + ")");
  }
  Eigen::Quaterniond q(r.w, r.x, r.y, r.z);
  if (q.norm() < 0.5) fail(file, owner + ": " + element + " origin has a degenerate rotation");
  q.normalize();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.toRotationMatrix();
  X.translation() = to_eigen(pose.position);
  return X;
}

void require_positive(double value, const std::filesystem::path& file, const std::string& owner,
                      const std::string& field) {
  if (!std::isfinite(value) || value <= 0.0) {
    fail(file, owner + ": " + field + " = " + number(value) + ": expected a finite value > 0");
  }
}

void require_non_negative(double value, const std::filesystem::path& file, const std::string& owner,
                          const std::string& field) {
  if (!std::isfinite(value) || value < 0.0) {
    fail(file, owner + ": " + field + " = " + number(value) + ": expected a finite value >= 0");
  }
}

// The link's mass properties; empty for mass 0 (a massless link, whatever its inertia: files
// written for PyBullet give massless links mass 0 and a zero inertia tensor).
std::optional<Inertial> convert_inertial(const urdf::Inertial& in,
                                         const std::filesystem::path& file,
                                         const std::string& owner) {
  if (!std::isfinite(in.mass) || in.mass < 0.0) {
    fail(file, owner + ": inertial mass = " + number(in.mass) +
                   ": expected a finite value >= 0 (0 makes the link massless)");
  }
  if (in.mass == 0.0) return std::nullopt;
  Inertial out;
  out.mass_kg = in.mass;
  out.X_LI = to_eigen(in.origin, file, owner, "inertial");
  const double entries[] = {in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz};
  for (double e : entries) {
    if (!std::isfinite(e)) fail(file, owner + ": inertia has a non-finite entry");
  }
  out.I_I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(out.I_I);
  const Eigen::Vector3d moments = solver.eigenvalues();  // ascending
  const std::string moments_text = "principal moments " + number(moments[0]) + ", " +
                                   number(moments[1]) + ", " + number(moments[2]) + " kg m²";
  if (!(moments[0] > 0.0)) {
    fail(file, owner + ": inertia is not positive definite (" + moments_text + ")");
  }
  // Triangle inequality of a physical body: the largest moment <= the sum of the other two
  // (equality for a planar body), with a relative tolerance for rounding in the file.
  if (moments[2] > (moments[0] + moments[1]) * (1.0 + 1e-9)) {
    fail(file, owner + ": inertia breaks the triangle inequality (" + moments_text +
                   "; the largest must not exceed the sum of the other two)");
  }
  return out;
}

// `element` ("collision", "visual") names the element in messages. A mesh file that cannot be
// found fails, unless `missing_mesh` is given: then its file name goes there and mesh_path stays
// empty.
Geometry convert_geometry(const urdf::Geometry& in, const std::filesystem::path& file,
                          const std::string& owner, const std::string& element,
                          std::string* missing_mesh = nullptr) {
  Geometry out;
  const auto positive = [&](double value, const char* what) {
    require_positive(value, file, owner, element + " " + what);
  };
  switch (in.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(in);
      out.type = GeometryType::box;
      positive(box.dim.x, "box size x");
      positive(box.dim.y, "box size y");
      positive(box.dim.z, "box size z");
      out.box_size_m = to_eigen(box.dim);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(in);
      out.type = GeometryType::cylinder;
      positive(cylinder.radius, "cylinder radius");
      positive(cylinder.length, "cylinder length");
      out.radius_m = cylinder.radius;
      out.length_m = cylinder.length;
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sphere = static_cast<const urdf::Sphere&>(in);
      out.type = GeometryType::sphere;
      positive(sphere.radius, "sphere radius");
      out.radius_m = sphere.radius;
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(in);
      out.type = GeometryType::mesh;
      positive(mesh.scale.x, "mesh scale x");
      positive(mesh.scale.y, "mesh scale y");
      positive(mesh.scale.z, "mesh scale z");
      out.mesh_scale = to_eigen(mesh.scale);
      const MeshLookup lookup = look_up_mesh(mesh.filename, file);
      if (lookup.path) {
        out.mesh_path = *lookup.path;
      } else if (missing_mesh) {
        *missing_mesh = mesh.filename;
      } else {
        fail(file, owner + ": " + element + " mesh '" + mesh.filename + "' not found; looked " +
                       lookup.searched);
      }
      break;
    }
  }
  return out;
}

JointType convert_joint_type(const urdf::Joint& joint, const std::filesystem::path& file) {
  switch (joint.type) {
    case urdf::Joint::REVOLUTE:
      return JointType::revolute;
    case urdf::Joint::CONTINUOUS:
      return JointType::continuous;
    case urdf::Joint::PRISMATIC:
      return JointType::prismatic;
    case urdf::Joint::FIXED:
      return JointType::fixed;
    case urdf::Joint::FLOATING:
      fail(file, joint_ref(joint.name) +
                     ": type 'floating' is not supported (a free-flying robot is built with a "
                     "floating base from its root link; there is no floating joint)");
    case urdf::Joint::PLANAR:
      fail(file, joint_ref(joint.name) +
                     ": type 'planar' is not supported (use two prismatic "
                     "joints and a revolute one)");
    case urdf::Joint::UNKNOWN:
      break;
  }
  fail(file, joint_ref(joint.name) + ": unknown joint type");
}

Joint convert_joint(const urdf::Joint& in, const std::filesystem::path& file) {
  Joint out;
  const std::string owner = joint_ref(in.name);
  out.name = in.name;
  out.type = convert_joint_type(in, file);
  out.X_PJ = to_eigen(in.parent_to_joint_origin_transform, file, owner, "joint");
  if (in.mimic) {
    fail(file, owner +
                   ": <mimic> is not supported (couple the joints with a gear constraint "
                   "or a controller instead)");
  }
  if (out.moving()) {
    if (!finite(in.axis)) fail(file, owner + ": axis " + text(in.axis) + " is not finite");
    const Eigen::Vector3d axis = to_eigen(in.axis);
    if (axis.norm() < 1e-9) fail(file, owner + ": axis " + text(in.axis) + " is zero");
    out.axis_J = axis.normalized();
  }
  if (in.limits && out.moving()) {
    const urdf::JointLimits& limits = *in.limits;
    require_non_negative(limits.effort, file, owner, "limit effort");
    require_non_negative(limits.velocity, file, owner, "limit velocity");
    out.limits.effort = limits.effort;
    out.limits.velocity = limits.velocity;
    if (out.type != JointType::continuous) {
      if (!std::isfinite(limits.lower) || !std::isfinite(limits.upper)) {
        fail(file, owner + ": limit lower = " + number(limits.lower) +
                       ", upper = " + number(limits.upper) + ": expected finite values");
      }
      if (limits.lower > limits.upper) {
        fail(file, owner + ": limit lower = " + number(limits.lower) +
                       " > upper = " + number(limits.upper));
      }
      if (limits.lower == limits.upper && limits.lower != 0.0) {
        fail(file, owner + ": limit lower == upper = " + number(limits.lower) +
                       " locks the joint; make it a fixed joint instead");
      }
      out.limits.has_position_limits = limits.lower < limits.upper;
      out.limits.lower = limits.lower;
      out.limits.upper = limits.upper;
    }
  }
  if (in.dynamics && out.moving()) {
    require_non_negative(in.dynamics->damping, file, owner, "dynamics damping");
    require_non_negative(in.dynamics->friction, file, owner, "dynamics friction");
    out.damping = in.dynamics->damping;
    out.friction = in.dynamics->friction;
  }
  return out;
}

Link convert_link(const urdf::Link& in, const std::filesystem::path& file) {
  Link out;
  const std::string owner = link_ref(in.name);
  out.name = in.name;
  if (in.inertial) {
    out.inertial_origin_L = to_eigen(in.inertial->origin, file, owner, "inertial");
    out.inertial = convert_inertial(*in.inertial, file, owner);
  }
  for (const urdf::CollisionSharedPtr& collision : in.collision_array) {
    if (!collision || !collision->geometry) {
      fail(file, owner + ": <collision> without geometry");
    }
    Collision c;
    c.X_LG = to_eigen(collision->origin, file, owner, "collision");
    c.geometry = convert_geometry(*collision->geometry, file, owner, "collision");
    out.collisions.push_back(std::move(c));
  }
  for (const urdf::VisualSharedPtr& visual : in.visual_array) {
    if (!visual || !visual->geometry) fail(file, owner + ": <visual> without geometry");
    Visual v;
    v.X_LG = to_eigen(visual->origin, file, owner, "visual");
    v.geometry = convert_geometry(*visual->geometry, file, owner, "visual", &v.missing_mesh);
    if (visual->material && visual->material->color.a > 0.0) {
      const urdf::Color& c = visual->material->color;
      v.rgba = Eigen::Vector4d(c.r, c.g, c.b, c.a);
    }
    out.visuals.push_back(std::move(v));
  }
  return out;
}

// ---- Massless links --------------------------------------------------------------------------

// "link 'tip' (mass 0) on revolute joint 'wrist'": how a massless link came to be massless.
std::string massless_link_ref(const UrdfModel& model, const Joint& joint) {
  const Link& child = model.links[static_cast<std::size_t>(joint.child_link)];
  return link_ref(child.name) + (child.inertial_origin_L ? " (mass 0)" : " (no <inertial>)") +
         " on " + std::string(to_string(joint.type)) + " " + joint_ref(joint.name);
}

const char* const kMovesFreely =
    "massless link would move freely: give it an <inertial> or make the joint fixed";

// The joint-space mass matrix at zero joint positions over the moving joints (joint order),
//   M = Σ_links ( m vᵢ(c)·vⱼ(c) + ωᵢᵀ I_R ωⱼ ),
// vᵢ(c), ωᵢ the velocity of the link's centre of mass c and the angular velocity that a unit rate
// of moving joint i (an ancestor of the link) gives, in the root frame R; I_R the link's inertia
// about c in R. Entries of fixed joints stay zero.
Eigen::MatrixXd zero_position_mass_matrix(const UrdfModel& model) {
  const std::size_t n = model.links.size();
  std::vector<Eigen::Isometry3d> X_RL(n, Eigen::Isometry3d::Identity());
  for (const Joint& joint : model.joints) {
    X_RL[static_cast<std::size_t>(joint.child_link)] =
        X_RL[static_cast<std::size_t>(joint.parent_link)] * joint.X_PJ;
  }
  const auto twist = [&](const Joint& joint, const Eigen::Vector3d& point_R) {
    const Eigen::Isometry3d& X_RJ = X_RL[static_cast<std::size_t>(joint.child_link)];
    const Eigen::Vector3d a = X_RJ.linear() * joint.axis_J;
    if (joint.type == JointType::prismatic) {
      return std::pair<Eigen::Vector3d, Eigen::Vector3d>{Eigen::Vector3d::Zero(), a};
    }
    return std::pair<Eigen::Vector3d, Eigen::Vector3d>{a, a.cross(point_R - X_RJ.translation())};
  };
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(model.joint_count(), model.joint_count());
  for (std::size_t k = 0; k < n; ++k) {
    const std::optional<Inertial>& inertial = model.links[k].inertial;
    if (!inertial) continue;
    const Eigen::Isometry3d X_RI = X_RL[k] * inertial->X_LI;
    const Eigen::Matrix3d I_R = X_RI.linear() * inertial->I_I * X_RI.linear().transpose();
    std::vector<int> movers;  // the moving joints between the root and link k
    for (int j = model.links[k].parent_joint; j >= 0;
         j = model
                 .links[static_cast<std::size_t>(
                     model.joints[static_cast<std::size_t>(j)].parent_link)]
                 .parent_joint) {
      if (model.joints[static_cast<std::size_t>(j)].moving()) movers.push_back(j);
    }
    for (const int i : movers) {
      const auto [w_i, v_i] = twist(model.joints[static_cast<std::size_t>(i)], X_RI.translation());
      for (const int j : movers) {
        const auto [w_j, v_j] =
            twist(model.joints[static_cast<std::size_t>(j)], X_RI.translation());
        M(i, j) += inertial->mass_kg * v_i.dot(v_j) + w_i.dot(I_R * w_j);
      }
    }
  }
  return M;
}

// Massless links that Bullet cannot move (see the top of urdf_model.hpp). Bullet's articulated-
// body pass divides by D = sᵀ Iᴬ s for each moving joint, Iᴬ the inertia of the joint's subtree
// as its own joints below let it move; it sets 1/D = 0 when D < ε, which silently locks the
// joint. D is the pivot of the joint's row when M is factorized from the last joint up
// (M = Lᵀ D L; a descendant's joint always comes after its ancestors').
void check_masses(const UrdfModel& model, const std::filesystem::path& file) {
  const std::size_t n = model.links.size();
  std::vector<double> subtree_mass(n, 0.0);  // a link and all its descendants [kg]
  std::vector<double> body_mass(n, 0.0);     // a link and the links fixed to it below [kg]
  for (std::size_t k = n; k-- > 0;) {
    const Link& link = model.links[k];
    const double own = link.inertial ? link.inertial->mass_kg : 0.0;
    subtree_mass[k] += own;
    body_mass[k] += own;
    if (link.parent_joint >= 0) {
      const Joint& joint = model.joints[static_cast<std::size_t>(link.parent_joint)];
      const auto parent = static_cast<std::size_t>(joint.parent_link);
      subtree_mass[parent] += subtree_mass[k];
      if (!joint.moving()) body_mass[parent] += body_mass[k];
    }
  }
  if (subtree_mass[0] == 0.0) {
    fail(file,
         "no link has mass (every <inertial> is missing or has mass 0): there is nothing to "
         "simulate; give the links their <inertial> elements");
  }
  bool massless_bodies_move = false;
  for (const Joint& joint : model.joints) {
    const auto child = static_cast<std::size_t>(joint.child_link);
    if (!joint.moving() || body_mass[child] > 0.0) continue;
    if (subtree_mass[child] == 0.0) {
      const bool leaf = model.links[child].child_joints.empty();
      fail(file, massless_link_ref(model, joint) +
                     (leaf ? "" : ", with no mass in the links below it") + ": " + kMovesFreely);
    }
    massless_bodies_move = true;
  }
  if (!massless_bodies_move) return;
  // Relative size of a pivot that counts as zero: a massless link whose joint axis is offset
  // by d from the parallel axis of the joint below gives D / M_jj ≈ m d² / I (I the inertia
  // below about that axis), 1e-9 at d of a few µm for a 10 cm, 0.1 kg link; coincident axes
  // leave rounding, ~1e-16.
  constexpr double kZeroPivot = 1e-9;
  Eigen::MatrixXd A = zero_position_mass_matrix(model);
  const Eigen::VectorXd diagonal = A.diagonal();
  for (int j = model.joint_count() - 1; j >= 0; --j) {
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    if (!joint.moving()) continue;
    const double pivot = A(j, j);
    if (body_mass[static_cast<std::size_t>(joint.child_link)] == 0.0 &&
        !(pivot > kZeroPivot * diagonal[j])) {
      fail(file, massless_link_ref(model, joint) +
                     ": the mass below it does not resist this joint's motion at zero joint "
                     "positions (its axis is that of a joint below): " +
                     kMovesFreely);
    }
    if (!(pivot > 0.0)) continue;
    A.topLeftCorner(j, j) -= A.col(j).head(j) * A.row(j).head(j) / pivot;
  }
}

// ---- Tree ------------------------------------------------------------------------------------

UrdfModel build_model(const urdf::ModelInterface& parsed, const std::vector<std::string>& order,
                      const std::filesystem::path& file) {
  // Joints in file order; any joint the XML scan missed goes last, in name order.
  std::vector<const urdf::Joint*> joints;
  for (const std::string& name : order) {
    const auto it = parsed.joints_.find(name);
    if (it != parsed.joints_.end() &&
        std::find(joints.begin(), joints.end(), it->second.get()) == joints.end()) {
      joints.push_back(it->second.get());
    }
  }
  for (const auto& [name, joint] : parsed.joints_) {
    if (std::find(joints.begin(), joints.end(), joint.get()) == joints.end()) {
      joints.push_back(joint.get());
    }
  }

  // Parent joint of every link; a link may have only one.
  std::map<std::string, const urdf::Joint*> parent_joint_of;
  std::map<std::string, std::vector<const urdf::Joint*>> child_joints_of;
  for (const urdf::Joint* joint : joints) {
    const std::string owner = joint_ref(joint->name);
    if (joint->parent_link_name.empty()) fail(file, owner + ": no parent link");
    if (joint->child_link_name.empty()) fail(file, owner + ": no child link");
    if (!parsed.links_.count(joint->parent_link_name)) {
      fail(file, owner + ": parent link '" + joint->parent_link_name + "' does not exist");
    }
    if (!parsed.links_.count(joint->child_link_name)) {
      fail(file, owner + ": child link '" + joint->child_link_name + "' does not exist");
    }
    if (joint->parent_link_name == joint->child_link_name) {
      fail(file, owner + ": link '" + joint->child_link_name + "' is its own parent (a cycle)");
    }
    const auto [it, inserted] = parent_joint_of.emplace(joint->child_link_name, joint);
    if (!inserted) {
      fail(file, link_ref(joint->child_link_name) + ": child of two joints, '" + it->second->name +
                     "' and '" + joint->name + "' (a kinematic loop; URDF describes trees only)");
    }
    child_joints_of[joint->parent_link_name].push_back(joint);
  }

  std::vector<std::string> roots;
  for (const auto& [name, link] : parsed.links_) {
    if (!parent_joint_of.count(name)) roots.push_back(name);
  }
  if (roots.empty()) fail(file, "no root link: every link is a child (a cycle)");
  if (roots.size() > 1) {
    std::string list;
    for (const std::string& r : roots) list += (list.empty() ? "'" : ", '") + r + "'";
    fail(file, "several root links (" + list + "); a robot must be one tree");
  }

  UrdfModel model;
  model.name = parsed.getName();
  model.source_path = file;
  // Depth-first numbering: a parent always precedes its children (Bullet requires it).
  struct Pending {
    std::string link;
    const urdf::Joint* parent_joint;
    int parent_link;
  };
  std::vector<Pending> stack{{roots.front(), nullptr, -1}};
  while (!stack.empty()) {
    const Pending item = stack.back();
    stack.pop_back();
    const int link_index = model.link_count();
    model.links.push_back(convert_link(*parsed.links_.at(item.link), file));
    if (item.parent_joint != nullptr) {
      Joint joint = convert_joint(*item.parent_joint, file);
      joint.parent_link = item.parent_link;
      joint.child_link = link_index;
      const int joint_index = model.joint_count();
      model.links[static_cast<std::size_t>(link_index)].parent_joint = joint_index;
      model.links[static_cast<std::size_t>(item.parent_link)].child_joints.push_back(joint_index);
      model.joints.push_back(std::move(joint));
    }
    const auto children = child_joints_of.find(item.link);
    if (children != child_joints_of.end()) {
      for (auto it = children->second.rbegin(); it != children->second.rend(); ++it) {
        stack.push_back({(*it)->child_link_name, *it, link_index});
      }
    }
  }
  if (model.links.size() != parsed.links_.size()) {
    // With one parent per link and a single root, unreachable links must form a cycle.
    for (const auto& [name, link] : parsed.links_) {
      if (model.find_link(name) < 0) {
        fail(file, link_ref(name) + ": not connected to the root link '" + roots.front() +
                       "' (its joints form a cycle)");
      }
    }
  }

  check_masses(model, file);
  return model;
}

std::string read_file(const std::filesystem::path& path) {
  InputFile input = read_input_file(path, kMaxUrdfInputBytes, "a URDF file");
  if (!input.error.empty()) fail(path, "cannot open the file: it " + input.error);
  return std::move(input.text);
}

// ---- Mesh paths ------------------------------------------------------------------------------

bool is_existing_file(const std::filesystem::path& path) {
  std::error_code error;
  return std::filesystem::is_regular_file(path, error);
}

// A package.xml that cannot be read, is over 1 MiB or is not UTF-8 text declares nothing.
bool package_xml_declares(const std::filesystem::path& directory, const std::string& package) {
  const InputFile input =
      read_input_file(directory / "package.xml", std::uintmax_t{1} << 20, "a package.xml");
  if (!input.error.empty() || !xml_text_problem(input.text).empty()) return false;
  TiXmlDocument document;
  document.Parse(input.text.c_str());
  const TiXmlElement* root = document.FirstChildElement("package");
  const TiXmlElement* name = root ? root->FirstChildElement("name") : nullptr;
  return name != nullptr && name->GetText() != nullptr && package == name->GetText();
}

std::vector<std::filesystem::path> ancestors(const std::filesystem::path& directory) {
  std::vector<std::filesystem::path> result;
  std::filesystem::path d = directory;
  while (true) {
    result.push_back(d);
    if (!d.has_parent_path() || d.parent_path() == d) break;
    d = d.parent_path();
  }
  return result;
}

// Colon-separated folders of an environment variable; empty when it is not set.
std::vector<std::filesystem::path> path_list(const char* variable) {
  std::vector<std::filesystem::path> result;
  const char* value = std::getenv(variable);
  if (value == nullptr) return result;
  std::istringstream folders(value);
  for (std::string folder; std::getline(folders, folder, ':');) {
    if (!folder.empty()) result.emplace_back(folder);
  }
  return result;
}

bool is_existing_directory(const std::filesystem::path& path) {
  std::error_code error;
  return std::filesystem::is_directory(path, error);
}

bool is_package(const std::filesystem::path& directory, const std::string& package) {
  return directory.filename() == package || package_xml_declares(directory, package);
}

// The folder of package `package` under one ROS_PACKAGE_PATH entry, found as rospack crawls:
// the entry itself, else breadth-first below it (the shallowest match wins), not entering
// hidden folders, folders with a CATKIN_IGNORE file or other packages (folders with a
// package.xml), at most kDepth levels and kFolders folders deep into the tree.
std::optional<std::filesystem::path> find_ros_package(const std::filesystem::path& entry,
                                                      const std::string& package) {
  namespace fs = std::filesystem;
  constexpr int kDepth = 6;
  constexpr std::size_t kFolders = 20000;
  if (!is_existing_directory(entry)) return std::nullopt;
  if (is_package(entry, package)) return entry;
  std::vector<fs::path> level{entry};
  std::size_t visited = 0;
  for (int depth = 1; depth <= kDepth && !level.empty(); ++depth) {
    std::vector<fs::path> next;
    for (const fs::path& folder : level) {
      std::error_code error;
      std::vector<fs::path> children;
      for (fs::directory_iterator it(folder, fs::directory_options::skip_permission_denied, error),
           end;
           !error && it != end; it.increment(error)) {
        std::error_code type_error;
        if (it->is_directory(type_error)) children.push_back(it->path());
      }
      std::sort(children.begin(), children.end());  // a deterministic choice among equals
      for (const fs::path& child : children) {
        if (++visited > kFolders) return std::nullopt;
        const std::string name = child.filename().string();
        if (name.empty() || name[0] == '.') continue;
        if (is_package(child, package)) return child;
        if (is_existing_file(child / "package.xml") || is_existing_file(child / "CATKIN_IGNORE")) {
          continue;
        }
        next.push_back(child);
      }
    }
    level = std::move(next);
  }
  return std::nullopt;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

MeshLookup look_up_package_file(const std::string& package, const std::filesystem::path& rest,
                                const std::filesystem::path& urdf_directory) {
  namespace fs = std::filesystem;
  MeshLookup out;
  const auto found = [&out](const fs::path& p) {
    if (!is_existing_file(p)) return false;
    out.path = p.lexically_normal();
    return true;
  };
  const std::vector<fs::path> dirs = ancestors(urdf_directory);
  for (const fs::path& d : dirs) {
    if (is_package(d, package) && found(d / rest)) return out;
    if (found(d / package / rest)) return out;
  }
  for (const fs::path& d : dirs) {
    if (found(d / rest)) return out;
  }

  std::vector<std::string> above;
  for (const fs::path& d : dirs) {
    above.push_back((d / package).lexically_normal().string());
    above.push_back(d.string());
  }
  std::string searched =
      "for '" + rest.string() + "' in the folders above the URDF: " + joined(above);

  const std::vector<fs::path> ros = path_list("ROS_PACKAGE_PATH");
  std::vector<std::string> ros_searched;
  for (const fs::path& entry : ros) {
    const std::optional<fs::path> folder = find_ros_package(entry, package);
    if (!folder) {
      ros_searched.push_back(entry.string() + (is_existing_directory(entry)
                                                   ? " (no package '" + package + "' in it)"
                                                   : std::string(" (not a folder)")));
      continue;
    }
    if (found(*folder / rest)) return out;
    ros_searched.push_back(folder->string());
  }
  searched += ros.empty() ? "; ROS_PACKAGE_PATH is not set"
                          : "; in ROS_PACKAGE_PATH: " + joined(ros_searched);

  const std::vector<fs::path> ament = path_list("AMENT_PREFIX_PATH");
  std::vector<std::string> ament_searched;
  for (const fs::path& prefix : ament) {
    if (found(prefix / "share" / package / rest)) return out;
    ament_searched.push_back((prefix / "share" / package).string());
  }
  searched += ament.empty() ? "; AMENT_PREFIX_PATH is not set"
                            : "; in AMENT_PREFIX_PATH: " + joined(ament_searched);
  out.searched = searched + "; to find it, set ROS_PACKAGE_PATH to a folder that holds package '" +
                 package + "'";
  return out;
}

}  // namespace

std::string_view to_string(JointType type) {
  switch (type) {
    case JointType::revolute:
      return "revolute";
    case JointType::continuous:
      return "continuous";
    case JointType::prismatic:
      return "prismatic";
    case JointType::fixed:
      return "fixed";
  }
  return "?";
}

int UrdfModel::find_link(std::string_view link_name) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == link_name) return static_cast<int>(i);
  }
  return -1;
}

int UrdfModel::find_joint(std::string_view joint_name) const {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == joint_name) return static_cast<int>(i);
  }
  return -1;
}

int UrdfModel::link_index(std::string_view link_name) const {
  const int index = find_link(link_name);
  if (index < 0) fail(source_path, "no link named '" + std::string(link_name) + "'");
  return index;
}

int UrdfModel::joint_index(std::string_view joint_name) const {
  const int index = find_joint(joint_name);
  if (index < 0) fail(source_path, "no joint named '" + std::string(joint_name) + "'");
  return index;
}

UrdfModel parse_urdf_file(const std::filesystem::path& urdf_path) {
  return parse_urdf_string(read_file(urdf_path), urdf_path);
}

UrdfModel parse_urdf_string(const std::string& urdf_xml, const std::filesystem::path& source_path) {
  if (const std::string problem =
          input_size_problem(urdf_xml.size(), kMaxUrdfInputBytes, "a URDF file");
      !problem.empty())
    fail(source_path, "the URDF " + problem);
  if (const std::string problem = xml_text_problem(urdf_xml); !problem.empty())
    fail(source_path, "not a valid URDF: " + problem);
  reject_xacro(urdf_xml, source_path);
  TiXmlDocument document;
  const TiXmlElement& robot = parse_xml(urdf_xml, source_path, document);
  check_numbers_are_finite(robot, source_path);
  check_tree_structure(robot, source_path);
  const urdf::ModelInterfaceSharedPtr parsed = parse_with_urdfdom(urdf_xml, source_path);
  return build_model(*parsed, joint_names_in_file_order(robot), source_path);
}

MeshLookup look_up_mesh(std::string_view mesh_filename, const std::filesystem::path& urdf_path) {
  namespace fs = std::filesystem;
  const std::string name(mesh_filename);
  std::error_code error;
  const fs::path urdf_directory = fs::absolute(urdf_path, error).parent_path();
  const auto at = [](const fs::path& p) {
    MeshLookup out;
    if (is_existing_file(p)) {
      out.path = p.lexically_normal();
    } else {
      out.searched = "for " + p.lexically_normal().string();
    }
    return out;
  };

  constexpr std::string_view package_scheme = "package://";
  constexpr std::string_view file_scheme = "file://";
  if (name.rfind(package_scheme, 0) == 0) {
    const std::string rest_of_uri = name.substr(package_scheme.size());
    const std::size_t slash = rest_of_uri.find('/');
    if (slash == std::string::npos || slash == 0 || slash + 1 == rest_of_uri.size()) {
      MeshLookup out;
      out.searched = "nowhere: expected package://<package>/<path in the package>";
      return out;
    }
    return look_up_package_file(rest_of_uri.substr(0, slash), rest_of_uri.substr(slash + 1),
                                urdf_directory);
  }
  if (name.rfind(file_scheme, 0) == 0) return at(fs::path(name.substr(file_scheme.size())));
  const fs::path path(name);
  if (path.is_absolute()) return at(path);
  return at(urdf_directory / path);
}

std::optional<std::filesystem::path> resolve_mesh_path(std::string_view mesh_filename,
                                                       const std::filesystem::path& urdf_path) {
  return look_up_mesh(mesh_filename, urdf_path).path;
}

}  // namespace aerowrench::sim
