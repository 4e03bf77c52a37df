#include "studio/run_table.hpp"

#include <fmt/format.h>

#include "sim/scenario.hpp"
#include "studio/api_error.hpp"
#include "studio/compile_view.hpp"
#include "studio/synthesis_job.hpp"

namespace mnemo::studio {

using nlohmann::json;

namespace {

// Compiles and synthesizes in a child, waiting for it: a run needs its controller before it starts.
std::shared_ptr<const RunPlan> make_plan(const TaskFolder& folder, TaskRequest request, const ChildLimits& limits, bool symbolic) {
  english::CompiledTask task = compile_request(folder, request);
  ChildJob job(synthesis_work(task, true, symbolic), limits);
  job.wait(limits.seconds + 5);
  if (job.state() != ChildJob::State::Done) throw ApiError(500, "the synthesis failed: " + job.failure());
  SynthesisAnswer answer = read_synthesis_answer(job.answer());
  if (!answer.result.value("realizable", false))
    throw ApiError(400, "the task is unrealizable: " + answer.result.value("cause", std::string()) +
                            " (POST /api/synthesize explains it)");
  if (!answer.controller && !answer.symbolic) throw ApiError(500, "the synthesis gave no controller");
  return std::make_shared<const RunPlan>(
      RunPlan{std::move(task), std::move(answer.controller), std::move(answer.symbolic), answer.result.value("note", std::string())});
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
  {
    std::lock_guard lock(mutex_);
    if (runs_.size() >= kMaxRuns)
      throw ApiError(409, fmt::format("{} runs are open; DELETE /api/runs/ID one first", runs_.size()));
  }
  PlanMaker maker = [&folder = folder_, request, limits = limits_, symbolic](bool stay_there) {
    TaskRequest again = request;
    again.stay_there = stay_there;
    return make_plan(folder, again, limits, symbolic);
  };
  std::shared_ptr<const RunPlan> plan = make_plan(folder_, request, limits_, symbolic);
  std::string id;
  {
    std::lock_guard lock(mutex_);
    id = std::string("r").append(std::to_string(next_++));
  }
  auto run = std::make_shared<LiveRun>(id, maker, plan, std::move(options));
  {
    std::lock_guard lock(mutex_);
    runs_[id] = run;
  }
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
