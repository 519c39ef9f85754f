#pragma once
// A validated, simulator-independent copy of a URDF robot description.
//
// parse_urdf_file() / parse_urdf_string() read a URDF with urdfdom and check everything the
// simulator relies on; any problem throws ModelError naming the file, the link or joint and
// what is wrong. The result has a fixed numbering:
//   - links[0] is the root; links are numbered depth-first, so a parent precedes its children;
//   - joints[j] has child link j + 1 (so joint_count() == link_count() - 1).
// Frames and units follow URDF: link frame L, joint frame J (= child link frame at q = 0),
// inertial frame I (origin at the centre of mass), lengths in m, angles in rad, masses in kg.
//
// Supported joints: revolute, continuous, prismatic, fixed. Rejected with ModelError: xacro
// source (a *.xacro file, the xacro namespace or elements, unexpanded ${...} or $(...)), XML that
// does not parse (with the line), planar and floating joints, several roots, cycles, missing
// parent/child links, an <inertial> with mass < 0, or with mass > 0 and an inertia tensor that is
// not positive definite or breaks the triangle inequality, a zero joint axis, position limits
// with lower > upper, negative effort/velocity limits, damping or friction, non-positive geometry
// sizes or mesh scales, a mesh file that cannot be found, and NaN or infinity in any number.
//
// Massless links. A link without <inertial>, or with <mass value="0"/> (whatever its inertia), is
// massless: Link::inertial is empty. Massless links are allowed where they do not move freely:
//   - on a fixed joint (the simulator folds them into their parent's body);
//   - on a moving joint whose child subtree has mass that resists the joint's motion (e.g. the
//     middle link of two revolute joints forming a universal joint). Refused: a moving joint
//     whose whole child subtree is massless, and a moving joint with a massless child body (the
//     link and the links fixed to it) whose subtree's mass does not resist the joint's motion
//     at zero joint positions (its axis is that of a joint below it), which Bullet would lock;
//   - the root, when some link has mass (a robot without any mass is refused). A floating base
//     whose root body is massless is refused when the Robot is built (robot.hpp).
// Checked at zero joint positions only: massless links that line up joint axes at other
// positions (a gimbal lock) are not detected.
//
// Mesh file names are resolved to absolute paths at parse time (see resolve_mesh_path()).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace aerowrench::sim {

struct Inertial {
  double mass_kg = 0.0;                                    // [kg], > 0 (mass 0: no Inertial)
  Eigen::Isometry3d X_LI = Eigen::Isometry3d::Identity();  // inertial frame in the link frame
  Eigen::Matrix3d I_I = Eigen::Matrix3d::Zero();           // [kg m²] about the COM, in frame I
};

enum class GeometryType { box, cylinder, sphere, mesh };

struct Geometry {
  GeometryType type = GeometryType::box;
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();  // full extents along x, y, z [m]
  double radius_m = 0.0;                                 // sphere, cylinder [m]
  double length_m = 0.0;                                 // cylinder, along z [m]
  std::filesystem::path mesh_path;                       // absolute, existing file (mesh only)
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();  // per axis, > 0 (mesh only)
};

struct Collision {
  Eigen::Isometry3d X_LG = Eigen::Isometry3d::Identity();  // geometry frame in the link frame
  Geometry geometry;
};

// A <visual> element: drawn by the replay (docs/replay.md), never simulated. Its geometry is
// checked like a collision's, except that a mesh file that cannot be found is kept with an empty
// mesh_path and its file name in missing_mesh (published URDFs often ship visual meshes apart);
// the replay then draws the link's collision geometry and says so.
struct Visual {
  Eigen::Isometry3d X_LG = Eigen::Isometry3d::Identity();  // geometry frame in the link frame
  Geometry geometry;
  std::string missing_mesh;             // the <mesh filename> that was not found, else ""
  std::optional<Eigen::Vector4d> rgba;  // <material><color rgba> (0..1), own or by name
};

struct Link {
  std::string name;
  std::optional<Inertial> inertial;  // empty: massless (no <inertial>, or mass 0)
  // The declared <inertial><origin> (frame I in the link frame L) whenever the link has an
  // <inertial> element, including one with mass 0 (then `inertial` is empty and this is all that
  // is kept of it); equal to inertial->X_LI when the link has mass, empty without <inertial>.
  // PyBullet-style files put a propeller's hub in its massless prop link's inertial origin.
  std::optional<Eigen::Isometry3d> inertial_origin_L;
  std::vector<Collision> collisions;
  std::vector<Visual> visuals;
  int parent_joint = -1;  // index into UrdfModel::joints; -1 for the root
  std::vector<int> child_joints;
};

enum class JointType { revolute, continuous, prismatic, fixed };

// "revolute", "continuous", "prismatic", "fixed".
std::string_view to_string(JointType type);

struct JointLimits {
  // Position limits exist for revolute and prismatic joints only. A URDF without <limit>, or with
  // lower == upper == 0, gives has_position_limits = false (urdfdom reports 0, 0 in that case).
  bool has_position_limits = false;
  double lower = 0.0;     // [rad] or [m]
  double upper = 0.0;     // [rad] or [m], >= lower
  double effort = 0.0;    // [N m] or [N]; 0 when not given (URDF: no limit declared)
  double velocity = 0.0;  // [rad/s] or [m/s]; 0 when not given
};

struct Joint {
  std::string name;
  JointType type = JointType::fixed;
  int parent_link = -1;                                    // index into UrdfModel::links
  int child_link = -1;                                     // == own index + 1
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  // joint frame in the parent link frame
  Eigen::Vector3d axis_J = Eigen::Vector3d::UnitX();       // unit axis in the joint frame
  JointLimits limits;
  double damping = 0.0;   // viscous [N m s/rad] or [N s/m], >= 0
  double friction = 0.0;  // Coulomb [N m] or [N], >= 0

  bool moving() const { return type != JointType::fixed; }
};

struct UrdfModel {
  std::string name;                   // <robot name="...">
  std::filesystem::path source_path;  // the file it came from (or the name given for a string)
  std::vector<Link> links;            // links[0] is the root; depth-first order
  std::vector<Joint> joints;          // joints[j].child_link == j + 1

  int link_count() const { return static_cast<int>(links.size()); }
  int joint_count() const { return static_cast<int>(joints.size()); }
  // Index of the named link/joint, or -1 when there is none.
  int find_link(std::string_view link_name) const;
  int find_joint(std::string_view joint_name) const;
  // Same, but throws ModelError naming the file and the missing name.
  int link_index(std::string_view link_name) const;
  int joint_index(std::string_view joint_name) const;
};

// Reads and validates a URDF file. Throws ModelError.
UrdfModel parse_urdf_file(const std::filesystem::path& urdf_path);

// Validates URDF text. `source_path` is used in messages and as the base for relative mesh paths
// and package:// look-ups (its parent directory), as if the text had been read from that file.
UrdfModel parse_urdf_string(const std::string& urdf_xml, const std::filesystem::path& source_path);

// Resolves a URDF mesh file name against the URDF file `urdf_path`:
//   - "package://pkg/rest", looked for in order
//     1. for each directory D from the URDF's own directory up to the filesystem root (nearest
//        first), the first existing file among
//          (a) D/rest       when D's name is pkg or D/package.xml declares <name>pkg</name>,
//          (b) D/pkg/rest;
//        then the first existing D/rest over the same ancestors (so a repository checked out
//        under any directory name still finds package://<repo>/meshes/x.stl);
//     2. each folder E of ROS_PACKAGE_PATH (colon-separated), as ROS 1's rospack crawls it: E
//        itself when its name is pkg or its package.xml declares pkg, otherwise the shallowest
//        folder below E (breadth-first, at most 6 levels; hidden folders, folders with a
//        CATKIN_IGNORE file and other packages — folders with a package.xml — are not entered)
//        whose name is pkg or whose package.xml declares pkg: P/rest in that package folder P;
//     3. each prefix P of AMENT_PREFIX_PATH (colon-separated): P/share/pkg/rest;
//   - "file:///abs/path" and absolute paths: used as they are;
//   - relative paths: relative to the URDF's directory.
struct MeshLookup {
  // The absolute, lexically normalized path of the existing file, or empty when none matched.
  std::optional<std::filesystem::path> path;
  // Where the file was looked for, for a message, e.g. "in the folders above the URDF: /a/pkg,
  // /a, /pkg, /; ROS_PACKAGE_PATH is not set; AMENT_PREFIX_PATH is not set".
  std::string searched;
};
MeshLookup look_up_mesh(std::string_view mesh_filename, const std::filesystem::path& urdf_path);
// look_up_mesh(...).path.
std::optional<std::filesystem::path> resolve_mesh_path(std::string_view mesh_filename,
                                                       const std::filesystem::path& urdf_path);

}  // namespace aerowrench::sim
