// bench_core: the core of each unrealizable specification of shared/bench/slugsin/ against its
// realizability time (the goal: the core in at most 10 times the realizability time).
//
//   bench_core [--max-slugs-seconds S] [SPEC.slugsin ...]
//
// Without specs: every spec slugs-reference.tsv calls unrealizable whose slugs time is at most S
// (default 3 s). Prints a table: realizability seconds (the engine, realizability only), core
// seconds (encoding once plus delta debugging), their ratio, the checks made and the core's size.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/core.hpp"
#include "analysis/problem.hpp"
#include "diag/diagnostic.hpp"
#include "synth/synthesis.hpp"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

}  // namespace

int main(int argc, char** argv) {
  using namespace mnemo;
  const std::string root = std::string(MNEMO_SHARED_DIR) + "/bench/";
  double max_slugs = 3;
  std::vector<std::string> specs;
  for (int k = 1; k < argc; ++k) {
    std::string a = argv[k];
    if (a == "--max-slugs-seconds" && k + 1 < argc) max_slugs = std::stod(argv[++k]);
    else specs.push_back(a);
  }
  if (specs.empty()) {
    std::ifstream tsv(root + "slugs-reference.tsv");
    if (!tsv) {
      std::fprintf(stderr, "bench_core: no %sslugs-reference.tsv\n", root.c_str());
      return 2;
    }
    std::string line;
    std::getline(tsv, line);
    while (std::getline(tsv, line)) {
      std::istringstream in(line);
      std::string spec, verdict, seconds;
      std::getline(in, spec, '\t');
      std::getline(in, verdict, '\t');
      std::getline(in, seconds, '\t');
      if (verdict != "unrealizable" || seconds.empty() || seconds[0] == '>') continue;
      if (std::stod(seconds) <= max_slugs) specs.push_back(root + "slugsin/" + spec);
    }
  }
  std::printf("%-60s %9s %9s %7s %7s %10s\n", "spec", "real_s", "core_s", "ratio", "checks", "core/total");
  for (const std::string& path : specs) {
    try {
      analysis::Problem p = analysis::load_problem(path);
      auto t = Clock::now();
      SynthesisOptions o;
      o.semantics = p.semantics;
      o.extract_controller = false;
      bool realizable = synthesize(p.spec, o).realizable;
      double real_s = since(t);
      if (realizable) {
        std::printf("%-60s realizable, skipped\n", path.c_str());
        continue;
      }
      t = Clock::now();
      analysis::Core core;
      {
        analysis::SentenceGame game(p);
        core = analysis::find_core(game, false);
      }
      double core_s = since(t);
      std::string name = path.rfind(root, 0) == 0 ? path.substr(root.size() + 8) : path;
      std::printf("%-60s %9.3f %9.3f %7.1f %7ld %5zu/%-4d\n", name.c_str(), real_s, core_s, core_s / real_s,
                  core.checks, core.sentences.size(), p.num_sentences());
      std::fflush(stdout);
    } catch (const InputError& e) {
      std::fprintf(stderr, "%s", render(e.diagnostic()).c_str());
    }
  }
  return 0;
}
