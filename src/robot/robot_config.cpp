#include "robot/robot_config.hpp"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "io/text_file.hpp"
#include "sim/located_json.hpp"

namespace mnemo::robot {

namespace {

using nlohmann::json;

using sim::member_pointer;

using sim::JsonFields;
using sim::unknown_name;

std::string topic(const JsonFields& rd, const std::string& ptr, const json& v) {
  std::string t = rd.string(ptr, v);
  if (t.find_first_of(" \t\n") != std::string::npos) rd.fail(ptr, "'" + t + "' is not a ROS name", {"expected e.g. \"/order\""});
  return t;
}

Pose point(const JsonFields& rd, const std::string& ptr, const json& v) {
  if (!v.is_array() || v.size() != 2) rd.fail(ptr, "expected a point [x, y]");
  return {rd.any_number(ptr + "/0", v[0]), rd.any_number(ptr + "/1", v[1])};
}


SensorTopic read_sensor(const JsonFields& rd, const std::string& ptr, const std::string& name, const json& v) {
  SensorTopic s;
  s.name = name;
  s.where = rd.key_at(ptr);
  rd.object(ptr, v, {"topic", "type", "field", "op", "value", "timeout_s"});
  if (!v.contains("topic")) rd.fail(ptr, "sensor '" + name + "' without a \"topic\"", {"expected e.g. {\"topic\": \"/" + name + "\"}"});
  s.topic = topic(rd, ptr + "/topic", v["topic"]);
  if (v.contains("type")) s.type = rd.string(ptr + "/type", v["type"]);
  if (v.contains("field")) s.field = rd.string(ptr + "/field", v["field"]);
  if (v.contains("op")) {
    s.op = rd.one_of(ptr + "/op", v["op"], {"==", "!=", "<", "<=", ">", ">="});
    if (!v.contains("value")) rd.fail(ptr, "a comparison \"op\" needs a \"value\"");
  }
  if (v.contains("value")) {
    if (s.op.empty()) rd.fail(ptr + "/value", "a \"value\" needs a comparison \"op\"", {"expected e.g. \"op\": \"<\""});
    s.value = v["value"];
    if (!s.value.is_primitive() || s.value.is_null()) rd.fail(ptr + "/value", "expected a number, a string or true/false");
    if (s.op != "==" && s.op != "!=" && !s.value.is_number())
      rd.fail(ptr + "/value", "'" + s.op + "' compares numbers", {"expected a number"});
  }
  if (v.contains("timeout_s")) s.timeout_s = rd.number(ptr + "/timeout_s", v["timeout_s"], 0, false);
  return s;
}

ActionTopic read_action(const JsonFields& rd, const std::string& ptr, const std::string& name, const json& v, Transport t) {
  ActionTopic a;
  a.name = name;
  a.where = rd.key_at(ptr);
  if (t == Transport::Jsonl) {  // the robot knows its actions by name: only the safe value is said here
    rd.object(ptr, v, {"safe"});
    if (v.contains("safe")) a.safe = rd.boolean(ptr + "/safe", v["safe"]);
    return a;
  }
  rd.object(ptr, v, {"topic", "type", "field", "service", "safe"});
  if (v.contains("topic") == v.contains("service"))
    rd.fail(ptr, "action '" + name + "' needs a \"topic\" or a \"service\" (one of them)");
  if (v.contains("topic")) a.topic = topic(rd, ptr + "/topic", v["topic"]);
  if (v.contains("type")) a.type = rd.string(ptr + "/type", v["type"]);
  if (v.contains("field")) a.field = rd.string(ptr + "/field", v["field"]);
  if (v.contains("service")) {
    const std::string sp = ptr + "/service";
    if (v["service"].is_string()) {
      a.service = topic(rd, sp, v["service"]);
    } else {
      const json& s = rd.object(sp, v["service"], {"name", "type", "field"});
      if (!s.contains("name")) rd.fail(sp, "a service without a \"name\"");
      a.service = topic(rd, sp + "/name", s["name"]);
      if (s.contains("type")) a.service_type = rd.string(sp + "/type", s["type"]);
      if (s.contains("field")) a.service_field = rd.string(sp + "/field", s["field"]);
    }
  }
  if (v.contains("safe")) a.safe = rd.boolean(ptr + "/safe", v["safe"]);
  // A native ROS 1 node publishes with compiled message types: a Bool's data, a SetBool's data.
  if (t == Transport::Ros1) {
    if (a.service.empty() && (a.type != "std_msgs/Bool" || a.field != "data"))
      rd.fail(ptr, "the ros1 transport publishes an action as std_msgs/Bool's \"data\"",
              {"expected \"type\": \"std_msgs/Bool\" (or leave \"type\" and \"field\" out)"});
    if (!a.service.empty() && (a.service_type != "std_srvs/SetBool" || a.service_field != "data"))
      rd.fail(ptr + "/service", "the ros1 transport calls an action's service as std_srvs/SetBool's \"data\"",
              {"expected \"type\": \"std_srvs/SetBool\" (or leave \"type\" and \"field\" out)"});
  }
  return a;
}

Affine2 read_calibration(const JsonFields& rd, const json& v) {
  const std::string ptr = "/calibration";
  rd.object(ptr, v, {"matrix", "points"});
  if (v.contains("matrix") == v.contains("points"))
    rd.fail(ptr, "give the calibration as a \"matrix\" or as \"points\" (one of them)");
  if (v.contains("matrix")) {
    const json& m = v["matrix"];
    const std::string mp = ptr + "/matrix";
    if (!m.is_array() || m.size() != 2 || !m[0].is_array() || !m[1].is_array() || m[0].size() != 3 || m[1].size() != 3)
      rd.fail(mp, "expected a 2x3 matrix [[a, b, tx], [c, d, ty]] (robot = [a b; c d] map + [tx; ty])");
    Affine2 t{rd.any_number(mp + "/0/0", m[0][0]), rd.any_number(mp + "/0/1", m[0][1]), rd.any_number(mp + "/0/2", m[0][2]),
              rd.any_number(mp + "/1/0", m[1][0]), rd.any_number(mp + "/1/1", m[1][1]), rd.any_number(mp + "/1/2", m[1][2])};
    if (!t.inverse()) rd.fail(mp, "the matrix is singular: the map would be flattened onto a line");
    return t;
  }
  const json& pts = v["points"];
  const std::string pp = ptr + "/points";
  if (!pts.is_array()) rd.fail(pp, "expected an array of {\"map\": [x, y], \"robot\": [x, y]}");
  std::vector<std::pair<Pose, Pose>> pairs;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const std::string ip = pp + "/" + std::to_string(i);
    const json& p = rd.object(ip, pts[i], {"map", "robot"});
    if (!p.contains("map") || !p.contains("robot")) rd.fail(ip, "a point pair needs \"map\" and \"robot\"");
    pairs.emplace_back(point(rd, ip + "/map", p["map"]), point(rd, ip + "/robot", p["robot"]));
  }
  if (pairs.size() < 3) rd.fail(pp, fmt::format("{} point pairs cannot fix a calibration", pairs.size()), {"expected at least 3"});
  auto t = fit_affine(pairs);
  if (!t) rd.fail(pp, "the map points are all on one line", {"expected three or more points not on one line"});
  return *t;
}

}  // namespace

const SensorTopic* RobotConfig::sensor(const std::string& name) const {
  for (const auto& s : sensors)
    if (s.name == name) return &s;
  return nullptr;
}

const ActionTopic* RobotConfig::action(const std::string& name) const {
  for (const auto& a : actions)
    if (a.name == name) return &a;
  return nullptr;
}

RobotConfig parse_robot_config(const std::string& text, const std::string& path) {
  sim::LocatedJson doc(text, path);
  JsonFields rd(doc);
  const json& top = rd.object("", doc.value(),
                              {"transport", "url", "master_uri", "node_name", "sensors", "actions", "pose", "motion", "calibration", "frame_id",
                               "address", "command", "scenario", "time_scale", "speed", "timeout_s", "rate", "durations"});
  RobotConfig c;
  c.path = path;
  for (auto it = top.begin(); it != top.end(); ++it) c.where[it.key()] = rd.key_at(member_pointer("", it.key()));
  if (!top.contains("transport"))
    throw InputError(SourceLocation::whole_file(path), "no \"transport\"", {"expected \"transport\": \"rosbridge\", \"ros1\", \"jsonl\" or \"sim\""});
  const std::string transport = rd.one_of("/transport", top["transport"], {"rosbridge", "ros1", "jsonl", "sim"});
  c.transport = transport == "rosbridge" ? Transport::Rosbridge
                : transport == "ros1"    ? Transport::Ros1
                : transport == "jsonl"   ? Transport::Jsonl
                                         : Transport::Sim;

  // Keys that belong to another transport are mistakes, said as such rather than silently unused.
  const std::vector<Transport> ros_transports = {Transport::Rosbridge, Transport::Ros1};
  const std::map<std::string, std::vector<Transport>> owner = {
      {"url", {Transport::Rosbridge}},          {"sensors", ros_transports},
      {"master_uri", {Transport::Ros1}},        {"node_name", {Transport::Ros1}},
      {"actions", {Transport::Rosbridge, Transport::Ros1, Transport::Jsonl}},      {"pose", ros_transports},
      {"motion", ros_transports},               {"calibration", {Transport::Rosbridge, Transport::Ros1, Transport::Jsonl}},
      {"frame_id", ros_transports},             {"address", {Transport::Jsonl}},
      {"command", {Transport::Jsonl}},          {"scenario", {Transport::Sim}},
      {"time_scale", {Transport::Sim}},         {"speed", {Transport::Sim}}};
  for (const auto& [key, transports] : owner)
    if (top.contains(key) && std::find(transports.begin(), transports.end(), c.transport) == transports.end())
      throw InputError(rd.key_at(member_pointer("", key)), "\"" + key + "\" is not used by the " + transport + " transport");

  if (top.contains("url")) {
    c.url = rd.string("/url", top["url"]);
    if (c.url.rfind("ws://", 0) != 0) rd.fail("/url", "'" + c.url + "' is not a WebSocket address", {"expected e.g. \"ws://127.0.0.1:9090\" (wss is not supported)"});
  }
  if (top.contains("master_uri")) {
    c.master_uri = rd.string("/master_uri", top["master_uri"]);
    if (c.master_uri.rfind("http://", 0) != 0)
      rd.fail("/master_uri", "'" + c.master_uri + "' is not a ROS master's address", {"expected e.g. \"http://127.0.0.1:11311\""});
  }
  if (top.contains("node_name")) {
    c.node_name = rd.string("/node_name", top["node_name"]);
    if (c.node_name.empty() || c.node_name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") != std::string::npos)
      rd.fail("/node_name", "'" + c.node_name + "' is not a ROS node name", {"expected letters, digits and _, e.g. \"mnemo\""});
  }
  for (const char* key : {"sensors", "actions"}) {
    if (!top.contains(key)) continue;
    const std::string ptr = std::string("/") + key;
    const json& m = top[key];
    if (!m.is_object()) rd.fail(ptr, "expected an object naming each proposition");
    for (auto it = m.begin(); it != m.end(); ++it) {
      const std::string p = member_pointer(ptr, it.key());
      if (std::string(key) == "sensors")
        c.sensors.push_back(read_sensor(rd, p, it.key(), it.value()));
      else
        c.actions.push_back(read_action(rd, p, it.key(), it.value(), c.transport));
    }
  }
  if (top.contains("pose")) {
    const json& p = rd.object("/pose", top["pose"], {"topic", "type"});
    if (p.contains("topic")) c.pose.topic = topic(rd, "/pose/topic", p["topic"]);
    if (p.contains("type"))
      c.pose.type = rd.one_of("/pose/type", p["type"],
                              {"geometry_msgs/PoseWithCovarianceStamped", "geometry_msgs/PoseStamped", "nav_msgs/Odometry"});
  }
  if (top.contains("motion")) {
    const bool ros1 = c.transport == Transport::Ros1;
    const json& m = rd.object("/motion", top["motion"],
                              ros1 ? std::vector<std::string>{"action", "goal_topic", "cancel_topic", "tolerance", "cmd_vel", "max_linear", "max_angular"}
                                   : std::vector<std::string>{"goal_topic", "cancel_service", "tolerance", "cmd_vel", "max_linear", "max_angular"});
    const int kinds = int(m.contains("goal_topic")) + int(m.contains("cmd_vel")) + int(m.contains("action"));
    if (kinds != 1)
      rd.fail("/motion", ros1 ? "the motion needs an \"action\" (move_base), a \"goal_topic\" or a \"cmd_vel\" (mnemo steers), one of them"
                              : "the motion needs a \"goal_topic\" (Nav2) or a \"cmd_vel\" (mnemo steers), one of them");
    const char* kind = m.contains("goal_topic") ? "goal_topic" : m.contains("action") ? "action" : "cmd_vel";
    const bool goal = std::string(kind) != "cmd_vel";
    c.motion.kind = std::string(kind) == "goal_topic" ? Motion::Kind::Goal : goal ? Motion::Kind::Action : Motion::Kind::CmdVel;
    c.motion.topic = topic(rd, std::string("/motion/") + kind, m[kind]);
    std::vector<const char*> foreign = goal ? std::vector<const char*>{"max_linear", "max_angular"}
                                            : std::vector<const char*>{"cancel_service", "cancel_topic", "tolerance"};
    if (c.motion.kind == Motion::Kind::Action) foreign.push_back("cancel_topic");  // actionlib cancels its own goals
    for (const char* k : foreign)
      if (m.contains(k)) throw InputError(rd.key_at(std::string("/motion/") + k), fmt::format("\"{}\" does not go with \"{}\"", k, kind));
    if (m.contains("cancel_topic"))
      c.motion.cancel_topic = m["cancel_topic"].is_string() && m["cancel_topic"].get<std::string>().empty()
                                  ? std::string()
                                  : topic(rd, "/motion/cancel_topic", m["cancel_topic"]);
    if (m.contains("cancel_service"))
      c.motion.cancel_service = m["cancel_service"].is_string() && m["cancel_service"].get<std::string>().empty()
                                    ? std::string()
                                    : topic(rd, "/motion/cancel_service", m["cancel_service"]);
    if (m.contains("tolerance")) c.motion.tolerance = rd.number("/motion/tolerance", m["tolerance"], 0, true);
    if (m.contains("max_linear")) c.motion.max_linear = rd.number("/motion/max_linear", m["max_linear"], 0, true);
    if (m.contains("max_angular")) c.motion.max_angular = rd.number("/motion/max_angular", m["max_angular"], 0, true);
  }
  if (top.contains("calibration")) c.calibration = read_calibration(rd, top["calibration"]);
  if (top.contains("frame_id")) c.frame_id = rd.string("/frame_id", top["frame_id"]);
  if (top.contains("address")) {
    c.address = rd.string("/address", top["address"]);
    const auto colon = c.address.rfind(':');
    if (colon == std::string::npos || colon + 1 == c.address.size() ||
        c.address.find_first_not_of("0123456789", colon + 1) != std::string::npos)
      rd.fail("/address", "'" + c.address + "' is not host:port", {"expected e.g. \"127.0.0.1:7000\""});
  }
  if (top.contains("command")) {
    const json& cmd = top["command"];
    if (!cmd.is_array() || cmd.empty()) rd.fail("/command", "expected the program and its arguments, e.g. [\"python3\", \"robot.py\"]");
    for (std::size_t i = 0; i < cmd.size(); ++i) c.command.push_back(rd.string("/command/" + std::to_string(i), cmd[i]));
  }
  if (c.transport == Transport::Jsonl && c.address.empty() == c.command.empty())
    throw InputError(SourceLocation::whole_file(path), "the jsonl transport needs an \"address\" or a \"command\" (one of them)");
  if (top.contains("scenario")) {
    c.scenario = rd.string("/scenario", top["scenario"]);
    const std::filesystem::path p(c.scenario);
    if (p.is_relative()) c.scenario = (std::filesystem::path(path).parent_path() / p).string();
  }
  if (c.transport == Transport::Sim && c.scenario.empty())
    throw InputError(SourceLocation::whole_file(path), "the sim transport needs a \"scenario\"",
                     {"expected \"scenario\": a scenario file (docs/scenario.md), relative to this file"});
  if (top.contains("time_scale")) c.time_scale = rd.number("/time_scale", top["time_scale"], 0, true);
  if (top.contains("speed")) c.speed = rd.number("/speed", top["speed"], 0, true);
  if (top.contains("timeout_s")) c.timeout_s = rd.number("/timeout_s", top["timeout_s"], 0, true);
  if (top.contains("durations")) {
    const json& m = top["durations"];
    if (!m.is_object()) rd.fail("/durations", "expected an object of action names and seconds");
    for (auto it = m.begin(); it != m.end(); ++it)
      c.durations.push_back({it.key(), rd.number(member_pointer("/durations", it.key()), it.value(), 0),
                             rd.key_at(member_pointer("/durations", it.key()))});
  }
  if (top.contains("rate")) {
    c.rate = rd.number("/rate", top["rate"], 0, true);
    if (c.rate > 1000) rd.fail("/rate", "a rate above 1000 ticks a second", {"expected at most 1000"});
  }
  // A ROS 1 robot is a move_base robot unless it says otherwise.
  if (c.transport == Transport::Ros1 && !top.contains("motion")) {
    c.motion.kind = Motion::Kind::Action;
    c.motion.topic = "/move_base";
  }
  if (c.transport == Transport::Rosbridge && !top.contains("motion"))
    throw InputError(SourceLocation::whole_file(path), "a rosbridge robot needs a \"motion\"",
                     {"expected \"motion\": {\"goal_topic\": \"/goal_pose\"} (Nav2) or {\"cmd_vel\": \"/cmd_vel\"}"});
  return c;
}

RobotConfig read_robot_config(const std::string& path) { return parse_robot_config(read_text_file(path), path); }

void check_robot_config(const RobotConfig& c, const ExecutionModel& model) {
  auto is = [](const std::vector<std::string>& v, const std::string& n) { return std::find(v.begin(), v.end(), n) != v.end(); };
  for (const auto& s : c.sensors)
    if (!is(model.sensors, s.name))
      unknown_name(s.where, "sensor", s.name, model.sensors,
                   is(model.actions, s.name) ? std::vector<std::string>{"'" + s.name + "' is an action of the task"}
                                             : std::vector<std::string>{});
  for (const auto& a : c.actions)
    if (!is(model.actions, a.name))
      unknown_name(a.where, "action", a.name, model.actions,
                   is(model.sensors, a.name) ? std::vector<std::string>{"'" + a.name + "' is a sensor of the task"}
                                             : std::vector<std::string>{});
  for (const auto& d : c.durations)
    if (!is(model.actions, d.action)) unknown_name(d.where, "action", d.action, model.actions, {});
  if (c.transport != Transport::Rosbridge && c.transport != Transport::Ros1) return;
  // Every sensor must be read and every action reach the robot: a task run with a proposition
  // silently unmapped would not be the task that was synthesized.
  auto missing = [&](const std::string& what, const std::string& key, const std::string& name) {
    const auto at = c.where.find(key);
    throw InputError(at != c.where.end() ? at->second : SourceLocation::whole_file(c.path),
                     "the task's " + what + " '" + name + "' has no topic here",
                     {"expected \"" + key + "\": {\"" + name + "\": {\"topic\": \"/" + name + "\", \"type\": \"std_msgs/Bool\"}, ...}"});
  };
  // A fast-slow run senses the completions itself (exec/completion.hpp) unless the robot reports them.
  for (const auto& name : model.sensors)
    if (!c.sensor(name) && !model.fast_slow.is_completion(name)) missing("sensor", "sensors", name);
  for (const auto& name : model.actions)
    if (!c.action(name)) missing("action", "actions", name);
}

}  // namespace mnemo::robot
