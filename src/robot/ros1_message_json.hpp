// A ROS 1 message's bytes as the JSON rosbridge would give for it (a field a key; time and duration
// as {"secs", "nsecs"}; arrays as arrays), read by the message definition that every ROS 1
// connection carries (the `message_definition` of its header: the type's fields, then each type it
// uses after a line of '=' and "MSG: pkg/Type"). So a sensor of any type maps as it does over
// rosbridge, with no message package compiled in: the same rules, the same code (topic_robot.cpp).
//
// The serialization is ROS 1's (wiki.ros.org/msg, "Serialization"): little-endian primitives, a
// string or a variable array as a uint32 length then its items, a fixed array as its items alone,
// nested messages inline.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace mnemo::robot {

class Ros1MessageLayout {
 public:
  // Parses `definition` as the definition of `type` ("std_msgs/Bool"). Throws std::runtime_error on
  // a definition it cannot read (a field of a type it does not define).
  Ros1MessageLayout(const std::string& type, const std::string& definition);
  // Throws std::runtime_error when the bytes do not fit the layout (too short, too long, a length
  // beyond the end).
  nlohmann::json decode(const std::uint8_t* data, std::size_t size) const;

  struct Field {
    std::string name, type;  // type: a primitive or a full "pkg/Type"
    bool array = false;
    std::size_t fixed = 0;   // a fixed array's length (0: variable)
  };

 private:
  std::string type_;
  std::map<std::string, std::vector<Field>> types_;
};

}  // namespace mnemo::robot
