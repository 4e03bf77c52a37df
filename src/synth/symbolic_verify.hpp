// Whether a symbolic controller implements a specification, checked on BDDs (no enumeration).
//
// The controller's moves are strategy_step.hpp's choice over its sets, so it is correct when those
// sets are a sound GR(1) rank certificate for the specification (Bloem et al., JCSS 2012, Sect. 5):
//   1. its initial conditions, relations and livenesses are the specification's (as functions);
//   2. its start states (strategy_step's, by the semantics) exist as the semantics demands and lie
//      in Z, and Z lies in every goal's Y_j, so a run starts, and every a-step lands, in the domain
//      of the next goal's strategy;
//   3. per goal, Y_j^0 = false, the layers grow, Y_j^{r+1} is the union of the X_{j,r,i}, and
//        X_{j,r,i} <= cpre( (J^s_j & Z') | Y_j^r' | (!J^e_i & X_{j,r,i}') )
//      with the specification's rho_e and rho_s.
// By induction every state a run can reach lies in some X_{j,r,i} (a superset of the reachable
// states, computed without enumerating them), where (3) gives a move satisfying rho_s for every
// input rho_e allows, and the rank (r, i) never grows between goals and falls with every b-step, so
// a run that stays in one goal's layers ends in c-steps, violating J^e_i for ever.
#pragma once

#include <string>

#include "automaton/symbolic_controller.hpp"
#include "gr1/spec.hpp"

namespace mnemo {

struct SymbolicVerifyResult {
  bool ok = true;
  std::string violation;  // the first check that failed, in words
};

// Needs no live BddManager (makes its own). The controller's variables must be the specification's,
// in its order: otherwise InputError naming `path`.
SymbolicVerifyResult verify_symbolic(const Gr1Spec& spec, const SymbolicController& controller, InitSemantics semantics,
                                     const std::string& path);

}  // namespace mnemo
