// A GR(1) specification: the game that mnemo synthesizes a controller for.
//
// Propositions are split between the environment (inputs, the robot's sensors) and the system
// (outputs: actions, customs, memory propositions, region bits). The specification is the implication
//
//     (theta_e & G rho_e & /\_i GF J^e_i)  ->  (theta_s & G rho_s & /\_j GF J^s_j)
//
// with each part kept as the list of requirements it is the conjunction of, each requirement
// remembering where it came from (a line of a .slugsin file, a sentence of a .spec file), so that a
// diagnosis can point back at the user's words. Which propositions each part may read follows slugs:
//   env_init:  unprimed inputs             sys_init: unprimed inputs and outputs
//   env_trans: all unprimed, primed inputs sys_trans, env_liveness, sys_liveness: everything
// A liveness with primes holds on a transition. An empty liveness list means one liveness `true`.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "diag/diagnostic.hpp"
#include "formula/formula.hpp"

namespace mnemo {

enum class Owner { Env, Sys };

// Which initial states the system must win from.
//   Standard (slugs' default): for every input allowed by env_init the system may pick outputs
//     satisfying sys_init from which it wins.
//   Robotics (slugs' --sysInitRoboticsSemantics, LTLMoP's): every state allowed by
//     env_init & sys_init must be winning.
enum class InitSemantics { Standard, Robotics };

struct Variable {
  std::string name;
  Owner owner = Owner::Sys;
};

enum class Part { EnvInit, SysInit, EnvTrans, SysTrans, EnvLiveness, SysLiveness };
inline constexpr std::array<Part, 6> kAllParts = {Part::EnvInit,  Part::SysInit,     Part::EnvTrans,
                                                  Part::SysTrans, Part::EnvLiveness, Part::SysLiveness};

// slugs' section name for a part: "ENV_INIT", ...
const char* section_name(Part p);
// Whether a part may read primed inputs / unprimed outputs / primed outputs (slugs' rules above).
bool part_allows(Part p, Owner owner, bool primed);

struct Requirement {
  Formula formula;
  SourceLocation where;  // the line or sentence it came from
  int origin = -1;       // index of the user's sentence it belongs to (-1: none / background)
};

// A preference among moves, not a requirement: a transition satisfying `transition` (it reads the
// current and the next state) costs 1 + `extra`, every other one 1; where several hold, the first
// counts. The eager strategy ranks its forced layers by this cost instead of by steps
// (synth/eager_layers.hpp): the map's distances (ltlmop/move_lengths.hpp). Verdicts never depend on it.
struct MoveCost {
  Formula transition;
  int extra = 0;  // >= 0
};

struct Gr1Spec {
  // Inputs first, then outputs, each in declaration order: this is also the column order of the
  // controllers written for this specification.
  std::vector<Variable> variables;
  std::array<std::vector<Requirement>, 6> parts;
  std::vector<MoveCost> move_costs;  // empty: every move costs 1 (the eager layers rank by steps)

  std::vector<Requirement>& operator[](Part p) { return parts[static_cast<std::size_t>(p)]; }
  const std::vector<Requirement>& operator[](Part p) const { return parts[static_cast<std::size_t>(p)]; }

  int num_vars() const { return static_cast<int>(variables.size()); }
  std::vector<int> inputs() const;   // variable indices owned by the environment
  std::vector<int> outputs() const;  // variable indices owned by the system
  std::vector<std::string> names() const;
  std::optional<int> find(const std::string& name) const;

  // Appends a variable, keeping inputs before outputs (a new input is placed after the last input and
  // the atoms of every requirement are renumbered). Returns its index.
  int add_variable(const std::string& name, Owner owner);

  // The conjunction of a part (true when empty); for livenesses, the list with `true` when empty.
  Formula conjunction(Part p) const;
  std::vector<Formula> livenesses(Part p) const;
};

// Checks the slugs rules for which propositions each part may read; throws InputError at the
// requirement's location naming the first offending proposition.
void check_parts(const Gr1Spec& spec);

}  // namespace mnemo
