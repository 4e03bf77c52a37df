#include "robot/ros1_link.hpp"

#include <actionlib/client/simple_action_client.h>
#include <actionlib_msgs/GoalID.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <ros/ros.h>
#include <ros/network.h>
#include <ros/xmlrpc_manager.h>
#include <std_msgs/Bool.h>
#include <std_srvs/SetBool.h>
#include <topic_tools/shape_shifter.h>
#include <xmlrpcpp/XmlRpcClient.h>

#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "robot/ros1_message_json.hpp"

namespace mnemo::robot {

using nlohmann::json;
using MoveBaseClient = actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction>;

namespace {

// roscpp's one node of the process.
std::mutex g_node_mutex;
std::string g_master;  // empty: not initialized yet

std::string resolve_master(const std::string& uri) {
  if (!uri.empty()) return uri;
  const char* env = std::getenv("ROS_MASTER_URI");
  return env && *env ? env : "http://127.0.0.1:11311";
}

double num(const json& j, std::initializer_list<const char*> path, double fallback = 0) {
  const json* v = &j;
  for (const char* k : path) {
    if (!v->is_object() || !v->contains(k)) return fallback;
    v = &(*v)[k];
  }
  return v->is_number() ? v->get<double>() : fallback;
}

// A Point or Vector3 of `j[key]`.
template <class Xyz>
void fill_xyz(Xyz& v, const json& j, const char* key) {
  v.x = num(j, {key, "x"});
  v.y = num(j, {key, "y"});
  v.z = num(j, {key, "z"});
}

void fill_pose(geometry_msgs::Pose& p, const json& j) {
  fill_xyz(p.position, j, "position");
  p.orientation.x = num(j, {"orientation", "x"});
  p.orientation.y = num(j, {"orientation", "y"});
  p.orientation.z = num(j, {"orientation", "z"});
  p.orientation.w = num(j, {"orientation", "w"}, 1);
}

}  // namespace

struct Ros1Link::Impl : std::enable_shared_from_this<Ros1Link::Impl> {
  std::string master, node_name;

  mutable std::mutex m;  // guards what follows, and the ROS handles
  bool started = false, master_up = false, stopping = false;
  std::uint64_t connections = 0, seq = 0;
  Clock::time_point since{}, last_publish{};
  std::vector<std::string> log;
  std::map<std::string, TopicMessage> latest;
  std::map<std::string, std::string> sub_types, pub_types;
  std::set<std::string> complained;  // topics whose wrong messages were said once
  std::map<std::string, std::pair<std::string, std::shared_ptr<Ros1MessageLayout>>> layouts;  // by topic: definition, layout
  std::string action;
  std::uint64_t goal_seq = 0;
  bool goal_sent_connected = false;

  std::unique_ptr<ros::NodeHandle> nh;
  std::unique_ptr<ros::AsyncSpinner> spinner;
  std::map<std::string, ros::Subscriber> subs;
  std::map<std::string, ros::Publisher> pubs;
  std::unique_ptr<MoveBaseClient> action_client;

  std::condition_variable wake;         // the watcher's sleep, cut short by stopping
  std::deque<std::pair<std::string, bool>> service_calls;
  std::condition_variable service_wake;
  std::size_t service_busy = 0;
  std::thread watcher, service_thread;

  void note(std::string line) {  // with m held
    if (log.size() < 1000) log.push_back("ros1: " + std::move(line));
  }

  void on_message(const std::string& topic, const topic_tools::ShapeShifter::ConstPtr& msg) {
    std::lock_guard lock(m);
    const std::string& want = sub_types[topic];
    if (msg->getDataType() != want) {
      if (complained.insert(topic).second)
        note("ignored messages on " + topic + ": they are " + msg->getDataType() + ", not " + want);
      return;
    }
    try {
      auto& [definition, layout] = layouts[topic];
      if (!layout || definition != msg->getMessageDefinition()) {
        definition = msg->getMessageDefinition();
        layout = std::make_shared<Ros1MessageLayout>(want, definition);
      }
      std::vector<std::uint8_t> bytes(msg->size());
      ros::serialization::OStream out(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
      msg->write(out);
      latest[topic] = TopicMessage{layout->decode(bytes.data(), bytes.size()), Clock::now(), ++seq};
    } catch (const std::exception& e) {
      if (complained.insert(topic).second) note("ignored a message on " + topic + ": " + e.what());
    }
  }

  // With m held and the node started.
  void make_subscriber(const std::string& topic, const std::string& type) {
    ros::SubscribeOptions ops;
    std::weak_ptr<Impl> self = weak_from_this();
    ops.template init<topic_tools::ShapeShifter>(topic, 10, [self, topic](const topic_tools::ShapeShifter::ConstPtr& msg) {
      if (auto p = self.lock()) p->on_message(topic, msg);
    });
    ops.datatype = type;  // what the master and `rostopic info` show; any publisher's type is taken and checked
    subs[topic] = nh->subscribe(ops);
  }
  void make_publisher(const std::string& topic, const std::string& type) {
    if (type == "std_msgs/Bool")
      pubs[topic] = nh->advertise<std_msgs::Bool>(topic, 1, true);  // latched: a late subscriber hears the value
    else if (type == "geometry_msgs/PoseStamped")
      pubs[topic] = nh->advertise<geometry_msgs::PoseStamped>(topic, 1);
    else if (type == "geometry_msgs/Twist")
      pubs[topic] = nh->advertise<geometry_msgs::Twist>(topic, 1);
    else if (type == "actionlib_msgs/GoalID")
      pubs[topic] = nh->advertise<actionlib_msgs::GoalID>(topic, 1);
    else
      note("cannot publish " + type + " on " + topic);
  }

  // The watcher: starts the node once the master answers, then follows the master.
  void watch() {
    std::unique_lock lock(m);
    while (!stopping) {
      lock.unlock();
      const bool up = ros::master::check();
      lock.lock();
      if (stopping) break;
      if (up && !started) {
        lock.unlock();
        ros::start();  // registers /rosout with the master: outside the lock, as it may take a while
        lock.lock();
        nh = std::make_unique<ros::NodeHandle>();
        spinner = std::make_unique<ros::AsyncSpinner>(1);
        spinner->start();
        for (const auto& [topic, type] : sub_types) make_subscriber(topic, type);
        for (const auto& [topic, type] : pub_types) make_publisher(topic, type);
        if (!action.empty()) action_client = std::make_unique<MoveBaseClient>(*nh, action, false);
        started = true;
        connected_again();
      } else if (up && !master_up && started) {
        lock.unlock();
        register_again();
        lock.lock();
        note("the ROS master at " + master + " answers again: mnemo's topics are registered with it again");
        connected_again();
      } else if (!up && master_up) {
        master_up = false;
        note("lost the ROS master at " + master);
      }
      wake.wait_for(lock, std::chrono::milliseconds(200), [&] { return stopping; });
    }
  }
  void connected_again() {
    master_up = true;
    ++connections;
    since = Clock::now();
  }

  // A restarted master knows nothing of this node: every publication and subscription is registered
  // again, as roscpp did at the start. The links to publishers stay up; the master's list of
  // publishers is added to them (a publisher not registered again, as rospy's are not, is kept).
  // What the node has and is connected to is asked of its own slave API over XML-RPC, the way the
  // master and rosnode ask it (roscpp keeps it private otherwise).
  void register_again() {
    const std::string me = ros::this_node::getName(), api = ros::XMLRPCManager::instance()->getServerURI();
    std::string host;
    std::uint32_t port = 0;
    if (!ros::network::splitURI(api, host, port)) return;
    XmlRpc::XmlRpcClient self(host.c_str(), static_cast<int>(port), "/");
    auto ask = [&](const char* method, XmlRpc::XmlRpcValue args) {
      XmlRpc::XmlRpcValue result;
      if (!self.execute(method, args, result) || result.getType() != XmlRpc::XmlRpcValue::TypeArray || result.size() < 3 ||
          static_cast<int>(result[0]) != 1)
        return XmlRpc::XmlRpcValue();
      return result[2];
    };
    XmlRpc::XmlRpcValue who;
    who[0] = me;
    XmlRpc::XmlRpcValue pubs_info = ask("getPublications", who), subs_info = ask("getSubscriptions", who),
                        bus = ask("getBusInfo", who);
    auto call = [&](const char* method, const std::string& topic, const std::string& type, XmlRpc::XmlRpcValue& payload) {
      XmlRpc::XmlRpcValue args, result;
      args[0] = me;
      args[1] = topic;
      args[2] = type;
      args[3] = api;
      return ros::master::execute(method, args, result, payload, false);
    };
    auto size = [](XmlRpc::XmlRpcValue& v) { return v.getType() == XmlRpc::XmlRpcValue::TypeArray ? v.size() : 0; };
    for (int i = 0; i < size(pubs_info); ++i) {
      XmlRpc::XmlRpcValue payload;
      call("registerPublisher", pubs_info[i][0], pubs_info[i][1], payload);
    }
    for (int i = 0; i < size(subs_info); ++i) {
      const std::string topic = subs_info[i][0];
      XmlRpc::XmlRpcValue payload;
      if (!call("registerSubscriber", topic, subs_info[i][1], payload)) continue;
      std::set<std::string> uris;
      for (int k = 0; k < size(payload); ++k) uris.insert(static_cast<std::string>(payload[k]));
      for (int k = 0; k < size(bus); ++k)  // [id, the other end's URI, direction, transport, topic, ...]
        if (bus[k].size() >= 5 && static_cast<std::string>(bus[k][2]) == "i" && static_cast<std::string>(bus[k][4]) == topic)
          uris.insert(static_cast<std::string>(bus[k][1]));
      XmlRpc::XmlRpcValue update, list;
      update[0] = std::string("/master");
      update[1] = topic;
      int n = 0;
      for (const std::string& u : uris) list[n++] = u;
      if (n == 0) list.setSize(0);
      update[2] = list;
      ask("publisherUpdate", update);
    }
  }

  void serve_calls() {
    std::unique_lock lock(m);
    for (;;) {
      service_wake.wait(lock, [&] { return stopping || !service_calls.empty(); });
      if (service_calls.empty()) return;
      auto [service, value] = service_calls.front();
      service_calls.pop_front();
      ++service_busy;
      lock.unlock();
      std_srvs::SetBool srv;
      srv.request.data = value;
      const bool ok = ros::service::call(service, srv);
      lock.lock();
      --service_busy;
      if (!ok) note("the service call " + service + " (data: " + (value ? "true" : "false") + ") failed");
      else if (!srv.response.success) note("the service " + service + " says: " + srv.response.message);
      service_wake.notify_all();
    }
  }
};

Ros1Link::Ros1Link(const std::string& master_uri, const std::string& node_name) : impl_(std::make_shared<Impl>()) {
  impl_->master = resolve_master(master_uri);
  impl_->node_name = node_name;
  {
    std::lock_guard lock(g_node_mutex);
    if (g_master.empty()) {
      ros::M_string remappings{{"__master", impl_->master}};
      ros::init(remappings, node_name, ros::init_options::NoSigintHandler);
      ros::master::setRetryTimeout(ros::WallDuration(1.0));  // no call waits for ever on a master that is gone
      g_master = impl_->master;
    } else if (g_master != impl_->master) {
      throw std::invalid_argument("this process's ROS node already joined the master at " + g_master);
    }
  }
  Impl* p = impl_.get();
  p->watcher = std::thread([p] { p->watch(); });
  p->service_thread = std::thread([p] { p->serve_calls(); });
}

Ros1Link::~Ros1Link() {
  Impl& p = *impl_;
  {
    std::unique_lock lock(p.m);
    // The last commands (the safe values, the cancel) go out before the publishers are withdrawn.
    p.service_wake.wait_for(lock, std::chrono::seconds(2), [&] { return p.service_calls.empty() && p.service_busy == 0; });
    const auto linger = p.last_publish + std::chrono::milliseconds(500);
    lock.unlock();
    if (Clock::now() < linger) std::this_thread::sleep_until(linger);
    lock.lock();
    p.stopping = true;
  }
  p.wake.notify_all();
  p.service_wake.notify_all();
  p.watcher.join();
  p.service_thread.join();
  // Withdrawn outside the lock: roscpp waits for a callback under way, which may wait for the lock.
  std::unique_ptr<MoveBaseClient> action_client;
  std::map<std::string, ros::Subscriber> subs;
  std::map<std::string, ros::Publisher> pubs;
  std::unique_ptr<ros::AsyncSpinner> spinner;
  std::unique_ptr<ros::NodeHandle> nh;
  {
    std::lock_guard lock(p.m);
    action_client = std::move(p.action_client);
    subs.swap(p.subs);
    pubs.swap(p.pubs);
    spinner = std::move(p.spinner);
    nh = std::move(p.nh);
  }
  action_client.reset();
  subs.clear();
  pubs.clear();
  if (spinner) spinner->stop();
}

void Ros1Link::advertise(const std::string& topic, const std::string& type) {
  std::lock_guard lock(impl_->m);
  impl_->pub_types[topic] = type;
  if (impl_->started) impl_->make_publisher(topic, type);
}

void Ros1Link::subscribe(const std::string& topic, const std::string& type) {
  std::lock_guard lock(impl_->m);
  impl_->sub_types[topic] = type;
  if (impl_->started) impl_->make_subscriber(topic, type);
}

void Ros1Link::use_action(const std::string& action) {
  std::lock_guard lock(impl_->m);
  impl_->action = action;
  if (impl_->started && !impl_->action_client) impl_->action_client = std::make_unique<MoveBaseClient>(*impl_->nh, action, false);
}

// Sent whenever the node is up, the master or not: its connections to the robot's nodes carry
// messages without the master, and a stop must reach the robot if it can.
bool Ros1Link::publish(const std::string& topic, const json& msg) {
  std::lock_guard lock(impl_->m);
  auto it = impl_->pubs.find(topic);
  if (!impl_->started || it == impl_->pubs.end()) return false;
  const std::string& type = impl_->pub_types[topic];
  if (type == "std_msgs/Bool") {
    std_msgs::Bool b;
    b.data = msg.value("data", false);
    it->second.publish(b);
  } else if (type == "geometry_msgs/PoseStamped") {
    geometry_msgs::PoseStamped g;
    g.header.frame_id = msg.contains("header") ? msg["header"].value("frame_id", "map") : "map";
    fill_pose(g.pose, msg.value("pose", json::object()));
    it->second.publish(g);
  } else if (type == "geometry_msgs/Twist") {
    geometry_msgs::Twist t;
    fill_xyz(t.linear, msg, "linear");
    fill_xyz(t.angular, msg, "angular");
    it->second.publish(t);
  } else if (type == "actionlib_msgs/GoalID") {
    actionlib_msgs::GoalID id;  // empty id, zero stamp: every goal
    id.id = msg.value("id", "");
    it->second.publish(id);
  }
  impl_->last_publish = Clock::now();
  return true;
}

bool Ros1Link::call_service(const std::string& service, const json& args, const std::string&) {
  std::lock_guard lock(impl_->m);
  if (!impl_->started) return false;
  impl_->service_calls.emplace_back(service, args.value("data", false));
  impl_->service_wake.notify_all();
  return true;
}

std::optional<TopicMessage> Ros1Link::latest(const std::string& topic) const {
  std::lock_guard lock(impl_->m);
  auto it = impl_->latest.find(topic);
  if (it == impl_->latest.end()) return std::nullopt;
  return it->second;
}

bool Ros1Link::connected() const {
  std::lock_guard lock(impl_->m);
  return impl_->started && impl_->master_up;
}

std::uint64_t Ros1Link::connections() const {
  std::lock_guard lock(impl_->m);
  return impl_->connections;
}

Clock::time_point Ros1Link::connected_since() const {
  std::lock_guard lock(impl_->m);
  return impl_->since;
}

bool Ros1Link::wait_connected(double seconds) const {
  const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  while (!connected()) {
    if (Clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

std::vector<std::string> Ros1Link::take_log() {
  std::lock_guard lock(impl_->m);
  std::vector<std::string> out;
  out.swap(impl_->log);
  return out;
}

std::string Ros1Link::describe() const { return "the ROS master at " + impl_->master; }

std::optional<std::string> Ros1Link::waiting_for() const {
  std::lock_guard lock(impl_->m);
  if (!impl_->action.empty() && (!impl_->action_client || !impl_->action_client->isServerConnected()))
    return "waiting for the action server " + impl_->action + " (move_base_msgs/MoveBaseAction)";
  return std::nullopt;
}

std::uint64_t Ros1Link::send_goal(const NavGoal& goal) {
  std::lock_guard lock(impl_->m);
  const std::uint64_t id = ++impl_->goal_seq;
  if (!impl_->action_client) return id;
  move_base_msgs::MoveBaseGoal g;
  g.target_pose.header.frame_id = goal.frame_id;  // a zero stamp: the latest transform
  g.target_pose.pose.position.x = goal.x;
  g.target_pose.pose.position.y = goal.y;
  g.target_pose.pose.orientation.z = std::sin(goal.yaw / 2);
  g.target_pose.pose.orientation.w = std::cos(goal.yaw / 2);
  impl_->goal_sent_connected = impl_->action_client->isServerConnected();
  impl_->action_client->sendGoal(g);
  impl_->last_publish = Clock::now();
  return id;
}

GoalState Ros1Link::goal_state(std::uint64_t id) const {
  std::lock_guard lock(impl_->m);
  if (id != impl_->goal_seq || !impl_->action_client || !impl_->goal_sent_connected) return GoalState::Failed;
  using S = actionlib::SimpleClientGoalState;
  switch (impl_->action_client->getState().state_) {
    case S::PENDING: return GoalState::Pending;
    case S::ACTIVE: return GoalState::Active;
    case S::SUCCEEDED: return GoalState::Succeeded;
    default: return GoalState::Failed;
  }
}

void Ros1Link::cancel_goals() {
  std::lock_guard lock(impl_->m);
  ++impl_->goal_seq;
  if (!impl_->action_client) return;
  // Every goal stamped up to now, not "every goal" (a zero stamp): a goal still on its way on the
  // goal topic's own connection is cancelled by the server when it arrives after this (actionlib
  // keeps the last cancel's stamp).
  impl_->action_client->cancelGoalsAtAndBeforeTime(ros::Time::now());
  impl_->last_publish = Clock::now();
}

}  // namespace mnemo::robot
