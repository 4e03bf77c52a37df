// An explicit oracle for the meaning of mission-pattern sentences (issue #21), independent of the
// compiler: it reads nothing of src/english but the Translation it is handed.
//
// 1. LTL over lassos. A lasso is a finite prefix and a loop of steps; a step says which one place the
//    robot is in (or "elsewhere", in none of the task's places) and which sensors and actions hold.
//    An LTL formula (G F X U W and the Boolean connectives) is evaluated on the lasso's positions by
//    the usual fixpoints: U as the least solution of  a U b = b | (a & X(a U b)), G as the greatest
//    of  G a = a & X G a, iterated around the loop until stable (the lasso's word is ultimately
//    periodic, so each position's value is that of the infinite word from it).
// 2. "Can be extended with memory values to a run of the compiled GR(1) formulas": the product of
//    the lasso's positions with every valuation of the memory propositions, with an edge where the
//    compiled transition formulas hold between the two states, the initial nodes those allowed by
//    the initial formulas; the lasso is extendable exactly when a reachable strongly connected part
//    of this graph (necessarily over the loop's positions) has, for each liveness, an edge inside it
//    on which it holds (then one cycle covers every such edge). The memories need not repeat with
//    the lasso's period, which is why this is a graph search and not a guess per position.
//    The stay atom is read as what the pipeline encodes it as: the place does not change.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "english/meaning.hpp"

namespace mnemo::english::oracle {

// ---- LTL syntax trees -------------------------------------------------------------------------

enum class LtlOp { True, False, In, Entered, Prop, Not, And, Or, Implies, Next, Until, WeakUntil, Globally, Finally };

struct LtlNode;
using Ltl = std::shared_ptr<const LtlNode>;

struct LtlNode {
  LtlOp op = LtlOp::True;
  int var = -1;  // In / Entered: the region's variable; Prop: a sensor's or action's variable
  Ltl a, b;
};

Ltl l_true();
Ltl l_false();
Ltl in(int region);       // the robot is in the region
Ltl entered(int region);  // the robot is in the region and was not at the position before
Ltl prop(int var);        // a sensor or an action holds
Ltl l_not(Ltl a);
Ltl l_and(Ltl a, Ltl b);
Ltl l_and(const std::vector<Ltl>& parts);
Ltl l_or(Ltl a, Ltl b);
Ltl l_implies(Ltl a, Ltl b);
Ltl X(Ltl a);
Ltl U(Ltl a, Ltl b);
Ltl W(Ltl a, Ltl b);  // weak until: a U b, or a forever
Ltl G(Ltl a);
Ltl F(Ltl a);

std::string to_text(const Ltl& f, const std::vector<std::string>& names);

// ---- lassos -------------------------------------------------------------------------------------

struct Step {
  int place = -1;           // the region's variable, -1: elsewhere
  std::vector<bool> props;  // by variable: sensors and actions (other entries ignored)
};

struct Lasso {
  std::vector<Step> prefix, loop;  // loop not empty
};

std::string to_text(const Lasso& lasso, const Vocabulary& vocabulary);

// The truth value of f on the lasso's word from its position `position` (0: the first step).
bool holds(const Ltl& f, const Lasso& lasso, int position = 0);

// Whether, from `position` on, the numbers of entries into `places` never differ by more than one
// (an entry: the robot is in the place and was not at the position before). Checked by walking the
// lasso with the differences of the counts, which stay in {0, 1} above their minimum or fail, until
// a (position, differences) pair repeats.
bool entry_counts_within_one(const Lasso& lasso, const std::vector<int>& places, int position);

// Whether memory values exist that make the lasso a run of every initial, transition and liveness
// formula of the translation (environment and system parts as one conjunction).
bool extendable(const Translation& translation, const Lasso& lasso);

}  // namespace mnemo::english::oracle
