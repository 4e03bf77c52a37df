// LTLMoP's `fastslow: True`: actions and moves that take time, their completion sensed (Raman,
// Piterman and Kress-Gazit, "Provably correct continuous control for high-level robot behaviors
// with actions of arbitrary execution durations", ICRA 2013), as LTLMoP's specCompiler writes it
// (its fast-slow fragments of createJTLVinput.py and parseEnglishToLTL.py).
//
// The robot's outputs become commands: an action proposition a says the action is switched on, the
// region variables say where the robot is heading (r_i: toward piece i). Their completions are
// inputs the robot senses: `<a>_ac` for each action, and where the robot is on variables beside the
// region variables (`sbitK` beside `bitK`, or `<piece>_rc` beside each piece's proposition; c_i: the
// robot is in piece i). The requirements added to the task:
//   env_init      c is a valid code
//   env_trans     c_i & r_i -> X c_i                    (told to stay, the robot stays)
//                 c_i & r_j -> X (c_i | c_j), j a neighbour of i   (a move ends in its target or not yet)
//                 X c is a valid code
//                 a_ac & a -> X a_ac,  !a_ac & !a -> X !a_ac       (a completion follows its command)
//   env_liveness  GF OR_i (r_i & (X c_i | !X r_i))       (a move ends unless its command changes)
//                 GF ((a & X a_ac) | (!a & !X a_ac) | (a <-> !X a)), one for each action a
//   sys_init      r = c (the robot starts heading where it is); r a valid code
//   sys_trans     X c_i -> X (r_i | OR_j r_j), j a neighbour of i (head only next to where it is)
//                 X r is a valid code
// and the task's sentences read so (english/compile.cpp): a goal holds of the commands and of the
// completions alike (X r_kitchen & X c_kitchen, X camera & X camera_ac, as LTLMoP's parseLiveness
// writes it; "not camera" is X !camera & X !camera_ac, where LTLMoP's textual substitution writes
// X !camera & X camera_ac, a goal met by switching off before the camera is off);
// elsewhere a region is where the robot is (c: "always not hall", "you have been in kitchen") and
// an action its command; a sentence's "stay there" is X r = X c (LTLMoP's createStayFormula); the
// robot's start region holds of r (sys_init) and, copied, of c (env_init), as LTLMoP copies it.
// The memories' stay-there conditions are left out (english/compile.cpp says why).
// Where mnemo differs from LTLMoP, on purpose: LTLMoP writes one liveness for all actions together
// (so that one finished action stands for every other); mnemo one per action, as each action ends
// after its duration. LTLMoP reads a region in a safety or a condition as the command unless the
// sentence says "finished"; mnemo as the completion, what "you are in" means once moves take time
// (for "always not hall" both give the same controllers: a robot never sent there never arrives).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "formula/formula.hpp"
#include "gr1/spec.hpp"
#include "ltlmop/region_encoding.hpp"

namespace mnemo::english {

// The completion inputs, as spec variable indices.
struct FastSlowVariables {
  std::vector<int> region_done;                  // beside RegionEncoding::bit_vars(), at the same places
  std::vector<std::pair<int, int>> action_done;  // (action, its completion)
};

// The completion proposition of an action, and of a region variable (bitK -> sbitK, p -> p_rc).
std::string action_completion_name(const std::string& action);
std::string region_completion_name(const std::string& region_variable);

// The region variables' names the encoding of `pieces` will declare in a spec holding `taken`
// (the task's other propositions): their completions are declared, as inputs, before any output.
std::vector<std::string> region_variable_names(const ltlmop::RegionMap& pieces, ltlmop::RegionCoding coding,
                                               const std::vector<std::string>& taken);

class FastSlowEncoding {
 public:
  FastSlowEncoding(const ltlmop::RegionEncoding& encoding, FastSlowVariables vars, SourceLocation option_where);

  // f over the region variables read on their completions instead.
  Formula done(const Formula& on_region_variables) const;
  // The action's completion, or -1 when `action` is no action variable.
  int completion_of(int action) const;
  // X r = X c: head for the piece the robot is in.
  Formula stay() const;
  // The requirements of the header, appended to `spec` (topology and valid codes included: do not
  // add RegionEncoding::add_topology).
  void add_requirements(Gr1Spec& spec) const;

 private:
  const ltlmop::RegionEncoding& encoding_;
  FastSlowVariables vars_;
  SourceLocation where_;  // the `fastslow: True` line
};

}  // namespace mnemo::english
