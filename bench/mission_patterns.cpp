// mnemo-mission-bench: the mission patterns of issue #21 (Menghi et al., TSE 2019) on the wards map
// (examples/missions/wards.regions: a hall and four rooms around it), one task a pattern: what the
// compiler makes of it (memory propositions, GR(1) variables, BDD nodes of the transition
// relations and of the winning region) and the time to decide realizability and to synthesize the
// controller (Google Benchmark). Realizability itself is asserted by the tests, not here.
//   mnemo-mission-bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "english/compile.hpp"
#include "ltlmop/region_map.hpp"
#include "ltlmop/spec_file.hpp"
#include "synth/synthesis.hpp"

namespace {

struct PatternTask {
  std::string name;  // the catalogue's
  std::vector<std::string> sentences;
};

const std::vector<PatternTask> kTasks = {
    {"visit", {"Visit lab."}},
    {"sequenced_visit", {"Visit office, then lab, then ward."}},
    {"ordered_visit", {"Visit office, lab and ward in this order."}},
    {"strict_ordered_visit", {"Visit office, lab and ward in strict order."}},
    {"fair_visit", {"Visit office, lab and ward fairly."}},
    {"fair_visit_4", {"Visit office, lab, ward and kitchen fairly."}},
    {"patrolling", {"Patrol office, lab and ward."}},
    {"sequenced_patrolling", {"Patrol office, lab and ward in sequence."}},
    {"ordered_patrolling", {"Patrol office, lab and ward in this order."}},
    {"strict_ordered_patrolling", {"Patrol office, lab and ward in strict order."}},
    {"strict_ordered_patrolling_4", {"Patrol office, lab, ward and kitchen in strict order."}},
    {"fair_patrolling", {"Patrol office, lab and ward fairly."}},
    {"fair_patrolling_4", {"Patrol office, lab, ward and kitchen fairly."}},
    {"upper_restricted_avoidance", {"Patrol lab and ward.", "Visit kitchen at most 3 times."}},
    {"lower_restricted_avoidance", {"Visit kitchen at least 3 times."}},
    {"exact_restricted_avoidance", {"Visit kitchen exactly 3 times."}},
    {"future_avoidance", {"Patrol lab and ward.", "Once you have visited office, never go to kitchen."}},
    {"past_avoidance", {"Patrol lab and ward.", "Never go to ward before you have visited kitchen."}},
    {"wait", {"Stay in hall until you have sensed go.", "Infinitely often go.", "Patrol lab and ward."}},
    {"instantaneous_reaction", {"Patrol lab and ward.", "Whenever you are sensing call, do beep."}},
    {"delayed_reaction", {"Patrol lab and ward.", "After each time you have sensed call, do beep eventually."}},
    {"prompt_reaction", {"Patrol lab and ward.", "After each time you have sensed call, do beep next."}},
    {"bound_reaction", {"Patrol lab and ward.", "After each time you have sensed call, do beep within 3 steps."}},
    {"bound_delay", {"Patrol lab and ward.", "After each time you have sensed call, do beep next, and only then."}},
    {"bound_delay_place", {"After each time you have sensed call, go to office next, and only then."}},
};

mnemo::english::CompiledTask compile(const PatternTask& t) {
  std::string text =
      "Sensors:\ngo, 1\ncall, 1\n\nActions:\nbeep, 1\n\nCompileOptions:\nparser: memory\ndecompose: False\n\n"
      "RegionFile:\nwards.regions\n\nSpec:\nRobot starts in hall.\n";
  for (const auto& s : t.sentences) text += s + "\n";
  auto file = mnemo::ltlmop::parse_spec_file(text, std::string(MNEMO_SOURCE_DIR) + "/examples/missions/" + t.name + ".spec");
  return mnemo::english::compile_spec(file, mnemo::ltlmop::read_region_map(file.region_path()));
}

double stat(const mnemo::SynthesisResult& r, const std::string& name) {
  for (const auto& s : r.stats)
    if (s.name == name) return s.value;
  return -1;
}

void synthesis(benchmark::State& state, const PatternTask& t, bool controller) {
  const mnemo::english::CompiledTask task = compile(t);
  mnemo::SynthesisResult last;
  for (auto _ : state) {
    last = mnemo::synthesize(task.spec, {mnemo::InitSemantics::Robotics, controller});
    benchmark::DoNotOptimize(last.realizable);
  }
  if (!last.realizable) state.SkipWithError("unrealizable");
  state.counters["memories"] = static_cast<double>(task.memories.size());
  state.counters["variables"] = task.spec.num_vars();
  state.counters["rho_s_nodes"] = stat(last, "bdd.rho_s.nodes");
  state.counters["rho_e_nodes"] = stat(last, "bdd.rho_e.nodes");
  state.counters["winning_nodes"] = stat(last, "bdd.winning.nodes");
  if (controller && last.controller) state.counters["states"] = static_cast<double>(last.controller->states.size());
}

}  // namespace

int main(int argc, char** argv) {
  for (const auto& t : kTasks) {
    benchmark::RegisterBenchmark(("realizability/" + t.name).c_str(), synthesis, t, false)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("controller/" + t.name).c_str(), synthesis, t, true)->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
