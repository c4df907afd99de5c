// URDF loading: the RV-M2 model against the paper's Table 1, link order, and one test per bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "sim/test/rvm2_analytic.h"
#include "sim/urdf_model.h"

namespace vsgrasp::sim {
namespace {

using test::deg;

TEST(UrdfModel, ArmJointsMatchPaperTable1) {
  const RobotModel m = load_urdf(default_urdf_path());
  struct Row {
    const char* joint;
    double lo_deg, hi_deg, speed_degps;
  };
  // Jun & Sim, Table 1
  const Row table1[] = {{"joint1_waist", -150, 150, 140},
                        {"joint2_shoulder", -30, 100, 79},
                        {"joint3_elbow", -120, 0, 140},
                        {"joint4_wrist_pitch", -200, 20, 163},
                        {"joint5_wrist_roll", -180, 180, 223}};
  const double tol = deg(0.01);
  for (const Row& r : table1) {
    const JointSpec& j = m.links[static_cast<size_t>(m.joint_link_index(r.joint))].joint;
    SCOPED_TRACE(r.joint);
    EXPECT_EQ(j.type, JointType::kRevolute);
    EXPECT_NEAR(j.lower, deg(r.lo_deg), tol);
    EXPECT_NEAR(j.upper, deg(r.hi_deg), tol);
    EXPECT_NEAR(j.velocity, deg(r.speed_degps), tol);
    EXPECT_GT(j.effort, 0);
  }
}

TEST(UrdfModel, DepthFirstFileOrderAndFrames) {
  const RobotModel m = load_urdf(default_urdf_path());
  ASSERT_EQ(m.links.size(), 10u);  // 8 bodies + tcp + camera_optical
  EXPECT_EQ(m.links[0].name, "base_link");
  EXPECT_EQ(m.links[0].parent, -1);
  for (size_t i = 1; i < m.links.size(); ++i) EXPECT_LT(m.links[i].parent, static_cast<int>(i));
  // file order, not urdfdom's alphabetical order: left finger, right finger, tcp, camera
  EXPECT_LT(m.link_index("finger_left_link"), m.link_index("finger_right_link"));
  EXPECT_LT(m.link_index("finger_right_link"), m.link_index("tcp"));
  EXPECT_LT(m.link_index("tcp"), m.link_index("camera_optical"));
  EXPECT_TRUE(m.links[static_cast<size_t>(m.link_index("tcp"))].is_frame());
  EXPECT_TRUE(m.links[static_cast<size_t>(m.link_index("camera_optical"))].is_frame());
  EXPECT_FALSE(m.links[static_cast<size_t>(m.link_index("hand_link"))].is_frame());
  EXPECT_THROW(m.link_index("nope"), std::invalid_argument);
}

class BadUrdf : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("vsgrasp_sim_urdf_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const std::string p = (dir_ / name).string();
    std::ofstream(p) << text;
    return p;
  }
  // Loads and returns the UrdfError message ("" if it did not throw).
  static std::string error_of(const std::string& path) {
    try {
      load_urdf(path);
    } catch (const UrdfError& e) {
      return e.what();
    }
    return "";
  }
  static std::string link(const std::string& n) {
    return "<link name=\"" + n +
           "\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" "
           "izz=\"1\"/></inertial></link>";
  }
  static std::string joint(
      const std::string& n, const std::string& p, const std::string& c,
      const std::string& extra = "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>") {
    return "<joint name=\"" + n + "\" type=\"revolute\"><parent link=\"" + p + "\"/><child link=\"" + c +
           "\"/><axis xyz=\"0 0 1\"/>" + extra + "</joint>";
  }
  std::filesystem::path dir_;
};

TEST_F(BadUrdf, GoodTinyRobotLoads) {
  const std::string p =
      write("ok.urdf", "<robot name=\"r\">" + link("a") + link("b") + joint("j", "a", "b") + "</robot>");
  const RobotModel m = load_urdf(p);
  ASSERT_EQ(m.links.size(), 2u);
  EXPECT_EQ(m.links[1].joint.name, "j");
}

TEST_F(BadUrdf, MissingFile) {
  const std::string p = (dir_ / "does_not_exist.urdf").string();
  const std::string msg = error_of(p);
  EXPECT_NE(msg.find(p), std::string::npos) << msg;
  EXPECT_NE(msg.find("cannot open"), std::string::npos) << msg;
}

// TinyXML read past the end of a text that ends inside a multi-byte character (found by tests/fuzz/urdf)
TEST_F(BadUrdf, TextThatIsNotUtf8IsRefusedNamingTheByte) {
  const std::string good = "<robot name=\"r\">\n" + link("a") + "\n<!-- caf\xc3\xa9 -->\n</robot>\n";
  EXPECT_NO_THROW(load_urdf(write("utf8.urdf", good)));
  const std::string p = write("cut.urdf", good + "\xe7");
  const std::string msg = error_of(p);
  EXPECT_NE(msg.find("byte " + std::to_string(good.size()) + " is not valid UTF-8"), std::string::npos) << msg;
  EXPECT_NE(msg.find("line 5"), std::string::npos) << msg;
}

TEST_F(BadUrdf, MalformedXml) {
  const std::string p =
      write("bad_xml.urdf", "<robot name=\"r\">\n" + link("a") + "\n<link name=\"b\">\n</robot>");
  const std::string msg = error_of(p);
  EXPECT_NE(msg.find(p), std::string::npos) << msg;
  EXPECT_NE(msg.find("malformed XML"), std::string::npos) << msg;
  EXPECT_NE(msg.find("line"), std::string::npos) << msg;
}

TEST_F(BadUrdf, RevoluteWithoutLimit) {
  const std::string p = write("no_limit.urdf", "<robot name=\"r\">" + link("a") + link("b") +
                                                   joint("elbow", "a", "b", "") + "</robot>");
  const std::string msg = error_of(p);
  EXPECT_NE(msg.find(p), std::string::npos) << msg;
  EXPECT_NE(msg.find("'elbow'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("no <limit>"), std::string::npos) << msg;
}

TEST_F(BadUrdf, MultipleRoots) {
  const std::string p = write("two_roots.urdf", "<robot name=\"r\">" + link("a") + link("b") + link("c") +
                                                    joint("j", "a", "b") + "</robot>");
  const std::string msg = error_of(p);
  EXPECT_NE(msg.find(p), std::string::npos) << msg;
  EXPECT_NE(msg.find("not a tree"), std::string::npos) << msg;
  EXPECT_NE(msg.find("several root links"), std::string::npos) << msg;
}

TEST_F(BadUrdf, LinkWithTwoParents) {
  const std::string p =
      write("two_parents.urdf", "<robot name=\"r\">" + link("a") + link("b") + link("c") +
                                    joint("j1", "a", "c") + joint("j2", "b", "c") + "</robot>");
  const std::string msg = error_of(p);
  EXPECT_NE(msg.find(p), std::string::npos) << msg;
  EXPECT_NE(msg.find("not a tree"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'c' has two parent joints"), std::string::npos) << msg;
}

TEST_F(BadUrdf, Cycle) {
  // a is the root; b -> c -> b is a cycle not reachable from a
  const std::string p = write("cycle.urdf", "<robot name=\"r\">" + link("a") + link("b") + link("c") +
                                                joint("j1", "b", "c") + joint("j2", "c", "b") + "</robot>");
  const std::string msg = error_of(p);
  EXPECT_NE(msg.find(p), std::string::npos) << msg;
  EXPECT_NE(msg.find("cycle"), std::string::npos) << msg;
  // and a pure cycle (no root at all)
  const std::string p2 = write("cycle2.urdf", "<robot name=\"r\">" + link("b") + link("c") +
                                                  joint("j1", "b", "c") + joint("j2", "c", "b") + "</robot>");
  const std::string msg2 = error_of(p2);
  EXPECT_NE(msg2.find(p2), std::string::npos) << msg2;
  EXPECT_NE(msg2.find("cycle"), std::string::npos) << msg2;
}

TEST_F(BadUrdf, MeshGeometry) {
  const std::string p = write("mesh.urdf",
                              "<robot name=\"r\"><link name=\"a\"><collision><geometry><mesh "
                              "filename=\"a.stl\"/></geometry></collision></link></robot>");
  const std::string msg = error_of(p);
  EXPECT_NE(msg.find(p), std::string::npos) << msg;
  EXPECT_NE(msg.find("unsupported geometry <mesh>"), std::string::npos) << msg;
}

TEST_F(BadUrdf, MovingLinkWithoutInertial) {
  const std::string p = write("massless.urdf", "<robot name=\"r\">" + link("a") + "<link name=\"b\"/>" +
                                                   joint("j", "a", "b") + "</robot>");
  const std::string msg = error_of(p);
  EXPECT_NE(msg.find(p), std::string::npos) << msg;
  EXPECT_NE(msg.find("no <inertial>"), std::string::npos) << msg;
}

}  // namespace
}  // namespace vsgrasp::sim
