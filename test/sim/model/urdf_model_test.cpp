// Tests of the URDF reader: the shipped models parse with the numbering the simulator relies
// on, and every kind of bad URDF is rejected with a ModelError whose message names the file, the
// link or joint, and what is wrong. Each bad case is a small inline URDF written to a temporary
// directory, so that the message can be checked for the real file path.

#include "sim/model/urdf_model.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <string>

#include "sim/model/model_error.hpp"

namespace aerowrench::sim {
namespace {

namespace fs = std::filesystem;

const fs::path kUrdfDir = fs::path(AEROWRENCH_SOURCE_DIR) / "urdf";

// A scratch directory for the bad files of one test, removed afterwards.
class BadUrdf : public testing::Test {
 protected:
  void SetUp() override {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    directory_ = fs::temp_directory_path() /
                 ("aerowrench_bad_urdf_" + std::to_string(::getpid()) + "_" + info->name());
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path path = directory_ / name;
    std::ofstream(path) << text;
    return path;
  }

  // Writes `body` as <robot name="bad">body</robot> into `name`, parses it, and checks that a
  // ModelError names the file and contains every fragment.
  void expect_rejected(const std::string& name, const std::string& body,
                       std::initializer_list<std::string> fragments) const {
    const fs::path path =
        write(name, "<?xml version=\"1.0\"?>\n<robot name=\"bad\">\n" + body + "</robot>\n");
    try {
      parse_urdf_file(path);
      ADD_FAILURE() << name << ": accepted";
    } catch (const ModelError& error) {
      const std::string message = error.what();
      EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u)
          << "\"" << message << "\" does not start with the file";
      for (const std::string& fragment : fragments) {
        EXPECT_NE(message.find(fragment), std::string::npos)
            << "\"" << message << "\" does not contain \"" << fragment << "\"";
      }
    }
  }

  fs::path directory_;
};

std::string inertial(const std::string& mass = "0.5", const std::string& ixx = "0.001",
                     const std::string& iyy = "0.001", const std::string& izz = "0.001",
                     const std::string& xyz = "0 0 0") {
  return "<inertial><origin xyz=\"" + xyz + "\" rpy=\"0 0 0\"/><mass value=\"" + mass +
         "\"/><inertia ixx=\"" + ixx + "\" ixy=\"0\" ixz=\"0\" iyy=\"" + iyy +
         "\" iyz=\"0\" izz=\"" + izz + "\"/></inertial>";
}

std::string link(const std::string& name, const std::string& inside = inertial()) {
  return "<link name=\"" + name + "\">" + inside + "</link>\n";
}

std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& inside = "") {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/>" + inside + "</joint>\n";
}

const std::string kAxisAndLimit =
    "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>";

// ---- The shipped models -------------------------------------------------------------------

TEST(UrdfModel, ShippedModelsParseDepthFirstWithJointsNumberedByChild) {
  for (const char* name : {"pelican", "pelican_pendulum", "pelican_arm", "pelican_arm_pendulum"}) {
    SCOPED_TRACE(name);
    const UrdfModel model = parse_urdf_file(kUrdfDir / (std::string(name) + ".urdf"));
    EXPECT_EQ(model.name, name);
    EXPECT_EQ(model.links.front().name, "base_link");
    ASSERT_EQ(model.joint_count(), model.link_count() - 1);
    for (int j = 0; j < model.joint_count(); ++j) {
      EXPECT_EQ(model.joints[j].child_link, j + 1);
      EXPECT_LT(model.joints[j].parent_link, model.joints[j].child_link);
      EXPECT_EQ(model.links[j + 1].parent_joint, j);
    }
    for (const Link& l : model.links) {
      for (const Collision& c : l.collisions) {
        if (c.geometry.type == GeometryType::mesh) {
          EXPECT_TRUE(c.geometry.mesh_path.is_absolute());
          EXPECT_TRUE(fs::is_regular_file(c.geometry.mesh_path)) << c.geometry.mesh_path;
        }
      }
    }
  }
}

TEST(UrdfModel, ReadsLimitsDynamicsAndNonDiagonalInertia) {
  const UrdfModel model =
      parse_urdf_file(fs::path(AEROWRENCH_SOURCE_DIR) / "test/sim/data/crosscheck_tree.urdf");
  const Joint& j2 = model.joints[model.joint_index("j2")];
  EXPECT_EQ(j2.type, JointType::prismatic);
  EXPECT_TRUE(j2.limits.has_position_limits);
  EXPECT_EQ(j2.limits.lower, -0.5);
  EXPECT_EQ(j2.limits.upper, 0.5);
  EXPECT_EQ(j2.limits.effort, 10.0);
  EXPECT_EQ(j2.limits.velocity, 5.0);
  EXPECT_NEAR(j2.axis_J.norm(), 1.0, 1e-15);
  EXPECT_NEAR(j2.axis_J.x(), 0.8, 1e-15);
  const Inertial& base = *model.links[0].inertial;
  EXPECT_EQ(base.I_I(0, 1), 0.00149579364);
  EXPECT_EQ(base.I_I(1, 0), 0.00149579364);
  EXPECT_EQ(base.I_I(1, 2), -0.00551811763);
}

// ---- Massless links ---------------------------------------------------------------------------

// A PyBullet-style quadrotor (cf2x conventions): the massless prop links load, keep their
// inertial origins (the propeller hubs), and add nothing to the mass.
TEST(UrdfModel, MasslessPropLinksKeepTheirInertialOrigins) {
  const UrdfModel model = parse_urdf_file(fs::path(AEROWRENCH_SOURCE_DIR) /
                                          "test/sim/data/quadrotor_massless_props.urdf");
  ASSERT_EQ(model.link_count(), 6);
  const Link& base = model.links[0];
  ASSERT_TRUE(base.inertial);
  EXPECT_EQ(base.inertial->mass_kg, 0.032);
  ASSERT_TRUE(base.inertial_origin_L);
  EXPECT_TRUE(base.inertial_origin_L->isApprox(base.inertial->X_LI, 0.0));
  const Eigen::Vector3d hubs[] = {{0.031, -0.031, 0.005},
                                  {-0.031, -0.031, 0.005},
                                  {-0.031, 0.031, 0.005},
                                  {0.031, 0.031, 0.005}};
  for (int p = 0; p < 4; ++p) {
    const Link& prop = model.links[model.link_index("prop" + std::to_string(p) + "_link")];
    EXPECT_FALSE(prop.inertial) << prop.name;
    ASSERT_TRUE(prop.inertial_origin_L) << prop.name;
    EXPECT_EQ(prop.inertial_origin_L->translation(), hubs[p]) << prop.name;
    EXPECT_TRUE(prop.inertial_origin_L->linear().isIdentity(0.0)) << prop.name;
    EXPECT_FALSE(model.joints[prop.parent_joint].moving()) << prop.name;
  }
  const Link& marker = model.links[model.link_index("center_of_mass_link")];
  EXPECT_FALSE(marker.inertial);
  EXPECT_TRUE(marker.inertial_origin_L);
}

TEST(UrdfModel, ShippedModelsKeepTheInertialOriginOfEveryInertial) {
  for (const char* name : {"pelican", "pelican_pendulum", "pelican_arm", "pelican_arm_pendulum"}) {
    SCOPED_TRACE(name);
    const UrdfModel model = parse_urdf_file(kUrdfDir / (std::string(name) + ".urdf"));
    for (const Link& l : model.links) {
      ASSERT_EQ(l.inertial.has_value(), l.inertial_origin_L.has_value()) << l.name;
      if (l.inertial) {
        EXPECT_TRUE(l.inertial_origin_L->isApprox(l.inertial->X_LI, 0.0)) << l.name;
      }
    }
  }
}

// A mass-0 root (bolted-down arms), a massless flange on a fixed joint with a hand below it.
TEST(UrdfModel, MasslessRootAndFlangeLoad) {
  const UrdfModel model =
      parse_urdf_file(fs::path(AEROWRENCH_SOURCE_DIR) / "test/sim/data/arm_massless_flange.urdf");
  EXPECT_FALSE(model.links[0].inertial);
  EXPECT_TRUE(model.links[0].inertial_origin_L);
  EXPECT_FALSE(model.links[model.link_index("flange")].inertial);
  EXPECT_TRUE(model.links[model.link_index("hand")].inertial);
}

// The middle link of a universal joint (two revolute joints with crossed axes) may be massless:
// the link below resists both joints.
TEST_F(BadUrdf, MasslessMiddleLinkOfAUniversalJointLoads) {
  const fs::path path =
      write("universal.urdf",
            "<robot name=\"u\">" + link("base") + link("cross", inertial("0", "0", "0", "0")) +
                link("bob", inertial("0.5", "0.001", "0.002", "0.0015", "0 0 -0.2")) +
                joint("roll", "continuous", "base", "cross", "<axis xyz=\"1 0 0\"/>") +
                joint("pitch", "continuous", "cross", "bob", "<axis xyz=\"0 1 0\"/>") + "</robot>");
  const UrdfModel model = parse_urdf_file(path);
  EXPECT_FALSE(model.links[model.link_index("cross")].inertial);
}

// ---- Bad URDFs: one test per case ------------------------------------------------------------

TEST_F(BadUrdf, AFileOverSixteenMebibytesIsRefusedBeforeItIsRead) {
  const std::string body = "<link name=\"base\">" + inertial() + "</link>\n<!-- " +
                           std::string(std::size_t{16} << 20, 'x') + " -->\n";
  expect_rejected("huge.urdf", body,
                  {"cannot open the file: it is ",
                   " bytes: more than the 16777216 bytes (16 MiB) a "
                   "URDF file may have"});
}

TEST_F(BadUrdf, PlanarJoint) {
  expect_rejected(
      "planar.urdf",
      link("base") + link("slider") + joint("slide", "planar", "base", "slider", kAxisAndLimit),
      {"joint 'slide'", "planar", "not supported"});
}

TEST_F(BadUrdf, FloatingChildJoint) {
  expect_rejected("floating.urdf",
                  link("base") + link("free") + joint("loose", "floating", "base", "free"),
                  {"joint 'loose'", "floating", "not supported"});
}

TEST_F(BadUrdf, SeveralRoots) {
  expect_rejected("two_roots.urdf", link("base") + link("a") + link("island"),
                  {"several root links", "'a'", "'base'", "'island'"});
}

TEST_F(BadUrdf, Cycle) {
  // base -> a -> b -> a: b is a's parent and a is b's parent.
  expect_rejected("cycle.urdf",
                  link("base") + link("a") + link("b") +
                      joint("base_a", "revolute", "base", "a", kAxisAndLimit) +
                      joint("a_b", "revolute", "a", "b", kAxisAndLimit) +
                      joint("b_a", "revolute", "b", "a", kAxisAndLimit),
                  {"link 'a'", "child of two joints", "'base_a'", "'b_a'"});
}

TEST_F(BadUrdf, CycleWithoutRoot) {
  expect_rejected("ring.urdf",
                  link("a") + link("b") + joint("a_b", "revolute", "a", "b", kAxisAndLimit) +
                      joint("b_a", "revolute", "b", "a", kAxisAndLimit),
                  {"no root link", "cycle"});
}

TEST_F(BadUrdf, MissingParentLink) {
  expect_rejected(
      "no_parent.urdf",
      link("base") + link("arm") + joint("elbow", "revolute", "ghost", "arm", kAxisAndLimit),
      {"joint 'elbow'", "parent link 'ghost'", "does not exist"});
}

TEST_F(BadUrdf, MissingChildLink) {
  expect_rejected("no_child.urdf",
                  link("base") + joint("elbow", "revolute", "base", "ghost", kAxisAndLimit),
                  {"joint 'elbow'", "child link 'ghost'", "does not exist"});
}

TEST_F(BadUrdf, MovingLinkWithoutInertial) {
  expect_rejected(
      "massless.urdf",
      link("base") + link("arm", "") + joint("elbow", "revolute", "base", "arm", kAxisAndLimit),
      {"link 'arm'", "joint 'elbow'", "no <inertial>"});
}

TEST_F(BadUrdf, MovingLinkWithZeroMass) {
  expect_rejected("zero_mass.urdf",
                  link("base") + link("arm", inertial("0")) +
                      joint("elbow", "revolute", "base", "arm", kAxisAndLimit),
                  {"link 'arm' (mass 0) on revolute joint 'elbow'",
                   "massless link would move freely: give it an <inertial> or make the joint "
                   "fixed"});
}

TEST_F(BadUrdf, NegativeMass) {
  expect_rejected("negative_mass.urdf", link("base", inertial("-0.2")),
                  {"link 'base'", "inertial mass = -0.2", "expected a finite value >= 0"});
}

TEST_F(BadUrdf, NoMassAtAll) {
  expect_rejected("no_mass.urdf",
                  link("base", inertial("0", "0", "0", "0")) + link("frame", "") +
                      joint("weld", "fixed", "base", "frame"),
                  {"no link has mass"});
}

// A Franka-style tool link: mass 0 on a revolute joint, nothing below it.
TEST_F(BadUrdf, MasslessToolOnARevoluteJoint) {
  expect_rejected("massless_tool.urdf",
                  link("base") + link("wrist") + link("tool", inertial("0", "0", "0", "0")) +
                      joint("base_wrist", "revolute", "base", "wrist", kAxisAndLimit) +
                      joint("tool_roll", "revolute", "wrist", "tool", kAxisAndLimit),
                  {"link 'tool' (mass 0) on revolute joint 'tool_roll'",
                   "massless link would move freely: give it an <inertial> or make the joint "
                   "fixed"});
}

// The moving link has massless links fixed below it: the whole subtree is massless.
TEST_F(BadUrdf, MasslessSubtreeOnAPrismaticJoint) {
  expect_rejected("massless_subtree.urdf",
                  link("base") + link("slider", "") + link("marker", inertial("0")) +
                      joint("slide", "prismatic", "base", "slider", kAxisAndLimit) +
                      joint("mark", "fixed", "slider", "marker"),
                  {"link 'slider' (no <inertial>) on prismatic joint 'slide'",
                   "with no mass in the links below it", "massless link would move freely"});
}

// Two revolute joints about the same axis with a massless link between them: the mass below
// does not resist the first joint's motion (Bullet would lock it).
TEST_F(BadUrdf, MasslessLinkBetweenCoaxialJoints) {
  expect_rejected("coaxial.urdf",
                  link("base") + link("middle", inertial("0")) +
                      link("arm", inertial("0.5", "0.001", "0.001", "0.001", "0.1 0 0")) +
                      joint("first", "continuous", "base", "middle",
                            "<origin xyz=\"0 0 0.1\"/><axis xyz=\"0 0 1\"/>") +
                      joint("second", "continuous", "middle", "arm", "<axis xyz=\"0 0 2\"/>"),
                  {"link 'middle' (mass 0) on continuous joint 'first'",
                   "does not resist this joint's motion", "massless link would move freely"});
}

TEST_F(BadUrdf, InertiaBreaksTheTriangleInequality) {
  // 1 + 1 < 3: no rigid body has these principal moments.
  expect_rejected("triangle.urdf",
                  link("base") + link("arm", inertial("0.5", "0.001", "0.001", "0.003")) +
                      joint("elbow", "revolute", "base", "arm", kAxisAndLimit),
                  {"link 'arm'", "triangle inequality", "principal moments"});
}

TEST_F(BadUrdf, InertiaNotPositiveDefinite) {
  expect_rejected("indefinite.urdf",
                  link("base") + link("arm", inertial("0.5", "0.001", "-0.001", "0.001")) +
                      joint("elbow", "revolute", "base", "arm", kAxisAndLimit),
                  {"link 'arm'", "not positive definite", "principal moments"});
}

TEST_F(BadUrdf, MissingMeshFile) {
  expect_rejected(
      "missing_mesh.urdf",
      link("base", inertial() + "<collision><geometry><mesh filename=\"meshes/none.stl\"/>"
                                "</geometry></collision>"),
      {"link 'base'", "collision mesh 'meshes/none.stl'", "not found"});
}

TEST_F(BadUrdf, AVisualWithANonPositiveSizeIsRejected) {
  expect_rejected("visual_box.urdf",
                  link("base", inertial() + "<visual><geometry><box size=\"0.1 0 0.1\"/>"
                                            "</geometry></visual>"),
                  {"link 'base'", "visual box size y"});
}

// Published URDFs name visual meshes (often .dae in a ROS package) that are not always shipped
// beside them; they do not take part in the simulation, so the file loads, and the visual keeps
// the file's name for the replay to report. Colours: a link's own <material><color>, or a
// material defined once at the top of the file and named by the link.
TEST_F(BadUrdf, VisualsKeepTheirColourAndAMissingMeshIsKeptByName) {
  const fs::path path = write(
      "visuals.urdf",
      "<?xml version=\"1.0\"?>\n<robot name=\"v\">\n"
      "<material name=\"red\"><color rgba=\"0.9 0.1 0.1 1\"/></material>\n" +
          link("base", inertial() +
                           "<visual><origin xyz=\"0 0 0.05\" rpy=\"0 0 0\"/>"
                           "<geometry><box size=\"0.1 0.2 0.3\"/></geometry>"
                           "<material name=\"red\"/></visual>"
                           "<visual><geometry><mesh filename=\"package://nowhere_pkg/base.dae\"/>"
                           "</geometry><material name=\"own\"><color rgba=\"0 0 1 0.5\"/>"
                           "</material></visual>") +
          "</robot>\n");
  const UrdfModel model = parse_urdf_file(path);
  const std::vector<Visual>& visuals = model.links.at(0).visuals;
  ASSERT_EQ(visuals.size(), 2u);
  EXPECT_EQ(visuals[0].geometry.type, GeometryType::box);
  EXPECT_TRUE(visuals[0].geometry.box_size_m.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  EXPECT_NEAR(visuals[0].X_LG.translation().z(), 0.05, 1e-12);
  ASSERT_TRUE(visuals[0].rgba.has_value());
  EXPECT_NEAR((*visuals[0].rgba)[0], 0.9, 1e-6);
  EXPECT_NEAR((*visuals[0].rgba)[1], 0.1, 1e-6);
  EXPECT_TRUE(visuals[0].missing_mesh.empty());
  EXPECT_EQ(visuals[1].geometry.type, GeometryType::mesh);
  EXPECT_EQ(visuals[1].missing_mesh, "package://nowhere_pkg/base.dae");
  EXPECT_TRUE(visuals[1].geometry.mesh_path.empty());
  ASSERT_TRUE(visuals[1].rgba.has_value());
  EXPECT_NEAR((*visuals[1].rgba)[2], 1.0, 1e-6);
  EXPECT_NEAR((*visuals[1].rgba)[3], 0.5, 1e-6);
  EXPECT_TRUE(model.links.at(0).collisions.empty());
}

TEST_F(BadUrdf, NanInAJointOrigin) {
  expect_rejected("nan_origin.urdf",
                  link("base") + link("arm") +
                      joint("elbow", "revolute", "base", "arm",
                            "<origin xyz=\"0 nan 0\" rpy=\"0 0 0\"/>" + kAxisAndLimit),
                  {"joint 'elbow'", "origin", "'0 nan 0'", "not a finite number"});
}

TEST_F(BadUrdf, NanInAMass) {
  expect_rejected("nan_mass.urdf", link("base", inertial("NaN")),
                  {"link 'base'", "mass", "'NaN'", "not a finite number"});
}

TEST_F(BadUrdf, NanInAnInertia) {
  expect_rejected("nan_inertia.urdf", link("base", inertial("0.5", "0.001", "nan")),
                  {"link 'base'", "inertia", "iyy = 'nan'", "not a finite number"});
}

TEST_F(BadUrdf, InfinityInAnAxis) {
  expect_rejected("inf_axis.urdf",
                  link("base") + link("arm") +
                      joint("elbow", "revolute", "base", "arm",
                            "<axis xyz=\"0 inf 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" "
                            "velocity=\"1\"/>"),
                  {"joint 'elbow'", "axis", "'0 inf 1'", "not a finite number"});
}

TEST_F(BadUrdf, NanInALimit) {
  expect_rejected("nan_limit.urdf",
                  link("base") + link("arm") +
                      joint("elbow", "revolute", "base", "arm",
                            "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"nan\" effort=\"1\" "
                            "velocity=\"1\"/>"),
                  {"joint 'elbow'", "limit", "upper = 'nan'", "not a finite number"});
}

TEST_F(BadUrdf, NanInACollisionGeometry) {
  expect_rejected(
      "nan_geometry.urdf",
      link("base", inertial() + "<collision><geometry><box size=\"0.1 -nan 0.1\"/></geometry>"
                                "</collision>"),
      {"link 'base'", "box", "size = '0.1 -nan 0.1'", "not a finite number"});
}

TEST_F(BadUrdf, NanInDynamics) {
  expect_rejected("nan_dynamics.urdf",
                  link("base") + link("arm") +
                      joint("elbow", "revolute", "base", "arm",
                            kAxisAndLimit + "<dynamics damping=\"nan\" friction=\"0\"/>"),
                  {"joint 'elbow'", "dynamics", "damping = 'nan'", "not a finite number"});
}

TEST_F(BadUrdf, ZeroAxis) {
  expect_rejected("zero_axis.urdf",
                  link("base") + link("arm") +
                      joint("elbow", "revolute", "base", "arm",
                            "<axis xyz=\"0 0 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" "
                            "velocity=\"1\"/>"),
                  {"joint 'elbow'", "axis", "zero"});
}

TEST_F(BadUrdf, LowerLimitAboveUpper) {
  expect_rejected("inverted_limits.urdf",
                  link("base") + link("arm") +
                      joint("elbow", "revolute", "base", "arm",
                            "<axis xyz=\"0 0 1\"/><limit lower=\"1\" upper=\"-1\" effort=\"1\" "
                            "velocity=\"1\"/>"),
                  {"joint 'elbow'", "lower = 1", "upper = -1"});
}

TEST_F(BadUrdf, NotXml) {
  expect_rejected("garbage.urdf", "<link name=\"base\"", {"not a valid URDF"});
}

TEST_F(BadUrdf, MalformedXmlNamesTheLine) {
  // Line 1 is the declaration, line 2 <robot>, lines 3 and 4 links, line 5 the misspelt end tag.
  expect_rejected("malformed.urdf", link("base") + "<link name=\"arm\">\n</lnk>\n",
                  {"not a valid URDF: XML parse error at line 5"});
}

TEST_F(BadUrdf, TruncatedFileIsAnXmlErrorNotSeveralRoots) {
  const std::string whole = "<?xml version=\"1.0\"?>\n<robot name=\"cut\">\n" + link("base") +
                            link("arm") + joint("elbow", "revolute", "base", "arm", kAxisAndLimit) +
                            "</robot>\n";
  const fs::path path = write("truncated.urdf", whole.substr(0, whole.find("<joint") + 30));
  try {
    parse_urdf_file(path);
    ADD_FAILURE() << "accepted";
  } catch (const ModelError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind(path.string() + ": not a valid URDF: XML parse error at line 5", 0), 0u)
        << message;
    EXPECT_NE(message.find("(the end of the file: is it truncated?)"), std::string::npos)
        << message;
  }
}

// ---- xacro ----------------------------------------------------------------------------------

// Parses `text` as file `name` and checks the xacro message, with `evidence` in it.
void expect_xacro(const fs::path& path, const std::string& command, const std::string& evidence) {
  try {
    parse_urdf_file(path);
    ADD_FAILURE() << path << ": accepted";
  } catch (const ModelError& error) {
    const std::string message = error.what();
    EXPECT_EQ(
        message.rfind(
            path.string() + ": is a xacro file: expand it first, e.g. `" + command + "` (", 0),
        0u)
        << message;
    EXPECT_NE(message.find(evidence), std::string::npos) << message;
  }
}

TEST_F(BadUrdf, XacroFilesAreRefusedWithTheCommandThatExpandsThem) {
  const std::string header = "<?xml version=\"1.0\"?>\n<!-- ${in a comment: not counted} -->\n";
  const std::string xacro_namespace =
      "<robot name=\"x\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n";
  const std::string property = "<xacro:property name=\"r\" value=\"0.1\"/>\n";
  const std::string sphere = "<link name=\"base\">" + inertial() +
                             "<collision><geometry><sphere radius=\"${r * 2}\"/></geometry>"
                             "</collision></link>\n</robot>\n";
  // By content: the first substitution and its line come first.
  expect_xacro(write("robot.urdf", header + xacro_namespace + property + sphere),
               "xacro robot.urdf > robot_expanded.urdf",
               "line 5: unexpanded substitution '${r * 2}'");
  // $(find pkg) in a mesh file name, in a file without the xacro namespace.
  expect_xacro(write("arm.urdf", header + "<robot name=\"x\">\n<link name=\"base\">" + inertial() +
                                     "<collision><geometry><mesh filename=\"$(find arm)/m.stl\"/>"
                                     "</geometry></collision></link>\n</robot>\n"),
               "xacro arm.urdf > arm_expanded.urdf",
               "line 4: unexpanded substitution '$(find arm)'");
  // The namespace or an element alone.
  expect_xacro(write("ns.urdf", header + xacro_namespace + link("base") + "</robot>\n"),
               "xacro ns.urdf > ns_expanded.urdf",
               "line 3: it declares the xacro namespace (xmlns:xacro)");
  expect_xacro(write("element.urdf",
                     header + "<robot name=\"x\">\n" + property + link("base") + "</robot>\n"),
               "xacro element.urdf > element_expanded.urdf", "line 4: element <xacro:property>");
  // By name, even when the content is plain URDF.
  expect_xacro(
      write("quad.urdf.xacro", header + "<robot name=\"x\">\n" + link("base") + "</robot>\n"),
      "xacro quad.urdf.xacro > quad.urdf", "its name ends in .xacro");
}

TEST_F(BadUrdf, UnreadableFile) {
  const fs::path path = directory_ / "absent.urdf";
  try {
    parse_urdf_file(path);
    ADD_FAILURE() << "accepted";
  } catch (const ModelError& error) {
    EXPECT_EQ(std::string(error.what()),
              path.string() + ": cannot open the file: it does not exist");
  }
}

// ---- Mesh paths -----------------------------------------------------------------------------

TEST_F(BadUrdf, MeshPathsResolvePackageRelativeAndAbsolute) {
  fs::create_directories(directory_ / "my_robot" / "meshes");
  fs::create_directories(directory_ / "my_robot" / "urdf");
  const fs::path mesh = directory_ / "my_robot" / "meshes" / "part.stl";
  std::ofstream(mesh) << "solid x\nendsolid x\n";
  const fs::path urdf = directory_ / "my_robot" / "urdf" / "robot.urdf";
  EXPECT_EQ(resolve_mesh_path("package://my_robot/meshes/part.stl", urdf), mesh);
  EXPECT_EQ(resolve_mesh_path("../meshes/part.stl", urdf), mesh);
  EXPECT_EQ(resolve_mesh_path(mesh.string(), urdf), mesh);
  EXPECT_EQ(resolve_mesh_path("file://" + mesh.string(), urdf), mesh);
  EXPECT_FALSE(resolve_mesh_path("package://my_robot/meshes/other.stl", urdf));
  // A package.xml names the package whatever its directory is called.
  fs::rename(directory_ / "my_robot", directory_ / "checkout");
  std::ofstream(directory_ / "checkout" / "package.xml")
      << "<package format=\"3\"><name>my_robot</name></package>\n";
  EXPECT_EQ(resolve_mesh_path("package://my_robot/meshes/part.stl",
                              directory_ / "checkout" / "urdf" / "robot.urdf"),
            directory_ / "checkout" / "meshes" / "part.stl");
}

// Sets (or, with nullptr, unsets) an environment variable for the life of the object.
class ScopedEnvironment {
 public:
  ScopedEnvironment(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value != nullptr) {
      ::setenv(name, value, 1);
    } else {
      ::unsetenv(name);
    }
  }
  ~ScopedEnvironment() {
    if (old_) {
      ::setenv(name_, old_->c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }
  ScopedEnvironment(const ScopedEnvironment&) = delete;
  ScopedEnvironment& operator=(const ScopedEnvironment&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

class PackagePaths : public BadUrdf {
 protected:
  // An empty file at directory_/relative, its folders created.
  fs::path touch(const fs::path& relative) const {
    const fs::path path = directory_ / relative;
    fs::create_directories(path.parent_path());
    std::ofstream(path) << "solid x\nendsolid x\n";
    return path;
  }
  void package_xml(const fs::path& folder, const std::string& name) const {
    fs::create_directories(directory_ / folder);
    std::ofstream(directory_ / folder / "package.xml")
        << "<package format=\"3\"><name>" << name << "</name></package>\n";
  }
  // A URDF in a folder that has no package above it.
  fs::path urdf() const {
    fs::create_directories(directory_ / "robots");
    return directory_ / "robots" / "arm.urdf";
  }
};

TEST_F(PackagePaths, RosPackagePathFindsThePackageAsRospackDoes) {
  const ScopedEnvironment no_ament("AMENT_PREFIX_PATH", nullptr);
  // Nested two levels below an entry (a catkin workspace's src/<repository>/<package>).
  const fs::path nested = touch("ws/src/repo/ur_description/meshes/base.stl");
  // An entry that is itself the package, by its package.xml, in a folder named otherwise.
  const fs::path declared = touch("checkout_v2/meshes/hand.stl");
  package_xml("checkout_v2", "hand_description");
  // Not found: inside another package, or inside a hidden folder.
  touch("ws/src/other_pkg/inner_description/meshes/x.stl");
  package_xml("ws/src/other_pkg", "other_pkg");
  touch("ws/src/.hidden/hidden_description/meshes/x.stl");
  const std::string entries = (directory_ / "nowhere").string() +
                              "::" + (directory_ / "ws/src").string() + ":" +
                              (directory_ / "checkout_v2").string();
  const ScopedEnvironment ros("ROS_PACKAGE_PATH", entries.c_str());
  EXPECT_EQ(resolve_mesh_path("package://ur_description/meshes/base.stl", urdf()), nested);
  EXPECT_EQ(resolve_mesh_path("package://hand_description/meshes/hand.stl", urdf()), declared);
  EXPECT_FALSE(resolve_mesh_path("package://inner_description/meshes/x.stl", urdf()));
  EXPECT_FALSE(resolve_mesh_path("package://hidden_description/meshes/x.stl", urdf()));
  EXPECT_FALSE(resolve_mesh_path("package://ur_description/meshes/absent.stl", urdf()));
}

TEST_F(PackagePaths, AmentPrefixPathLooksInShare) {
  const ScopedEnvironment no_ros("ROS_PACKAGE_PATH", nullptr);
  const fs::path installed = touch("install/share/arm_description/meshes/link.stl");
  const std::string prefixes =
      (directory_ / "opt").string() + ":" + (directory_ / "install").string();
  const ScopedEnvironment ament("AMENT_PREFIX_PATH", prefixes.c_str());
  EXPECT_EQ(resolve_mesh_path("package://arm_description/meshes/link.stl", urdf()), installed);
}

// The folders above the URDF come first, then ROS_PACKAGE_PATH, then AMENT_PREFIX_PATH.
TEST_F(PackagePaths, FoldersAboveTheUrdfComeFirst) {
  const fs::path beside = touch("repo/arm_description/meshes/link.stl");
  const fs::path in_ros = touch("ws/arm_description/meshes/link.stl");
  const fs::path in_ament = touch("install/share/arm_description/meshes/link.stl");
  const std::string ros_entries = (directory_ / "ws").string();
  const std::string ament_prefixes = (directory_ / "install").string();
  const ScopedEnvironment ros("ROS_PACKAGE_PATH", ros_entries.c_str());
  const ScopedEnvironment ament("AMENT_PREFIX_PATH", ament_prefixes.c_str());
  fs::create_directories(directory_ / "repo/arm_description/urdf");
  const fs::path beside_urdf = directory_ / "repo/arm_description/urdf/arm.urdf";
  const std::string uri = "package://arm_description/meshes/link.stl";
  EXPECT_EQ(resolve_mesh_path(uri, beside_urdf), beside);
  EXPECT_EQ(resolve_mesh_path(uri, urdf()), in_ros);
  fs::remove(in_ros);
  EXPECT_EQ(resolve_mesh_path(uri, urdf()), in_ament);
}

TEST_F(PackagePaths, UnresolvedPackageUriNamesTheLinkAndEveryFolderSearched) {
  touch("ws/src/some_other_description/meshes/link.stl");
  const std::string ros_entries =
      (directory_ / "ws/src").string() + ":" + (directory_ / "absent").string();
  const std::string ament_prefixes = (directory_ / "install").string();
  const ScopedEnvironment ros("ROS_PACKAGE_PATH", ros_entries.c_str());
  const ScopedEnvironment ament("AMENT_PREFIX_PATH", ament_prefixes.c_str());
  const fs::path path = urdf();
  std::ofstream(path) << "<robot name=\"arm\">"
                      << link("base", inertial() +
                                          "<collision><geometry><mesh filename=\"package://"
                                          "arm_description/meshes/link.stl\"/></geometry>"
                                          "</collision>")
                      << "</robot>\n";
  try {
    parse_urdf_file(path);
    ADD_FAILURE() << "accepted";
  } catch (const ModelError& error) {
    const std::string message = error.what();
    for (const std::string& fragment :
         {path.string() +
              ": link 'base': collision mesh "
              "'package://arm_description/meshes/link.stl' not found; looked for "
              "'meshes/link.stl' in the folders above the URDF: " +
              (directory_ / "robots" / "arm_description").string() + ", " +
              (directory_ / "robots").string() + ", " + (directory_ / "arm_description").string() +
              ", " + directory_.string() + ", ",
          "/arm_description, /; in ROS_PACKAGE_PATH: " + (directory_ / "ws/src").string() +
              " (no package 'arm_description' in it), " + (directory_ / "absent").string() +
              " (not a folder); in AMENT_PREFIX_PATH: " +
              (directory_ / "install" / "share" / "arm_description").string(),
          std::string("; to find it, set ROS_PACKAGE_PATH to a folder that holds package "
                      "'arm_description'")}) {
      EXPECT_NE(message.find(fragment), std::string::npos)
          << "\"" << message << "\" does not contain \"" << fragment << "\"";
    }
  }
  const ScopedEnvironment no_ros("ROS_PACKAGE_PATH", nullptr);
  const ScopedEnvironment no_ament("AMENT_PREFIX_PATH", nullptr);
  const MeshLookup lookup = look_up_mesh("package://arm_description/meshes/link.stl", path);
  EXPECT_FALSE(lookup.path);
  EXPECT_NE(lookup.searched.find("; ROS_PACKAGE_PATH is not set; AMENT_PREFIX_PATH is not set"),
            std::string::npos)
      << lookup.searched;
}

}  // namespace
}  // namespace aerowrench::sim
