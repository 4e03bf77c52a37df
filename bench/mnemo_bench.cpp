// mnemo-bench: GR(1) realizability (and optionally controller extraction) of one slugsin file,
// for bench/run-slugsin.sh. Prints one line of key=value fields:
//   RESULT: realizable seconds=1.23 peak_mib=25.1 [extraction_seconds=... with_extraction_seconds=... states=...]
// (with --extract, a second run keeps the strategy and extracts; extraction_seconds is that phase).
// then, with --stats, the engine's figures one a line. Exit 0 realizable, 1 unrealizable, 2 bad input.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include "diag/diagnostic.hpp"
#include "io/slugsin.hpp"
#include "synth/portfolio.hpp"
#include "synth/synthesis.hpp"

namespace {

// With --jobs the work is done in child processes; their user time is added (RUSAGE_CHILDREN
// counts the reaped ones) and so are their peaks (portfolio.peak_mib_sum: an upper bound).
double cpu_seconds() {
  double total = 0;
  for (int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
    rusage usage{};
    getrusage(who, &usage);
    total += static_cast<double>(usage.ru_utime.tv_sec) + static_cast<double>(usage.ru_utime.tv_usec) * 1e-6;
  }
  return total;
}

double peak_mib(const mnemo::SynthesisResult& r) {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  double mib = static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: KiB
  for (const mnemo::SynthesisStat& s : r.stats)
    if (s.name == "portfolio.peak_mib_sum") mib += s.value;
  return mib;
}

int usage() {
  std::fprintf(stderr, "usage: mnemo-bench FILE.slugsin [--extract] [--robotics] [--stats] [--cluster-nodes N] [--reorder-once] [--force-order] [--jobs N]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string file;
  bool extract = false, stats = false;
  mnemo::SynthesisOptions options;
  int jobs = 1;
  for (int a = 1; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--extract")) extract = true;
    else if (!std::strcmp(argv[a], "--robotics")) options.semantics = mnemo::InitSemantics::Robotics;
    else if (!std::strcmp(argv[a], "--stats")) stats = true;
    else if (!std::strcmp(argv[a], "--reorder-once")) options.reorder_after_encoding = true;
    else if (!std::strcmp(argv[a], "--force-order")) options.force_order = true;
    else if (!std::strcmp(argv[a], "--cluster-nodes") && a + 1 < argc) options.cluster_nodes = std::atoi(argv[++a]);
    else if (!std::strcmp(argv[a], "--jobs") && a + 1 < argc) jobs = std::atoi(argv[++a]);
    else if (argv[a][0] == '-' || !file.empty()) return usage();
    else file = argv[a];
  }
  if (file.empty()) return usage();
  try {
    mnemo::Gr1Spec spec = mnemo::read_slugsin(file);
    options.extract_controller = false;
    mnemo::PortfolioOptions portfolio;
    portfolio.configurations = mnemo::portfolio_configurations(options, jobs);
    auto start = std::chrono::steady_clock::now();
    mnemo::SynthesisResult r = mnemo::synthesize_portfolio(spec, portfolio);
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("RESULT: %s seconds=%.3f peak_mib=%.1f cpu=%.3f", r.realizable ? "realizable" : "unrealizable",
                seconds, peak_mib(r), cpu_seconds());
    if (extract && r.realizable) {
      start = std::chrono::steady_clock::now();
      for (mnemo::SynthesisOptions& c : portfolio.configurations) c.extract_controller = true;
      mnemo::SynthesisResult full;
      try {
        full = mnemo::synthesize_portfolio(spec, portfolio);
      } catch (const mnemo::ControllerTooLarge& e) {
        std::printf(" extraction=too_large states_built=%zu transitions_built=%zu\n", e.states, e.transitions);
        return 0;
      }
      double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      double extraction = 0;
      for (const mnemo::SynthesisStat& s : full.stats)
        if (s.name == "time.extraction") extraction = s.value;
      std::printf(" extraction_seconds=%.3f with_extraction_seconds=%.3f states=%zu peak_mib=%.1f", extraction, total,
                  full.controller->states.size(), peak_mib(full));
      if (stats) r = std::move(full);
    }
    std::printf("\n");
    if (stats)
      for (const mnemo::SynthesisStat& s : r.stats) std::printf("%s %g\n", s.name.c_str(), s.value);
    return r.realizable ? 0 : 1;
  } catch (const mnemo::InputError& e) {
    std::fprintf(stderr, "%s\n", mnemo::render(e.diagnostic()).c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mnemo-bench: internal error: %s\n", e.what());
    return 3;
  }
}
