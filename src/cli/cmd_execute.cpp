// `mnemo execute CONTROLLER`: a controller, explicit (.aut) or symbolic, as a step server.
//
// One JSON line in, `{"inputs": {"name": true, ...}}`, one JSON line out, `{"step": k, "inputs":
// {...}, "outputs": {...}, "goal": j}`; the first line gives the initial inputs and is answered with
// the initial outputs. An input left out keeps its value (at the start: the controller chooses it).
// Inputs no move accepts (the environment broke its safety assumption) get `{"error": ...}` with
// the assumptions they break, where known (a symbolic file carries them; for an .aut, --spec), and
// the run stays in its state; so does a line that is not such an object. With --env random it
// drives itself, drawing each step's inputs uniformly among those the assumption allows.
//
// Only the Strategy interface is used: the same loop runs both kinds of controller.
#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <random>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/controllers.hpp"
#include "cli/load_spec.hpp"
#include "exec/monitor.hpp"

namespace mnemo::cli {

namespace {

using Json = nlohmann::ordered_json;

struct ExecuteArgs {
  std::string controller, spec, env, trace;
  long steps = 100;
  std::uint64_t seed = 1;
  bool stats = false;
};

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

class StepServer {
 public:
  StepServer(Strategy& strategy, const RuntimeMonitor* monitor, std::ostream* trace)
      : strategy_(strategy), monitor_(monitor), trace_(trace), inputs_(strategy.num_inputs(), false) {}

  // Answers one request line.
  void answer(const std::string& line) {
    Json request;
    try {
      request = Json::parse(line);
    } catch (const Json::parse_error& e) {
      return error(fmt::format("not a JSON line: {}", e.what()));
    }
    if (!request.is_object() || !request.contains("inputs") || !request["inputs"].is_object())
      return error("expected {\"inputs\": {\"name\": true, ...}}");
    std::vector<bool> inputs = inputs_;
    std::vector<std::pair<int, bool>> given;
    for (const auto& [name, value] : request["inputs"].items()) {
      auto column = input_column(name);
      if (!column) return;
      if (!value.is_boolean()) return error(fmt::format("input '{}' must be true or false", name));
      inputs[static_cast<std::size_t>(*column)] = value.get<bool>();
      given.push_back({*column, value.get<bool>()});
    }
    step(inputs, &given);
  }

  // One step with these inputs (`given`: at the start, the columns fixed; null: all of them).
  void step(const std::vector<bool>& inputs, const std::vector<std::pair<int, bool>>* given = nullptr) {
    if (!state_) {
      std::vector<std::pair<int, bool>> fixed;
      if (given) fixed = *given;
      else
        for (std::size_t k = 0; k < inputs.size(); ++k) fixed.push_back({static_cast<int>(k), inputs[k]});
      auto start = strategy_.start(fixed, {});
      if (!start) return error("no initial state has these inputs");
      state_ = *start;
      return emit();
    }
    const std::vector<int> moves = strategy_.moves(*state_, inputs);
    if (moves.empty()) {
      std::vector<BrokenAssumption> broken = strategy_.broken_assumptions(*state_, inputs);
      if (broken.empty() && monitor_) broken = monitor_->broken_assumptions(*state_, inputs);
      Json list = Json::array();
      for (const BrokenAssumption& a : broken) {
        Json one{{"text", a.requirement}};
        if (!a.where.file.empty())
          one["where"] = a.where.line > 0 ? fmt::format("{}:{}", a.where.file, a.where.line) : a.where.file;
        list.push_back(one);
      }
      Json out{{"error", "no move accepts these inputs: the environment broke its safety assumption"},
               {"step", step_}, {"inputs", names(inputs, 0, strategy_.num_inputs())}, {"assumptions", list}};
      return write(out);
    }
    state_ = moves.front();
    ++step_;
    emit();
  }

  std::optional<int> state() const { return state_; }

 private:
  std::optional<int> input_column(const std::string& name) {
    const auto& vars = strategy_.variables();
    for (std::size_t k = 0; k < strategy_.num_inputs(); ++k)
      if (vars[k] == name) return static_cast<int>(k);
    std::vector<std::string> inputs(vars.begin(), vars.begin() + static_cast<std::ptrdiff_t>(strategy_.num_inputs()));
    std::string message = fmt::format("unknown input '{}'", name);
    const std::string near = closest_name(name, inputs);
    if (!near.empty()) message += fmt::format(" (did you mean '{}'?)", near);
    error(message);
    return std::nullopt;
  }

  Json names(const std::vector<bool>& values, std::size_t from, std::size_t to) const {
    Json out = Json::object();
    for (std::size_t k = from; k < to; ++k) out[strategy_.variables()[k]] = static_cast<bool>(values[k]);
    return out;
  }

  void emit() {
    const std::vector<bool>& v = strategy_.valuation(*state_);
    inputs_.assign(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(strategy_.num_inputs()));
    const std::string rank = strategy_.rank(*state_);
    Json goal = rank;
    if (!rank.empty() && rank.find_first_not_of("0123456789") == std::string::npos) goal = std::stoi(rank);
    write(Json{{"step", step_}, {"inputs", names(v, 0, strategy_.num_inputs())},
               {"outputs", names(v, strategy_.num_inputs(), v.size())}, {"goal", goal}});
  }

  void error(const std::string& message) { write(Json{{"error", message}, {"step", step_}}); }

  void write(const Json& line) {
    const std::string text = line.dump();
    std::cout << text << '\n' << std::flush;
    if (trace_) *trace_ << text << '\n' << std::flush;
  }

  Strategy& strategy_;
  const RuntimeMonitor* monitor_;
  std::ostream* trace_;
  std::optional<int> state_;
  long step_ = 0;
  std::vector<bool> inputs_;  // the last inputs, for a request that leaves some out
};

int run_execute(const ExecuteArgs& args) {
  auto load_start = Clock::now();
  std::optional<LoadedSpec> spec;
  if (!args.spec.empty()) spec = load_spec(args.spec);
  RunnableController controller = read_controller(args.controller, spec ? &spec->spec : nullptr);
  Strategy& strategy = *controller.strategy;
  // An explicit table does not carry its assumptions: the specification names the broken ones.
  std::optional<RuntimeMonitor> monitor;
  if (spec) monitor.emplace(spec->spec, strategy);
  std::ofstream trace_file;
  if (!args.trace.empty()) {
    // Written line by line as the steps come, so that a server stopped at any time leaves its trace.
    trace_file.open(args.trace, std::ios::trunc);
    if (!trace_file) throw InputError(SourceLocation::whole_file(args.trace), "cannot write the trace file");
  }
  StepServer server(strategy, monitor ? &*monitor : nullptr, args.trace.empty() ? nullptr : &trace_file);
  const double load_seconds = seconds_since(load_start);
  if (args.env == "random") {
    std::mt19937_64 rng(args.seed);
    // Each step's cost: drawing the inputs, computing the move and writing its line.
    double step_total = 0, step_max = 0;
    long steps_done = 0;
    auto start = strategy.start({}, {});
    if (!start) {
      std::cerr << "mnemo: the controller has no initial state\n";
      return static_cast<int>(ExitCode::Unrealizable);
    }
    server.step(std::vector<bool>(strategy.valuation(*start).begin(),
                                  strategy.valuation(*start).begin() + static_cast<std::ptrdiff_t>(strategy.num_inputs())));
    for (long k = 0; k < args.steps; ++k) {
      const auto step_start = Clock::now();
      auto inputs = strategy.random_inputs(*server.state(), rng);
      if (!inputs) {
        std::cerr << fmt::format("the environment's assumption allows no next input after step {}: the run ends\n", k);
        break;
      }
      server.step(*inputs);
      const double step_seconds = seconds_since(step_start);
      step_total += step_seconds;
      step_max = std::max(step_max, step_seconds);
      ++steps_done;
    }
    if (args.stats)
      std::cerr << fmt::format("stat execute.kind {}\nstat execute.load_seconds {:.6f}\nstat execute.steps {}\n"
                               "stat execute.step_seconds_mean {:.9f}\nstat execute.step_seconds_max {:.9f}\n",
                               strategy.kind(), load_seconds, steps_done, steps_done ? step_total / steps_done : 0.0,
                               step_max);
    return static_cast<int>(ExitCode::Ok);
  }
  std::string line;
  while (std::getline(std::cin, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    server.answer(line);
  }
  return static_cast<int>(ExitCode::Ok);
}

}  // namespace

Command add_execute_command(CLI::App& parent) {
  auto args = std::make_shared<ExecuteArgs>();
  CLI::App* app = parent.add_subcommand(
      "execute",
      "Run a controller (.aut, or symbolic from 'synth --symbolic') as a step server: one JSON line of inputs "
      "in, one of the move out; or by itself with --env random. Exit 0; bad input: exit 2.");
  app->add_option("CONTROLLER", args->controller, "the controller: a symbolic controller file, or .aut (with --spec)")
      ->required();
  app->add_option("--spec", args->spec,
                  "the specification (.slugsin or .spec): needed for an .aut, and names the broken assumption for it");
  auto* env = app->add_option("--env", args->env, "'random': draw the inputs uniformly among those the assumption allows")
                  ->check(CLI::IsMember({"random"}));
  app->add_option("--steps", args->steps, "steps of a --env random run; default 100")->check(CLI::NonNegativeNumber)->needs(env);
  app->add_option("--seed", args->seed, "seed of a --env random run; default 1")->needs(env);
  app->add_option("--trace", args->trace, "also write every line answered to this file, line by line");
  app->add_flag("--stats", args->stats,
                "with --env random: the load time and each step's cost (drawing the inputs, the move, its line) on stderr");
  return {app, [args] { return run_execute(*args); }};
}

}  // namespace mnemo::cli
