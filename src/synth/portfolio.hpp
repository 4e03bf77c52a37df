// A portfolio of synthesis configurations raced on separate cores; the first answer is kept.
//
// BuDDy's dynamic reordering makes the time one configuration takes erratic from one specification
// to the next: with the cluster budget at 2000 nodes amba_09 takes over 60 s and at 1000 about 30 s,
// while cinderella n7c1_33 goes the other way; from FORCE's order cinderella n7c1_33 takes 52
// against 84 s and amba_04 13 against 0.5 s. Racing configurations gives, in wall time, the best
// of them on every specification (the idea of portfolio SAT solvers such as ManySAT), less what the
// processes cost each other in memory bandwidth; the memory they hold adds up, so `mnemo synth`
// races only when asked (README, `--jobs`, has the measurements).
//
// Every configuration computes the same winning region and the same controller (extraction reads
// the sets, not the shapes of their BDDs: tests/synth/test_portfolio.cpp), so the result does not
// depend on which one won. Each run is a child process (fork), since BuDDy keeps its node table in
// globals and cannot run twice in one process; the winner sends its result through a pipe
// (result_codec.hpp) and the others are killed. A configuration starts only after the ones before
// it have run for `stagger_seconds` without an answer, so that a specification that is quick anyway
// costs one process and its memory. Children die with their parent (PR_SET_PDEATHSIG), so a killed
// `mnemo synth` leaves none behind. POSIX (fork, pipe, poll) and Linux (prctl) only.
#pragma once

#include <vector>

#include "synth/synthesis.hpp"

namespace mnemo {

struct PortfolioOptions {
  std::vector<SynthesisOptions> configurations;  // raced in this order of start
  double stagger_seconds = 1.0;
};

// The configurations for `jobs` processes around `base`: base itself, then variations of it
// measured to complement it: cluster budget 1000, the other starting variable order
// (variable_order.hpp), budgets 500 and 0 (synthesis.hpp). jobs <= 1 gives base alone.
std::vector<SynthesisOptions> portfolio_configurations(const SynthesisOptions& base, int jobs);

// The first result of the raced configurations, with the stats of the run that gave it and
// "portfolio.winner" (its index), "portfolio.processes" (how many were started),
// "portfolio.cpu_seconds" (user and system time of them all) and "portfolio.peak_mib_sum" (the sum
// of their peak resident sizes: an upper bound on what they held at once). With one configuration
// it runs in this process, as synthesize() does. Throws std::runtime_error when every run failed
// (the first failure's message), std::system_error when no process could be started.
SynthesisResult synthesize_portfolio(const Gr1Spec& spec, const PortfolioOptions& options);

}  // namespace mnemo
