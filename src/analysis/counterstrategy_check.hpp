// An explicit check that a counterstrategy really defeats the system: no BDDs, every formula
// evaluated on the valuations themselves (formula/formula.hpp CompiledFormula), so it can judge
// the symbolic extraction.
//
// Checked, for the automaton's reachable part (columns matched by name to the specification):
//   - the initial states keep env_init and sys_init; in the standard semantics they share one
//     input and are every output sys_init allows with it (the system may start anywhere allowed);
//     no initial state at all only when some input allowed by env_init has no allowed output;
//   - each state's successors share one input, every edge keeps rho_e, and the successors are
//     exactly the outputs rho_s allows after that input (every answer of the system is covered);
//     a dead end only where some input allowed by rho_e leaves the system no move;
//   - every infinite play keeps each environment liveness infinitely often (no reachable cycle
//     avoids J^e_i) and keeps some system liveness false for ever (no reachable strongly connected
//     part has, for every J^s_j, an edge where it holds).
// Meant for small specifications: it enumerates the outputs of every state.
#pragma once

#include <string>

#include "automaton/controller.hpp"
#include "gr1/spec.hpp"

namespace mnemo::analysis {

struct CounterstrategyCheck {
  bool ok = true;
  std::string problem;  // the first problem found, in words
};

CounterstrategyCheck check_counterstrategy(const Gr1Spec& spec, const Controller& counterstrategy,
                                           InitSemantics semantics);

}  // namespace mnemo::analysis
