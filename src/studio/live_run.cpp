#include "studio/live_run.hpp"

#include <chrono>
#include <cmath>

#include "automaton/explicit_strategy.hpp"
#include "draw/map_svg.hpp"
#include "draw/timeline_svg.hpp"
#include "exec/task_model.hpp"
#include "robot/make_robot.hpp"
#include "sim/report.hpp"
#include "studio/api_error.hpp"
#include "studio/live_world.hpp"
#include "studio/symbolic_child.hpp"

namespace mnemo::studio {

using nlohmann::json;

namespace {

constexpr double kRate = 20;  // ticks a second of run time (LTLMoP's)
constexpr auto kPeriod = std::chrono::milliseconds(50);

// The place to start in when neither the request nor the scenario names one: where the
// controller's first initial state is (its region variables decode to a piece; the first place over it).
std::optional<std::string> default_start(const RunPlan& plan, Strategy& strategy, const std::vector<sim::Place>& places) {
  const std::optional<int> first = strategy.start({}, {});
  if (!first) return std::nullopt;
  // Decoded as the executor decodes it (bits, or one proposition per region).
  const int region = ResolvedModel(task_execution_model(plan.task), strategy.variables(), strategy.num_inputs())
                         .region(strategy.valuation(*first));
  if (region < 0) return std::nullopt;
  for (const auto& p : places)
    if (!p.locative && p.contains(region)) return p.name;
  return std::nullopt;
}

const char* phase_name(LiveRun::Phase p) {
  switch (p) {
    case LiveRun::Phase::Synthesizing: return "synthesizing";
    case LiveRun::Phase::Running: return "running";
    case LiveRun::Phase::Failed: return "failed";
  }
  return "failed";
}

// The sensors the page plays: with `fastslow: True` the completions (a region reached, an action
// done) are sensed by the run itself (exec/completion.hpp), so they get no button.
std::vector<std::string> page_sensors(const ExecutionModel& model) {
  std::vector<std::string> out;
  for (const auto& s : model.sensors)
    if (!model.fast_slow.is_completion(s)) out.push_back(s);
  return out;
}

std::string event_text(const char* kind, const PropositionChange& c) {
  return std::string(kind) + " " + c.name + (c.value ? " set" : " reset");
}

}  // namespace

void add_events(json& out, const RunEvents& e) {
  for (const auto& c : e.memory_changes)
    out.push_back({{"kind", "memory"}, {"name", c.name}, {"value", c.value}, {"t", c.time}, {"text", event_text("memory", c)}});
  for (const auto& c : e.action_changes)
    out.push_back({{"kind", "action"}, {"name", c.name}, {"value", c.value}, {"t", c.time}, {"text", event_text("action", c)}});
  for (const auto& g : e.goals)
    out.push_back({{"kind", "goal"}, {"name", std::to_string(g.goal)}, {"value", true}, {"t", g.time}, {"text", g.text}});
  if (e.violation)
    out.push_back({{"kind", "violation"}, {"name", e.violation->requirement}, {"value", true}, {"t", e.violation->time},
                   {"text", "line " + std::to_string(e.violation->where.line) + ": " + e.violation->requirement}});
  if (!e.warning.empty()) out.push_back({{"kind", "warning"}, {"name", ""}, {"value", true}, {"text", e.warning}});
  for (const auto& b : e.broken)
    out.push_back({{"kind", "warning"}, {"name", ""}, {"value", true},
                   {"text", "line " + std::to_string(b.where.line) + ": the readings break '" + b.requirement + "'"}});
}

std::string LiveRun::step_message(World& w) {
  if (!w.last) return {};
  json line = json::parse(sim::trace_line(w.last->row, w.run->columns(), w.plan->task.decomposition.pieces, w.places));
  line["type"] = "step";
  line["goal"] = w.strategy->rank(w.last->row.state);
  line["events"] = std::move(w.pending_events);
  w.pending_events = json::array();
  return line.dump();
}

LiveRun::World::World(std::shared_ptr<const RunPlan> p, const LiveRunOptions& options)
    : plan(std::move(p)),
      model(task_execution_model(plan->task)),
      places(sim::places_of(plan->task.decomposition)),
      geometry(plan->task.decomposition.pieces),
      strategy(plan->symbolic ? std::unique_ptr<Strategy>(std::make_unique<SymbolicChild>(*plan->symbolic, options.controller_memory_bytes))
                              : std::make_unique<ExplicitStrategy>(plan->controller.value())),
      manual(model.sensors),
      sensors(manual) {
  if (model.region_names.empty())
    for (const auto& r : plan->task.decomposition.pieces.regions) model.region_names.push_back(r.name);
  model.keep_started_moves = plan->strategy == StrategyKind::Eager;  // as `mnemo simulate --strategy`
  if (options.robot) {  // started by the robot loop once the robot is ready, where the robot is
    config = options.robot;
    robot::check_robot_config(*config, model);
    device = robot::make_robot(*config, geometry, model, places);
    robot_setup = robot::robot_run_setup(*config, *device, model);
    run.emplace(*strategy, model, device->handlers(), &plan->task.spec);
    return;
  }
  if (options.scenario) setup = *options.scenario;
  if (options.start_region) setup.start_region = options.start_region, setup.start_point.reset();
  if (options.start_point) setup.start_point = options.start_point, setup.start_region.reset();
  if (!setup.start_region && !setup.start_point) setup.start_region = default_start(*plan, *strategy, places);
  sim::apply_scenario(setup, model);
  start = sim::check_scenario(setup, model, geometry, places);
  robot.emplace(geometry, start, setup.speed.value_or(geometry.scale() / 30), 1.0 / kRate);
  if (options.scenario) {
    duration = setup.duration;
    scenario_sensors.emplace(setup, setup.seed, setup.duration);
    sensors.play(&*scenario_sensors);
    scenario_sensors->advance(0, robot->region());
  }
  run.emplace(*strategy, model, RobotHandlers{sensors, actuators, *robot, *robot}, &plan->task.spec);
  RunEvents events = run->start(setup.start_where, 0);
  recorder.on_start(*run, 0, events);
  add_events(pending_events, events);
}

sim::SimulationResult LiveRun::World::result_so_far() const {
  sim::SimulationResult r{recorder.result, places};
  r.duration = time;  // the distance is the recorder's, along the poses the run saw, on any robot
  return r;
}

std::unique_ptr<LiveRun::World> LiveRun::build(std::shared_ptr<const RunPlan> plan) const {
  return std::make_unique<World>(std::move(plan), options_);
}

LiveRun::LiveRun(std::string id, PlanMaker maker, LiveRunOptions options)
    : id_(std::move(id)), maker_(std::move(maker)), options_(std::move(options)) {
  speed_ = std::clamp(options_.speed, 1, 50);
  thread_ = std::thread([this] {
    if (!prepare()) return;
    if (options_.robot)
      robot_loop();
    else
      loop();
  });
}

bool LiveRun::prepare() {
  std::optional<ErrorAnswer> failure;
  try {
    std::unique_ptr<World> world = build(maker_(options_.stay_there, child_));
    std::lock_guard lock(world_mutex_);
    world_ = std::move(world);
    phase_ = Phase::Running;
  } catch (...) {
    failure = current_error_answer();
  }
  if (!failure) {
    broadcast(status_message(true));
    return true;
  }
  {
    std::lock_guard lock(world_mutex_);
    phase_ = Phase::Failed;
    failure_ = std::move(*failure);
  }
  broadcast(status_message());
  std::lock_guard lock(command_mutex_);
  if (ending_) broadcast(json{{"type", "end"}, {"reason", end_reason_}}.dump());
  return false;
}

LiveRun::Phase LiveRun::phase() const {
  std::lock_guard lock(world_mutex_);
  return phase_;
}

LiveRun::~LiveRun() { end("the run was deleted"); }

void LiveRun::end(const std::string& reason) {
  {
    std::lock_guard lock(command_mutex_);
    if (!ending_) {
      ending_ = true;
      end_reason_ = reason;
    }
    drive_stop_ = true;
  }
  child_.cancel();  // a synthesis still running (the first, or a stay_there's)
  wake_.notify_all();
  if (thread_.joinable() && thread_.get_id() != std::this_thread::get_id()) thread_.join();
}

json LiveRun::describe() const {
  std::lock_guard lock(world_mutex_);
  return describe_locked();
}

json LiveRun::describe_locked() const {
  json out{{"run", id_}, {"state", phase_name(phase_)}, {"robot", options_.robot ? json(options_.robot_file) : json(nullptr)}};
  if (phase_ == Phase::Failed) {
    out["status"] = failure_.status;
    out["error"] = failure_.body["error"];
  }
  if (phase_ != Phase::Running) return out;
  json memory = json::array();
  for (const auto& m : world_->plan->task.memories) memory.push_back(m.name);
  out.update({{"columns", world_->run->columns()}, {"sensors", page_sensors(world_->model)}, {"actions", world_->model.actions},
              {"memory", memory}, {"controller", world_->strategy->kind()}, {"note", world_->plan->note},
              {"strategy", strategy_name(world_->plan->strategy)}});
  return out;
}

std::string LiveRun::status_message(bool described) const {
  json run = describe();
  const bool running = run["state"] == "running";
  json s{{"type", "status"}, {"state", run["state"]}, {"running", running && !over_.load()}, {"paused", paused_.load()},
         {"speed", speed_.load()}};
  if (run.contains("error")) s["error"] = run["error"];
  if (described) s["run"] = std::move(run);
  if (options_.robot) {
    s["robot"] = options_.robot_file;
    std::lock_guard lock(robot_status_mutex_);
    if (!waiting_.empty()) s["waiting"] = waiting_;
    if (!holding_.empty()) s["holding"] = holding_;
  }
  return s.dump();
}

int LiveRun::subscribe(std::function<void(const std::string&)> send) {
  std::lock_guard lock(subscriber_mutex_);
  int n = next_subscriber_++;
  send(status_message(true));
  if (!last_step_.empty()) send(last_step_);
  subscribers_[n] = std::move(send);
  return n;
}

void LiveRun::unsubscribe(int subscriber) {
  std::lock_guard lock(subscriber_mutex_);
  subscribers_.erase(subscriber);
}

void LiveRun::broadcast(const std::string& message) {
  std::lock_guard lock(subscriber_mutex_);
  for (auto& [n, send] : subscribers_) send(message);
}

std::optional<std::string> LiveRun::command(const std::string& text) {
  auto error = [](const std::string& message) { return json{{"type", "error"}, {"message", message}}.dump(); };
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return error("malformed message: expected a JSON object");
  auto type = j.find("type");
  if (type == j.end() || !type->is_string()) return error("the message has no \"type\"");
  const std::string t = *type;
  if (Phase p = phase(); p != Phase::Running)
    return error(t + (p == Phase::Synthesizing ? ": the run is still synthesizing its controller" : ": the run failed; start a new one"));
  if (t == "pulse" || t == "set") {
    auto sensor = j.find("sensor");
    if (sensor == j.end() || !sensor->is_string()) return error(t + ": \"sensor\" must be a sensor's name");
    std::vector<std::string> sensors, all;
    {
      std::lock_guard lock(world_mutex_);
      if (world_) sensors = page_sensors(world_->model), all = world_->model.sensors;
    }
    const std::string name = *sensor;
    if (std::find(sensors.begin(), sensors.end(), name) == sensors.end() && std::find(all.begin(), all.end(), name) != all.end())
      return error(t + ": '" + name + "' is a completion, sensed by the run itself (fastslow: True)");
    if (std::find(sensors.begin(), sensors.end(), sensor->get<std::string>()) == sensors.end()) {
      std::string near = closest_name(*sensor, sensors);
      return error("no sensor '" + sensor->get<std::string>() + "'" + (near.empty() ? "" : "; did you mean '" + near + "'?"));
    }
    if (t == "pulse" && j.contains("seconds") && (!j["seconds"].is_number() || j["seconds"].get<double>() < 0 || j["seconds"].get<double>() > 3600))
      return error("pulse: \"seconds\" must be a number from 0 to 3600");
    if (t == "set" && !(j.contains("value") && j["value"].is_boolean())) return error("set: \"value\" must be true or false");
  } else if (t == "speed") {
    if (!j.contains("value") || !j["value"].is_number() || j["value"].get<double>() < 1 || j["value"].get<double>() > 50)
      return error("speed: \"value\" must be a number from 1 to 50");
  } else if (t == "stay_there") {
    if (!j.contains("value") || !j["value"].is_boolean()) return error("stay_there: \"value\" must be true or false");
  } else if (t != "pause" && t != "resume" && t != "step" && t != "restart") {
    return error("unknown message type '" + t + "' (expected pulse, set, speed, pause, resume, step, restart, stay_there)");
  }

  if (options_.robot) {
    const std::string& robot = options_.robot_file;
    if (t == "pulse" || t == "set") return error(t + ": the sensors are the robot's (" + robot + "), not the page's");
    if (t == "step") return error("step: a real robot runs in real time; pause and resume it instead");
    if (t == "speed" && j["value"].get<double>() != 1) return error("speed: a real robot runs in real time (speed 1 only)");
    if (over_) return error(t + ": the run is over; start a new one");
  }
  {
    std::lock_guard lock(command_mutex_);
    commands_.push_back(std::move(j));
  }
  wake_.notify_all();
  return std::nullopt;
}

void LiveRun::apply(const json& c) {
  const std::string t = c["type"];
  if (t == "pulse") {
    std::lock_guard lock(world_mutex_);
    world_->manual.pulse(c["sensor"], c.value("seconds", options_.pulse_seconds));
  } else if (t == "set") {
    std::lock_guard lock(world_mutex_);
    world_->manual.set(c["sensor"], c["value"].get<bool>());
  } else if (t == "speed") {
    speed_ = static_cast<int>(std::lround(c["value"].get<double>()));
  } else if (t == "pause") {
    paused_ = true;
  } else if (t == "resume") {
    paused_ = false;
  } else if (t == "step") {
    paused_ = true;
    tick_batch(1);
  } else if (t == "restart" || t == "stay_there") {
    try {
      rebuild(c);
    } catch (const InputError& e) {
      broadcast(json{{"type", "error"}, {"message", e.diagnostic().message}, {"rendered", render(e.diagnostic(), "mnemo")}}.dump());
    } catch (const std::exception& e) {
      broadcast(json{{"type", "error"}, {"message", e.what()}}.dump());
    }
  }
  broadcast(status_message());
}

void LiveRun::rebuild(const json& c) {
  std::shared_ptr<const RunPlan> plan;
  {
    std::lock_guard lock(world_mutex_);
    plan = world_->plan;
  }
  if (c["type"] == "stay_there" && c["value"].get<bool>() != options_.stay_there) {
    plan = maker_(c["value"].get<bool>(), child_);  // compiles and synthesizes: may take a while
    options_.stay_there = c["value"].get<bool>();
  }
  std::unique_ptr<World> fresh = build(plan);
  std::lock_guard lock(world_mutex_);
  world_ = std::move(fresh);
  paused_ = false;
}

void LiveRun::tick_batch(int ticks) {
  std::string message, ended;
  {
    std::lock_guard lock(world_mutex_);
    World& w = *world_;
    for (int k = 0; k < ticks; ++k) {
      const bool over = w.duration > 0 ? w.time >= w.duration : !sim::fits_one_run(w.time + 1 / kRate, kRate);
      if (over) {
        ended = w.duration > 0 ? "the scenario's duration is over" : "the run reached its length limit";
        break;
      }
      w.time = static_cast<double>(++w.ticks) / kRate;
      w.manual.advance(w.time);
      if (w.scenario_sensors) w.scenario_sensors->advance(w.time, w.robot->region());
      RunStep step;
      try {
        step = w.run->tick(w.time);
      } catch (const std::exception& e) {  // a symbolic controller's child that died or hung
        ended = std::string("the controller failed: ") + e.what();
        break;
      }
      w.recorder.on_step(*w.run, step);
      add_events(w.pending_events, step.events);
      w.last = std::move(step);
    }
    message = step_message(w);
  }
  if (!message.empty()) {
    {
      std::lock_guard lock(subscriber_mutex_);
      last_step_ = message;
    }
    broadcast(message);
  }
  if (!ended.empty()) {
    paused_ = true;
    broadcast(json{{"type", "end"}, {"reason", ended}}.dump());
    broadcast(status_message());
  }
}

void LiveRun::loop() {
  auto next = std::chrono::steady_clock::now();
  for (;;) {
    std::deque<json> batch;
    {
      std::unique_lock lock(command_mutex_);
      wake_.wait_until(lock, next, [&] { return ending_ || !commands_.empty(); });
      if (ending_) break;
      batch.swap(commands_);
    }
    for (const json& c : batch) apply(c);
    auto now = std::chrono::steady_clock::now();
    if (now < next) continue;  // woken by a command: the period is not over yet
    if (!paused_) tick_batch(speed_);
    next += kPeriod;
    if (next < now) next = now + kPeriod;  // fell behind (a restart recompiled): do not rush to catch up
  }
  std::string reason;
  {
    std::lock_guard lock(command_mutex_);
    reason = end_reason_;
  }
  broadcast(json{{"type", "end"}, {"reason", reason}}.dump());
}

Download LiveRun::download(const std::string& file) const {
  std::lock_guard lock(world_mutex_);
  if (phase_ != Phase::Running)
    throw ApiError(409, "the run " + id_ + (phase_ == Phase::Synthesizing ? " is still synthesizing: nothing to download yet" : " failed: nothing to download"));
  const decompose::Decomposition& d = world_->plan->task.decomposition;
  sim::SimulationResult r = world_->result_so_far();
  if (file == "trace.jsonl") return {"application/x-ndjson", sim::trace_jsonl(r, d.pieces)};
  if (file == "summary.json") return {"application/json", sim::summary_json(r, d.pieces)};
  if (file == "map.svg") return {"image/svg+xml", draw::map_svg(d, r)};
  if (file == "timeline.svg") return {"image/svg+xml", draw::timeline_svg(r, d.pieces)};
  throw ApiError(404, "no download '" + file + "' (expected trace.jsonl, summary.json, map.svg or timeline.svg)");
}

}  // namespace mnemo::studio
