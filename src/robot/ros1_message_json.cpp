#include "robot/ros1_message_json.hpp"

#include <cstring>
#include <functional>
#include <set>
#include <sstream>
#include <stdexcept>

namespace mnemo::robot {

using nlohmann::json;

namespace {

const std::set<std::string> kPrimitives = {"bool",   "int8",    "uint8",   "int16",   "uint16", "int32",   "uint32", "int64",
                                           "uint64", "float32", "float64", "string",  "time",   "duration", "byte",  "char"};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::string package_of(const std::string& type) {
  const auto slash = type.find('/');
  return slash == std::string::npos ? "" : type.substr(0, slash);
}

class Reader {
 public:
  Reader(const std::uint8_t* data, std::size_t size) : p_(data), end_(data + size) {}
  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, p_, sizeof(T));  // ROS 1 is little-endian, as the machines mnemo runs on
    p_ += sizeof(T);
    return v;
  }
  std::string string() {
    const auto n = get<std::uint32_t>();
    need(n);
    std::string s(reinterpret_cast<const char*>(p_), n);
    p_ += n;
    return s;
  }
  void need(std::size_t n) const {
    if (static_cast<std::size_t>(end_ - p_) < n) throw std::runtime_error("the message is shorter than its type says");
  }
  std::size_t left() const { return static_cast<std::size_t>(end_ - p_); }

 private:
  const std::uint8_t* p_;
  const std::uint8_t* end_;
};

}  // namespace

Ros1MessageLayout::Ros1MessageLayout(const std::string& type, const std::string& definition) : type_(type) {
  std::istringstream in(definition);
  std::string line, current = type;
  while (std::getline(in, line)) {
    line = trim(line.substr(0, line.find('#')));
    if (line.empty()) continue;
    if (line.find_first_not_of('=') == std::string::npos) continue;  // the separator of the next type
    if (line.rfind("MSG:", 0) == 0) {
      current = trim(line.substr(4));
      types_[current];
      continue;
    }
    std::istringstream words(line);
    std::string ftype, fname;
    words >> ftype >> fname;
    if (fname.empty() || fname.find('=') != std::string::npos || line.find('=') != std::string::npos) continue;  // a constant
    Field f;
    f.name = fname;
    if (const auto bracket = ftype.find('['); bracket != std::string::npos) {
      f.array = true;
      const std::string n = ftype.substr(bracket + 1, ftype.size() - bracket - 2);
      f.fixed = n.empty() ? 0 : std::stoul(n);
      ftype = ftype.substr(0, bracket);
    }
    if (ftype == "Header") ftype = "std_msgs/Header";
    else if (!kPrimitives.count(ftype) && ftype.find('/') == std::string::npos) ftype = package_of(current) + "/" + ftype;
    f.type = ftype;
    types_[current].push_back(f);
  }
  types_[type];  // a type with no fields (std_msgs/Empty)
  for (const auto& [name, fields] : types_)
    for (const Field& f : fields)
      if (!kPrimitives.count(f.type) && !types_.count(f.type))
        throw std::runtime_error("the definition of " + type + " does not define " + f.type);
}

json Ros1MessageLayout::decode(const std::uint8_t* data, std::size_t size) const {
  Reader r(data, size);
  // Recursion is bounded by the definition: a ROS 1 message type cannot contain itself.
  std::function<json(const std::string&, int)> message;
  auto primitive = [&](const std::string& t) -> json {
    if (t == "bool") return r.get<std::uint8_t>() != 0;
    if (t == "int8" || t == "byte") return r.get<std::int8_t>();
    if (t == "uint8" || t == "char") return r.get<std::uint8_t>();
    if (t == "int16") return r.get<std::int16_t>();
    if (t == "uint16") return r.get<std::uint16_t>();
    if (t == "int32") return r.get<std::int32_t>();
    if (t == "uint32") return r.get<std::uint32_t>();
    if (t == "int64") return r.get<std::int64_t>();
    if (t == "uint64") return r.get<std::uint64_t>();
    if (t == "float32") return r.get<float>();
    if (t == "float64") return r.get<double>();
    if (t == "string") return r.string();
    if (t == "time") {
      const auto secs = r.get<std::uint32_t>();
      return json{{"secs", secs}, {"nsecs", r.get<std::uint32_t>()}};
    }
    const auto secs = r.get<std::int32_t>();  // duration
    return json{{"secs", secs}, {"nsecs", r.get<std::int32_t>()}};
  };
  message = [&](const std::string& t, int depth) -> json {
    if (depth > 64) throw std::runtime_error("the definition of " + type_ + " nests too deep");
    json out = json::object();
    for (const Field& f : types_.at(t)) {
      auto one = [&] { return kPrimitives.count(f.type) ? primitive(f.type) : message(f.type, depth + 1); };
      if (!f.array) {
        out[f.name] = one();
        continue;
      }
      const std::size_t n = f.fixed ? f.fixed : r.get<std::uint32_t>();
      if (n > r.left()) throw std::runtime_error("an array of " + f.name + " longer than the message");
      json items = json::array();
      for (std::size_t i = 0; i < n; ++i) items.push_back(one());
      out[f.name] = std::move(items);
    }
    return out;
  };
  json out = message(type_, 0);
  if (r.left() != 0) throw std::runtime_error("the message is longer than its type says");
  return out;
}

}  // namespace mnemo::robot
