// URDF values urdfdom accepts (or turns into "no inertial") that the input-limits policy refuses
// (docs/limits.md, issue 12): every number finite, shapes of positive size, limits within range.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <string>

#include "../support/temp_dir.hpp"
#include "../support/test_robots.hpp"
#include "placecover/core/error.hpp"
#include "placecover/robot/urdf_loader.hpp"

namespace placecover::robot {
namespace {

using ::testing::HasSubstr;

const char* kTwo = R"(<?xml version="1.0"?>
<robot name="two">
  <link name="base">
    <inertial><origin xyz="ORIGIN"/><mass value="MASS"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <collision><geometry><box size="BOX"/></geometry></collision></link>
  <link name="l1"><visual><geometry><sphere radius="RADIUS"/></geometry></visual></link>
  <joint name="j1" type="JTYPE"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="LOWER" upper="UPPER" effort="1" velocity="1"/></joint>
</robot>)";

struct Values {
  std::string origin = "0 0 0.1", mass = "2", box = "0.2 0.2 0.2", radius = "0.05";
  std::string lower = "-1", upper = "1", type = "revolute";
};

std::string urdf(const Values& v) {
  std::string s = kTwo;
  const auto put = [&s](const std::string& key, const std::string& value) {
    s.replace(s.find(key), key.size(), value);
  };
  put("ORIGIN", v.origin);
  put("MASS", v.mass);
  put("BOX", v.box);
  put("RADIUS", v.radius);
  put("JTYPE", v.type);
  put("LOWER", v.lower);
  put("UPPER", v.upper);
  return s;
}

std::string errorOf(const std::string& xml) {
  try {
    parseUrdf(xml, "two.urdf", ".");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(UrdfLimits, ValidValuesStillLoad) {
  EXPECT_EQ(errorOf(urdf({})), "(no error)");
  Values v;
  v.mass = "0";                // massless links are allowed (a warning elsewhere)
  v.origin = "+0.1 1e-400 0";  // a sign and an underflow are still numbers
  EXPECT_EQ(errorOf(urdf(v)), "(no error)");
  const RobotDescription d = parseUrdf(urdf({}), "two.urdf", ".");
  EXPECT_DOUBLE_EQ(d.links[0].inertial.mass, 2.0);
}

TEST(UrdfLimits, NonFiniteMassIsRefused) {
  Values v;
  v.mass = "nan";  // urdfdom: no inertial at all (the robot check reported 0 kg)
  EXPECT_EQ(errorOf(urdf(v)),
            "two.urdf: link 'base' <inertial> <mass value=\"nan\">: expected a finite number");
  v.mass = "inf";
  EXPECT_THAT(errorOf(urdf(v)), HasSubstr("<mass value=\"inf\">: expected a finite number"));
  v.mass = "1e999";
  EXPECT_THAT(errorOf(urdf(v)), HasSubstr("<mass value=\"1e999\">: expected a finite number"));
  v.mass = "-1";
  EXPECT_THAT(errorOf(urdf(v)), HasSubstr("<mass value=\"-1\">: must be >= 0"));
}

// Found by fuzz/urdf_fuzzer: urdfdom 3.0 logs its parse error for a value that is not a number
// with the value inside the printf format, so "%n" in a box size wrote through a null pointer
// (SIGSEGV in vfprintf). Such values are refused before urdfdom reads the file.
TEST(UrdfLimits, ValuesThatAreNotNumbersAreRefusedBeforeUrdfdom) {
  Values v;
  v.box = "1 %n%n%n 1";
  EXPECT_EQ(errorOf(urdf(v)),
            "two.urdf: link 'base' <collision> <geometry> <box size=\"1 %n%n%n "
            "1\">: '%n%n%n' is not a number");
  v = {};
  v.mass = "heavy";
  EXPECT_THAT(errorOf(urdf(v)), HasSubstr("<mass value=\"heavy\">: 'heavy' is not a number"));
  v = {};
  v.origin = "0 0x10 0";
  EXPECT_THAT(errorOf(urdf(v)), HasSubstr("'0x10' is not a number"));
}

// Found reading the fuzz_urdf log (an ASan warning about a "%]" that reached printf) and urdfdom:
// its messages about materials, and others, put names from the file into the printf format, so a
// <material name="%n..."> without a colour crashed the CLI (SIGSEGV in vfprintf, or glibc's
// "%n in writable segment" abort), although urdfdom then accepts the file. A file with a '%' is
// read with urdfdom's logging off.
TEST(UrdfLimits, PercentSignsInNamesNeverReachPrintf) {
  const std::string robot = R"(<robot name="two">)";
  const auto withRobotChild = [&robot](const std::string& child) {
    std::string s = urdf({});
    s.replace(s.find(robot), robot.size(), robot + child);
    return s;
  };
  EXPECT_EQ(errorOf(withRobotChild(R"(<material name="%n%n%n%n%n%n%n%n%s%s%s%s"/>)")),
            "(no error)");
  // A file urdfdom rejects: with a '%' its reason is not shown, without one it still is.
  EXPECT_EQ(errorOf(withRobotChild(R"(<link name="l%n"/><link name="l%n"/>)")),
            "two.urdf: invalid URDF: urdfdom rejected it (its reason is not shown: the file has a "
            "'%', which urdfdom's messages would read as a printf format)");
  EXPECT_THAT(errorOf(withRobotChild(R"(<link name="l2"/><link name="l2"/>)")),
              HasSubstr("invalid URDF: link 'l2' is not unique"));
}

TEST(UrdfLimits, NonFiniteInertialOriginIsRefused) {
  Values v;
  v.origin = "0 nan 0";
  EXPECT_EQ(errorOf(urdf(v)),
            "two.urdf: link 'base' <inertial> <origin xyz=\"0 nan 0\">: expected a finite number");
}

TEST(UrdfLimits, ShapeSizesMustBePositiveAndFinite) {
  Values v;
  for (const char* box : {"nan 1 1", "-1 1 1", "0 1 1"}) {
    v.box = box;
    EXPECT_THAT(errorOf(urdf(v)), HasSubstr("two.urdf: link 'base' <collision> <geometry> <box "
                                            "size=\"" +
                                            std::string(box) + "\">: "))
        << box;
  }
  v = {};
  v.radius = "-0.05";
  EXPECT_EQ(errorOf(urdf(v)),
            "two.urdf: link 'l1' <visual> <geometry> <sphere radius=\"-0.05\">: must be > 0");
}

TEST(UrdfLimits, MeshScaleMustBeFiniteAndNonZero) {
  std::string s = urdf({});
  const std::string sphere = R"(<sphere radius="0.05"/>)";
  s.replace(s.find(sphere), sphere.size(), R"(<mesh filename="m.stl" scale="nan 1 1"/>)");
  EXPECT_EQ(errorOf(s),
            "two.urdf: link 'l1' <visual> <geometry> <mesh scale=\"nan 1 1\">: expected a finite "
            "number");
}

TEST(UrdfLimits, HugeJointLimitsNameTheJoint) {
  // Before: accepted, and `reachmap build` failed with "ReachabilityMap::ReachabilityMap:
  // expected 0 direction codes, got N" (NaN qualities), naming no file.
  Values v;
  v.lower = "-1e300";
  v.upper = "1e300";
  EXPECT_EQ(errorOf(urdf(v)),
            "two.urdf: joint 'j1' <limit lower=\"-1e300\">: must be within +-10000 (rad or m; "
            "docs/limits.md)");
  v.type = "prismatic";
  v.lower = "0";
  v.upper = "inf";
  EXPECT_THAT(errorOf(urdf(v)), HasSubstr("joint 'j1' <limit upper=\"inf\">: expected a finite"));
}

TEST(UrdfLimits, UrdfAndSrdfMustBeRegularFiles) {
  testing::TempDir dir;
  EXPECT_EQ(
      [&] {
        try {
          loadUrdf("/dev/zero");
        } catch (const ParseError& e) {
          return std::string(e.what());
        }
        return std::string("(no error)");
      }(),
      "/dev/zero: not a regular file (a character device)");
  const auto fifo = dir.path() / "robot.srdf";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THROW(loadSrdfDisabledCollisions(fifo), ParseError);
  EXPECT_THROW(loadUrdf(dir.path()), ParseError);
}

TEST(RobotModelLimits, HugeJointLimitsAreRefused) {
  // A description built in code skips the URDF check; the model refuses it too (the map build
  // then met NaN qualities: "ReachabilityMap::ReachabilityMap: expected 0 direction codes").
  RobotDescription d = testing::planar2R();
  d.source = "arm.yaml";
  d.joints[0].lower = -1e300;
  d.joints[0].upper = 1e300;
  try {
    RobotModel m(std::move(d));
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()),
              "arm.yaml: joint 'j1' has limits [-1e+300, 1e+300] beyond +-10000 (rad or m; "
              "docs/limits.md)");
  }
}

// Found by fuzz/urdf_fuzzer: urdfdom accepts a joint whose parent is its child; the default tool
// search walked getParent() forever.
TEST(UrdfLimits, JointCycleIsRefused) {
  const std::string xml =
      "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j\" "
      "type=\"fixed\"><parent link=\"b\"/><child link=\"b\"/></joint></robot>";
  EXPECT_THAT(errorOf(xml), HasSubstr("the joints form a cycle through link"));
}

// Found by fuzz/urdf_fuzzer: a cycle followed by a joint urdfdom rejects; urdfdom then dropped a
// model that kept itself alive (a leak, and the error named the later joint). The cycle is now
// refused before urdfdom reads the file.
TEST(UrdfLimits, JointCycleIsRefusedBeforeUrdfdomReadsTheFile) {
  const std::string xml =
      "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>"
      "<joint name=\"j1\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>"
      "<joint name=\"j2\" type=\"fixed\"><parent link=\"b\"/><child link=\"b\"/></joint>"
      "<joint name=\"j3\" type=\"fixed\"><parent link=\"b\"/><child link=\"nowhere\"/></joint>"
      "</robot>";
  EXPECT_THAT(errorOf(xml), HasSubstr("the joints form a cycle through link 'b' (a URDF must be "
                                      "a tree)"));
  const std::string longer =
      "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>"
      "<joint name=\"j1\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>"
      "<joint name=\"j2\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/></joint>"
      "<joint name=\"j3\" type=\"fixed\"><parent link=\"c\"/><child link=\"b\"/></joint>"
      "</robot>";
  EXPECT_THAT(errorOf(longer), HasSubstr("the joints form a cycle through link 'b'"));
}

// Found by fuzz/robot_fuzzer: urdfdom reads the file with TinyXML 1, which (in a file with an
// <?xml?> declaration and no other encoding) takes a byte such as 0xEE for the start of a 3-byte
// character and swallows the "<p" after it. tinyxml2 does not, so checks on its tree saw joint j as
// a -> b, while urdfdom read its second <parent>: b -> b, a cycle (and, with joint k failing, the
// leak of the test above). The checks now read TinyXML 1's tree.
TEST(UrdfLimits, ChecksReadTheTreeUrdfdomReads) {
  const std::string xml =
      "<?xml version=\"1.0\"?><robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>"
      "<joint name=\"j\" type=\"fixed\">\xEE<parent link=\"a\"/><child link=\"b\"/>"
      "<parent link=\"b\"/></joint>"
      "<joint name=\"k\" type=\"fixed\"><parent link=\"b\"/><child link=\"nowhere\"/></joint>"
      "</robot>";
  // Since issue 22 a URDF must be UTF-8: such a byte is refused before either parser reads it
  // (the tree checks stay for valid text, where both parsers agree on the characters).
  EXPECT_THAT(errorOf(xml), HasSubstr("two.urdf: not UTF-8 text: byte 0xEE at offset 98"));
  // The same byte before a comment: tinyxml2 sees a comment, urdfdom a first <mass> of NaN.
  const auto withHiddenMass = [](const std::string& before) {
    std::string s = urdf({});
    s.insert(s.find("<mass value=\"2\"/>"), before + "<!-- <mass value=\"nan\"/> -->");
    return s;
  };
  EXPECT_THAT(errorOf(withHiddenMass("\xEE")), HasSubstr("two.urdf: not UTF-8 text: byte 0xEE"));
  // As a valid 3-byte character (U+E000), it swallows nothing.
  EXPECT_EQ(errorOf(withHiddenMass("\xEE\x80\x80")), "(no error)");
  // Without that byte the comment is a comment for both.
  EXPECT_EQ(errorOf(withHiddenMass("")), "(no error)");
  // And where TinyXML 1 cannot read what tinyxml2 could, its reason is the error.
  EXPECT_THAT(
      errorOf("<?xml version=\"1.0\"?><robot name=\"r\"><link name=\"a\">\xEE</link></robot>"),
      HasSubstr("two.urdf: not UTF-8 text: byte 0xEE"));
}

}  // namespace
}  // namespace placecover::robot
