#include "studio/run_table.hpp"

#include <fmt/format.h>

#include "robot/robot_config.hpp"
#include "exec/task_model.hpp"
#include "sim/scenario.hpp"
#include "studio/api_error.hpp"
#include "studio/compile_view.hpp"
#include "studio/child_main.hpp"
#include "studio/synthesis_job.hpp"

namespace mnemo::studio {

using nlohmann::json;

namespace {

// Compiles and synthesizes in a child, waiting for it on the run's own thread: a run needs its
// controller before it starts.
std::shared_ptr<const RunPlan> make_plan(const TaskFolder& folder, TaskRequest request, const ChildLimits& limits, bool symbolic,
                                         ChildSlot& slot) {
  english::CompiledTask task = compile_request(folder, request);
  auto job = std::make_shared<ChildJob>("synthesize", synthesis_input(folder, request, true, symbolic), limits);
  const bool held = slot.hold(job);
  job->wait(limits.seconds + 5);
  slot.release();
  if (!held || job->state() == ChildJob::State::Cancelled) throw ApiError(409, "the run was ended while it synthesized");
  if (job->state() != ChildJob::State::Done) throw ApiError(500, "the synthesis failed: " + job->failure());
  SynthesisAnswer answer = read_synthesis_answer(job->answer());
  if (!answer.result.value("realizable", false))
    throw ApiError(400, "the task is unrealizable: " + answer.result.value("cause", std::string()) +
                            " (POST /api/synthesize explains it)");
  if (!answer.controller && !answer.symbolic) throw ApiError(500, "the synthesis gave no controller");
  return std::make_shared<const RunPlan>(
      RunPlan{std::move(task), std::move(answer.controller), std::move(answer.symbolic), answer.result.value("note", std::string()),
              request.strategy});
}

const char* transport_name(robot::Transport t) {
  switch (t) {
    case robot::Transport::Rosbridge: return "rosbridge";
    case robot::Transport::Ros1: return "ros1";
    case robot::Transport::Jsonl: return "jsonl";
    case robot::Transport::Sim: return "sim";
  }
  return "sim";
}

// A robot moves only on a request that names it in "confirm_robot" (the page asks the user first,
// the robot's name and transport shown): without it, 428 with what to show.
void require_confirmation(const json& body, const robot::RobotConfig& config, const std::string& path) {
  auto it = body.find("confirm_robot");
  if (it != body.end() && it->is_string() && *it == path) return;
  std::string address = config.transport == robot::Transport::Rosbridge ? config.url
                        : config.transport == robot::Transport::Ros1 ? (config.master_uri.empty() ? "the ROS master of ROS_MASTER_URI" : config.master_uri)
                        : config.transport == robot::Transport::Jsonl    ? (config.address.empty() ? "a program of its own" : config.address)
                                                                          : "the built-in simulator";
  json robot = {{"file", path}, {"name", std::filesystem::path(path).stem().string()},
                {"transport", transport_name(config.transport)}, {"address", address}};
  throw ApiError(428,
                 fmt::format("starting the robot {} ({}, {}) needs its confirmation: send \"confirm_robot\": \"{}\" "
                             "(the page asks the user first)",
                             robot["name"].get<std::string>(), robot["transport"].get<std::string>(), address, path),
                 {}, {{"confirm", robot}});
}

LiveRunOptions run_options(const TaskFolder& folder, const json& body, bool stay_there) {
  LiveRunOptions o;
  o.stay_there = stay_there;
  if (auto it = body.find("speed"); it != body.end()) {
    if (!it->is_number() || it->get<double>() < 1 || it->get<double>() > 50)
      throw ApiError(400, "'speed' must be a number from 1 to 50");
    o.speed = static_cast<int>(std::lround(it->get<double>()));
  }
  if (auto it = body.find("pulse_seconds"); it != body.end()) {
    if (!it->is_number() || it->get<double>() < 0 || it->get<double>() > 3600)
      throw ApiError(400, "'pulse_seconds' must be a number from 0 to 3600");
    o.pulse_seconds = it->get<double>();
  }
  if (auto it = body.find("scenario"); it != body.end() && !it->is_null()) {
    if (!it->is_string()) throw ApiError(400, "'scenario' must be the path of a scenario .json file");
    std::string path = *it;
    o.scenario = sim::parse_scenario(folder.read(path), path);
  }
  if (auto it = body.find("robot"); it != body.end() && !it->is_null()) {
    if (!it->is_string()) throw ApiError(400, "'robot' must be the path of a ROBOT.json file (docs/robots.md)");
    const std::string path = *it;
    // Located errors (file:line:column) come out as InputError: a 400 as compile errors are.
    robot::RobotConfig config = robot::parse_robot_config(folder.read(path), path);
    require_confirmation(body, config, path);
    // The scenario a sim robot's file names is the task folder's too, relative to the file.
    if (config.transport == robot::Transport::Sim)
      config.scenario =
          folder.resolve(std::filesystem::path(config.scenario).lexically_normal().generic_string(), "the robot's scenario").string();
    // A jsonl robot's program starts in the file's folder: the task folder's, not the studio's own.
    if (config.transport == robot::Transport::Jsonl && !config.command.empty()) config.path = folder.resolve(path).string();
    o.robot = std::make_shared<const robot::RobotConfig>(std::move(config));
    o.robot_file = path;
    for (const char* key : {"scenario", "start"})
      if (body.contains(key) && !body[key].is_null())
        throw ApiError(400, fmt::format("'{}' cannot go with 'robot': the robot's sensors are read and it starts where it is", key));
    if (o.speed != 1) throw ApiError(400, "'speed' must be 1 with 'robot': a real robot runs in real time");
  }
  if (auto it = body.find("on_violation"); it != body.end() && !it->is_null()) {
    if (!it->is_string() || (*it != "stop" && *it != "wait"))
      throw ApiError(400, "'on_violation' must be \"stop\" or \"wait\"");
    o.stop_on_violation = *it == "stop";
  }
  if (auto it = body.find("start"); it != body.end() && !it->is_null()) {
    if (it->is_string()) {
      o.start_region = it->get<std::string>();
    } else if (it->is_object() && it->contains("x") && it->contains("y") && (*it)["x"].is_number() && (*it)["y"].is_number()) {
      o.start_point = Pose{(*it)["x"].get<double>(), (*it)["y"].get<double>()};
    } else {
      throw ApiError(400, "'start' must be a region's name or {\"x\": number, \"y\": number}");
    }
  }
  return o;
}

}  // namespace

json RunTable::create(const json& body) {
  TaskRequest request = task_request(body);
  LiveRunOptions options = run_options(folder_, body, request.stay_there);
  options.controller_memory_bytes = limits_.memory_bytes;
  bool symbolic = false;  // as `mnemo simulate --symbolic`; without it, symbolic only when too large
  if (auto it = body.find("symbolic"); it != body.end() && !it->is_null()) {
    if (!it->is_boolean()) throw ApiError(400, "'symbolic' must be true or false");
    symbolic = *it;
  }
  // A task that does not compile, or a robot file that does not fit it, is a located 400 at once.
  const english::CompiledTask task = compile_request(folder_, request);
  if (options.robot) robot::check_robot_config(*options.robot, task_execution_model(task));
  PlanMaker maker = [&folder = folder_, request, limits = limits_, symbolic](bool stay_there, ChildSlot& child) {
    TaskRequest again = request;
    again.stay_there = stay_there;
    return make_plan(folder, again, limits, symbolic, child);
  };
  std::lock_guard lock(mutex_);
  // Failed runs stay for GET (a script reads why) but hold no thread: they do not count as open,
  // and past kMaxRuns of them some are dropped.
  std::size_t open = 0, failed = 0;
  for (const auto& [id, run] : runs_) (run->phase() == LiveRun::Phase::Failed ? failed : open)++;
  if (open >= kMaxRuns) throw ApiError(409, fmt::format("{} runs are open; DELETE /api/runs/ID one first", open));
  for (auto it = runs_.begin(); failed > kMaxRuns && it != runs_.end();) {
    if (it->second->phase() == LiveRun::Phase::Failed) {
      it = runs_.erase(it);
      --failed;
    } else {
      ++it;
    }
  }
  std::string id = std::string("r").append(std::to_string(next_++));
  auto run = std::make_shared<LiveRun>(id, std::move(maker), std::move(options));
  runs_[id] = run;
  return run->describe();
}

std::shared_ptr<LiveRun> RunTable::find(const std::string& id) const {
  std::lock_guard lock(mutex_);
  auto it = runs_.find(id);
  if (it == runs_.end()) throw ApiError(404, "no run '" + id + "'");
  return it->second;
}

json RunTable::status(const std::string& id) const { return find(id)->describe(); }

json RunTable::remove(const std::string& id) {
  std::shared_ptr<LiveRun> run;
  {
    std::lock_guard lock(mutex_);
    auto it = runs_.find(id);
    if (it == runs_.end()) throw ApiError(404, "no run '" + id + "'");
    run = it->second;
    runs_.erase(it);
  }
  run->end("the run was deleted");
  return {{"run", id}, {"deleted", true}};
}

Download RunTable::download(const std::string& id, const std::string& file) const { return find(id)->download(file); }

void RunTable::end_all(const std::string& reason) {
  std::map<std::string, std::shared_ptr<LiveRun>> runs;
  {
    std::lock_guard lock(mutex_);
    runs.swap(runs_);
  }
  for (auto& [id, run] : runs) run->end(reason);
}

}  // namespace mnemo::studio
