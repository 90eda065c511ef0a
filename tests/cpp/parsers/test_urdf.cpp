#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "ndacatch/parsers/urdf.hpp"

#include "fixtures.hpp"

using namespace ndacatch;
using ndacatch::test::message_of;

namespace {

// A minimal two-link hand, edited into malformed variants by the tests.
std::string tiny(const std::string& joint2_type = "revolute", const std::string& extra = "",
                 bool tip_sphere = true) {
  return std::string(R"(<robot name="tiny">
  <link name="palm"/>
  <link name="a"/>
  <link name="f_tip">)") +
         (tip_sphere ? R"(<collision><geometry><sphere radius="0.01"/></geometry></collision>)" : "") + R"(</link>
  <joint name="j1" type="revolute"><parent link="palm"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type=")" + joint2_type + R"("><parent link="a"/><child link="f_tip"/>
    <origin xyz="0.1 0 0"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
)" + extra + "</robot>";
}

// tiny() as an arm: the palm on a prismatic stage whose base is the root.
std::string tiny_arm() {
  return R"(<robot name="stage"><link name="base"/><link name="carriage"/>
  <joint name="slide" type="prismatic"><parent link="base"/><child link="carriage"/><axis xyz="1 0 0"/>
    <limit lower="-0.1" upper="0.1" effort="10" velocity="1"/></joint>
  <joint name="mount" type="fixed"><parent link="carriage"/><child link="palm"/></joint></robot>)";
}

}  // namespace

TEST(Urdf, ReadsASmallHand) {
  const HandModel h = load_hand_urdf_string(tiny());
  EXPECT_EQ(h.name(), "tiny");
  ASSERT_EQ(h.n_fingers(), 1);
  EXPECT_EQ(h.fingers()[0].name, "f");
  EXPECT_EQ(h.n_joints(), 2);
  EXPECT_EQ(h.joints()[0].name, "j1");
  EXPECT_EQ(h.joints()[1].name, "j2");
  EXPECT_DOUBLE_EQ(h.fingers()[0].tip_radius, 0.01);
  EXPECT_EQ(h.links()[h.fingers()[0].tip_link].name, "f_tip");
  EXPECT_TRUE(h.links()[h.joints()[1].link].axis.isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_EQ(h.n_arm_joints(), 0);
}

TEST(Urdf, ComposesAnArmAndAHand) {
  // A second finger, so that the fingers branch at the palm.
  const std::string two_fingers = tiny("revolute", R"(<link name="g_tip"><collision><geometry><sphere radius="0.01"/>
    </geometry></collision></link><joint name="j3" type="revolute"><parent link="palm"/><child link="g_tip"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)");
  const HandModel h = load_hand_urdf_string(compose_urdf(tiny_arm(), two_fingers));
  EXPECT_EQ(h.name(), "stage");
  ASSERT_EQ(h.n_arm_joints(), 1);
  EXPECT_EQ(h.arm_joints()[0].name, "slide");
  EXPECT_TRUE(h.arm_joints()[0].prismatic);
  EXPECT_EQ(h.n_fingers(), 2);
  EXPECT_EQ(h.n_joints(), 3);
  EXPECT_EQ(h.links()[h.palm_link()].name, "palm");
  EXPECT_NE(message_of([] { compose_urdf(tiny_arm(), "<notrobot/>"); })
                .find("malformed URDF: the hand URDF has no <robot> ... </robot> element"),
            std::string::npos);
}

TEST(Urdf, AMalformedHandNamesItsProblem) {
  // urdfdom itself requires a revolute joint's limits, not a continuous one's.
  std::string no_limit = tiny("continuous");
  const std::string limit = R"(<limit lower="-1" upper="1" effort="1" velocity="1"/>)";
  no_limit.erase(no_limit.rfind(limit), limit.size());  // j2's
  EXPECT_EQ(message_of([&] { load_hand_urdf_string(no_limit); }),
            "URDF joint 'j2' has no <limit>: joint limits are required");
  EXPECT_EQ(message_of([] { load_hand_urdf_string(tiny("floating")); }),
            "URDF joint 'j2' is floating: a hand or arm joint must be revolute, prismatic or fixed");
}

TEST(Urdf, DeepOrEntityLadenXmlIsRejectedBeforeParsing) {
  // 200000 nested tags would overflow TinyXML's recursive parser.
  std::string deep = "<robot name='x'>";
  for (int i = 0; i < 200000; ++i) deep += "<a x='/>'>";
  EXPECT_THROW(
      {
        try {
          load_hand_urdf_string(deep);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("nested more than"), std::string::npos) << e.what();
          throw;
        }
      },
      std::invalid_argument);
  const std::string bomb = "<?xml version='1.0'?><!DOCTYPE r [<!ENTITY a 'aaaaaaaaaa'>"
                           "<!ENTITY b '&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;'>]><robot name='&b;'/>";
  try {
    load_hand_urdf_string(bomb);
    ADD_FAILURE() << "a DOCTYPE was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("DOCTYPE"), std::string::npos) << e.what();
  }
  // Comments, processing instructions, quoted '>' and self-closing tags do not count as depth.
  std::string ok = "<?xml version='1.0'?><!-- <<<< -->" + tiny();
  for (int i = 0; i < 500; ++i) ok.insert(ok.find("<link name=\"a\"/>"), "<!-- c --><b x='>'/>");
  EXPECT_NO_THROW(load_hand_urdf_string(ok));
}

TEST(Urdf, MalformedUrdfsAreClearErrors) {
  auto message = [](const std::string& xml) {
    try {
      load_hand_urdf_string(xml);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NO_THROW(load_hand_urdf_string(tiny()));
  EXPECT_NE(message(tiny("floating")).find("must be revolute"), std::string::npos);
  EXPECT_NE(message(tiny("revolute", "", false)).find("no fingertip"), std::string::npos);
  // A joint naming a link that does not exist.
  EXPECT_NE(message(tiny("revolute", R"(<joint name="j3" type="fixed"><parent link="a"/><child link="ghost"/></joint>)"))
                .find("ghost"),
            std::string::npos);
  // A loop: f_tip gets a second parent.
  EXPECT_NE(message(tiny("revolute", R"(<joint name="j3" type="fixed"><parent link="palm"/><child link="f_tip"/></joint>)"))
                .find("twice"),
            std::string::npos);
  // urdfdom logs a bad number and carries on with 0 in its place: the loader does not.
  std::string bad_mass = tiny();
  bad_mass.replace(bad_mass.find(R"(<link name="palm"/>)"), 19,
                   R"(<link name="palm"><inertial><mass value="abc"/>)"
                   R"(<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>)");
  EXPECT_NE(message(bad_mass).find("mass [abc] is not a float"), std::string::npos) << message(bad_mass);
  // A loop away from the root: j1 hangs link a below f_tip, its own descendant. urdfdom builds
  // that; a walk from the root alone would drop a and f_tip silently.
  std::string detached = tiny("revolute", R"(<link name="b"/><joint name="j0" type="fixed"><parent link="palm"/><child link="b"/></joint>)");
  detached.replace(detached.find(R"(<parent link="palm"/><child link="a"/>)"), 21, R"(<parent link="f_tip"/>)");
  EXPECT_NE(message(detached).find("not connected to the root"), std::string::npos) << message(detached);
  // Physically impossible values: a negative mass, a negative fingertip radius, an origin
  // 1e308 m away (its kinematics would overflow to inf).
  std::string neg_mass = bad_mass;
  neg_mass.replace(neg_mass.find("abc"), 3, "-1");
  EXPECT_NE(message(neg_mass).find("negative mass"), std::string::npos) << message(neg_mass);
  // Finite but beyond any hand (Bullet's dynamics overflow on them): a mass of 1e308 kg and an
  // inertia of 1e308 kg m^2; the largest accepted values still load.
  std::string huge_mass = bad_mass;
  huge_mass.replace(huge_mass.find("abc"), 3, "1e308");
  EXPECT_NE(message(huge_mass).find("'palm' has a mass of 1e+308 kg, above 1000 kg"), std::string::npos)
      << message(huge_mass);
  std::string huge_inertia = bad_mass;
  huge_inertia.replace(huge_inertia.find("abc"), 3, "1");
  huge_inertia.replace(huge_inertia.find("ixx=\"1\""), 7, "ixx=\"1e308\"");
  EXPECT_NE(message(huge_inertia).find("inertia entry of 1e+308 kg m^2"), std::string::npos) << message(huge_inertia);
  std::string heaviest = bad_mass;
  heaviest.replace(heaviest.find("abc"), 3, "1000");
  EXPECT_NO_THROW(load_hand_urdf_string(heaviest));
  std::string neg_radius = tiny();
  neg_radius.replace(neg_radius.find("radius=\"0.01\""), 13, "radius=\"-0.01\"");
  EXPECT_NE(message(neg_radius).find("'f_tip' collision size must be positive"), std::string::npos)
      << message(neg_radius);
  std::string far = tiny();
  far.replace(far.find("xyz=\"0.1 0 0\""), 13, "xyz=\"1e308 0 0\"");
  EXPECT_NE(message(far).find("joint 'j2' origin"), std::string::npos) << message(far);
  EXPECT_NE(message("<robot name='x'><link name='a'/>").find("malformed URDF"), std::string::npos);
  EXPECT_NE(message("not xml at all").find("malformed URDF"), std::string::npos);
  EXPECT_NE(message_of([] { load_hand_urdf_file("/nonexistent.urdf"); }).find("cannot read URDF file '/nonexistent.urdf'"),
            std::string::npos);
  EXPECT_NE(message_of([] { load_hand_urdf_file("/tmp"); }).find("is a directory"), std::string::npos);
}
