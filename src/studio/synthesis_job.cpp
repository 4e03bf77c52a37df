#include "studio/synthesis_job.hpp"

#include <chrono>
#include <stdexcept>

#include <fmt/format.h>

#include "analysis/explain.hpp"
#include "analysis/problem.hpp"
#include "analysis/repair.hpp"
#include "ltlmop/spec_file.hpp"
#include "synth/result_codec.hpp"
#include "synth/run_synthesis.hpp"

namespace mnemo::studio {

using nlohmann::json;

namespace {

std::size_t transitions_of(const Controller& c) {
  std::size_t n = 0;
  for (const auto& s : c.states) n += s.successors.size();
  return n;
}

json explanation_fields(const analysis::Problem& problem, const analysis::Explanation& e) {
  json core = json::array();
  if (e.core)
    for (int s : e.core->sentences) {
      const analysis::UserSentence& u = problem.sentences[static_cast<std::size_t>(s)];
      core.push_back({{"line", u.where.line}, {"column", u.where.column}, {"text", u.text}});
    }
  return {{"cause", analysis::cause_words(e.classification.cause)},
          {"cause_id", analysis::cause_id(e.classification.cause)},
          {"core", core},
          {"play", e.play}};
}

// The repairs of an unrealizable task, each with the whole repaired text for the page's editor.
json repairs_field(const english::CompiledTask& task, analysis::Problem problem, const analysis::Explanation& e,
                   const RepairRequest& request) {
  problem.file = task.file.path;
  const std::string& text = request.text;
  english::CompileOptions options;
  options.stay_there = request.stay_there;
  const analysis::RereadTask reread = [&](const std::string& edited) {
    return analysis::problem_from_task(
        english::compile_spec(ltlmop::parse_spec_file(edited, task.file.path), task.decomposition.original, options));
  };
  const analysis::RepairReport report = analysis::find_repairs(problem, e, text, reread);
  json j = analysis::repairs_json(problem, report);
  for (std::size_t k = 0; k < report.repairs.size(); ++k)
    j["repairs"][k]["text"] = analysis::repaired_text(text, report.repairs[k]);
  j["words"] = analysis::repairs_text(problem, report);
  return j;
}

}  // namespace

std::function<std::string()> synthesis_work(english::CompiledTask task, bool with_controller, bool symbolic,
                                            std::size_t max_controller, std::optional<RepairRequest> repair,
                                            StrategyKind strategy) {
  return [task = std::move(task), with_controller, symbolic, max_controller, repair = std::move(repair), strategy]() -> std::string {
    auto begin = std::chrono::steady_clock::now();
    RunSynthesis run = synthesize_for_run(task.spec, {InitSemantics::Robotics, symbolic, max_controller, strategy});
    SynthesisResult& r = run.result;
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    json result = {{"realizable", r.realizable}, {"seconds", seconds}, {"states", 0}, {"transitions", 0},
                   {"cause", ""}, {"cause_id", "none"}, {"core", json::array()}, {"play", json::array()},
                   {"diagnostics", json::array()}, {"controller", r.symbolic ? "symbolic" : "explicit"}, {"note", ""},
                   {"strategy", strategy_name(strategy)}};
    if (run.too_large)
      result["note"] = fmt::format("the explicit controller is over {} states and transitions: the run uses the symbolic controller",
                                   max_controller);
    if (r.realizable && r.controller) {
      result["states"] = r.controller->states.size();
      result["transitions"] = transitions_of(*r.controller);
    }
    if (!r.realizable) {
      analysis::Problem problem = analysis::problem_from_task(task);
      analysis::Explanation e = analysis::explain(problem);
      result.update(explanation_fields(problem, e));
      if (repair) result["repair"] = repairs_field(task, problem, e, *repair);
    }
    std::string text = result.dump();
    std::string out = std::to_string(text.size()) + "\n" + text;
    if (with_controller && r.realizable) {
      SynthesisResult controller_only;
      controller_only.realizable = true;
      controller_only.controller = std::move(r.controller);
      controller_only.symbolic = std::move(r.symbolic);
      out += encode_result(controller_only);
    }
    return out;
  };
}

SynthesisAnswer read_synthesis_answer(const std::string& bytes) {
  std::size_t newline = bytes.find('\n');
  if (newline == std::string::npos) throw std::runtime_error("a synthesis answer without its length");
  std::size_t length = std::stoul(bytes.substr(0, newline));
  if (bytes.size() < newline + 1 + length) throw std::runtime_error("a truncated synthesis answer");
  SynthesisAnswer answer;
  answer.result = json::parse(bytes.substr(newline + 1, length));
  std::string_view rest = std::string_view(bytes).substr(newline + 1 + length);
  if (!rest.empty()) {
    SynthesisResult r = decode_result(rest);
    answer.controller = std::move(r.controller);
    answer.symbolic = std::move(r.symbolic);
  }
  return answer;
}

}  // namespace mnemo::studio
