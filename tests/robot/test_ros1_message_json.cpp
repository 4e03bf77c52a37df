// ROS 1 message bytes read by their definition (robot/ros1_message_json.hpp) into rosbridge's JSON:
// primitives, strings, Header and time, fixed and variable arrays, nested types named with and
// without their package, constants skipped; bytes that do not fit are refused, never read past.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "robot/ros1_message_json.hpp"

namespace mnemo::robot {
namespace {

using nlohmann::json;

// Little-endian bytes, as ROS 1 writes them.
struct Bytes {
  std::vector<std::uint8_t> b;
  template <class T>
  Bytes& put(T v) {
    std::uint8_t raw[sizeof(T)];
    std::memcpy(raw, &v, sizeof(T));
    b.insert(b.end(), raw, raw + sizeof(T));
    return *this;
  }
  Bytes& str(const std::string& s) {
    put<std::uint32_t>(static_cast<std::uint32_t>(s.size()));
    b.insert(b.end(), s.begin(), s.end());
    return *this;
  }
};

// geometry_msgs/PoseWithCovarianceStamped's definition as a ROS 1 connection header carries it.
const char* kPoseDefinition = R"(# comment
Header header
PoseWithCovariance pose

================================================================================
MSG: std_msgs/Header
uint32 seq
time stamp
string frame_id

================================================================================
MSG: geometry_msgs/PoseWithCovariance
Pose pose
float64[36] covariance

================================================================================
MSG: geometry_msgs/Pose
Point position
Quaternion orientation

================================================================================
MSG: geometry_msgs/Point
float64 x
float64 y
float64 z

================================================================================
MSG: geometry_msgs/Quaternion
float64 x
float64 y
float64 z
float64 w
)";

TEST(Ros1MessageJson, ABoolIsItsData) {
  Ros1MessageLayout layout("std_msgs/Bool", "bool data\n");
  Bytes t;
  t.put<std::uint8_t>(1);
  EXPECT_EQ(layout.decode(t.b.data(), t.b.size()), json({{"data", true}}));
}

TEST(Ros1MessageJson, APoseWithCovarianceStampedReadsAsRosbridgeGivesIt) {
  Ros1MessageLayout layout("geometry_msgs/PoseWithCovarianceStamped", kPoseDefinition);
  Bytes t;
  t.put<std::uint32_t>(7).put<std::uint32_t>(100).put<std::uint32_t>(5).str("map");
  for (double v : {1.5, -2.0, 0.0, 0.0, 0.0, 0.0, 1.0}) t.put<double>(v);
  for (int i = 0; i < 36; ++i) t.put<double>(i);
  const json j = layout.decode(t.b.data(), t.b.size());
  EXPECT_EQ(j["header"]["seq"], 7);
  EXPECT_EQ(j["header"]["stamp"], json({{"secs", 100}, {"nsecs", 5}}));
  EXPECT_EQ(j["header"]["frame_id"], "map");
  EXPECT_EQ(j["pose"]["pose"]["position"]["x"], 1.5);
  EXPECT_EQ(j["pose"]["pose"]["position"]["y"], -2.0);
  EXPECT_EQ(j["pose"]["pose"]["orientation"]["w"], 1.0);
  ASSERT_EQ(j["pose"]["covariance"].size(), 36u);
  EXPECT_EQ(j["pose"]["covariance"][35], 35.0);
}

TEST(Ros1MessageJson, ConstantsAreSkippedAndVariableArraysCarryTheirLength) {
  // sensor_msgs/Range's shape, with a constant, and a variable array of a nested type.
  Ros1MessageLayout layout("pkg/Reading", R"(uint8 ULTRASOUND=0
uint8 INFRARED = 1
uint8 radiation_type
float32 range
Item[] items
string[] names
================================================================================
MSG: pkg/Item
int16 id
duration age
)");
  Bytes t;
  t.put<std::uint8_t>(1).put<float>(0.25f).put<std::uint32_t>(2);
  t.put<std::int16_t>(-3).put<std::int32_t>(4).put<std::int32_t>(-5);
  t.put<std::int16_t>(9).put<std::int32_t>(0).put<std::int32_t>(0);
  t.put<std::uint32_t>(1).str("a");
  const json j = layout.decode(t.b.data(), t.b.size());
  EXPECT_FALSE(j.contains("ULTRASOUND"));
  EXPECT_EQ(j["radiation_type"], 1);
  EXPECT_EQ(j["range"], 0.25);
  ASSERT_EQ(j["items"].size(), 2u);
  EXPECT_EQ(j["items"][0], json({{"id", -3}, {"age", {{"secs", 4}, {"nsecs", -5}}}}));
  EXPECT_EQ(j["names"], json({"a"}));
}

TEST(Ros1MessageJson, BytesThatDoNotFitAreRefused) {
  Ros1MessageLayout layout("std_msgs/String", "string data\n");
  Bytes longer;
  longer.str("ok").put<std::uint8_t>(0);
  EXPECT_THROW(layout.decode(longer.b.data(), longer.b.size()), std::runtime_error);
  Bytes lying;  // a length beyond the end
  lying.put<std::uint32_t>(1000000).put<std::uint8_t>('x');
  EXPECT_THROW(layout.decode(lying.b.data(), lying.b.size()), std::runtime_error);
  Ros1MessageLayout array("pkg/A", "float64[] v\n");
  Bytes huge;
  huge.put<std::uint32_t>(0xffffffffu);
  EXPECT_THROW(array.decode(huge.b.data(), huge.b.size()), std::runtime_error);
  EXPECT_THROW(layout.decode(nullptr, 0), std::runtime_error);
}

TEST(Ros1MessageJson, ADefinitionMissingAUsedTypeIsRefused) {
  EXPECT_THROW(Ros1MessageLayout("pkg/A", "Missing m\n"), std::runtime_error);
}

}  // namespace
}  // namespace mnemo::robot
