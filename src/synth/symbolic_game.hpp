// The GR(1) game of a specification as BDDs: initial conditions, transition relations, livenesses,
// and the controllable predecessor the fixpoint is built from.
//
// Variable k of the specification is BuDDy variable 2k in the current state and 2k+1 in the next
// (BddManager). Formulas are shared DAGs, so encoding memoizes on the node and walks iteratively:
// a `$` buffer that doubles a subformula costs one BDD, not an exponential tree.
//
//   cpre(Q)(v) = forall x'. rho_e(v, x') -> exists y'. rho_s(v, x', y') & Q(v, x', y')
//
// is the set of states from which the system can force the next transition into Q, whatever input the
// environment picks; where rho_e allows no x' at all the system wins vacuously.
#pragma once

#include <unordered_map>
#include <vector>

#include <bdd.h>

#include "gr1/spec.hpp"
#include "synth/bdd_manager.hpp"
#include "synth/transition_partition.hpp"

namespace mnemo {

class SymbolicGame {
 public:
  // Needs a live BddManager for spec.num_vars() propositions.
  explicit SymbolicGame(const Gr1Spec& spec);
  ~SymbolicGame();
  SymbolicGame(const SymbolicGame&) = delete;
  SymbolicGame& operator=(const SymbolicGame&) = delete;

  // Memo from formula node to its BDD, shared by every requirement of one specification.
  using EncodeMemo = std::unordered_map<const FormulaNode*, bdd>;
  static bdd encode(const Formula& f, EncodeMemo& memo);

  // Q over current-state variables -> the same set read in the next state, and back.
  bdd prime(const bdd& current) const;
  bdd unprime(const bdd& next) const;

  // `target` may read current and next variables (transition-based livenesses do).
  bdd cpre(const bdd& target) const { return force(system_can(target)); }
  // The two halves of cpre: exists y'. rho_s & target, then forall x'. rho_e -> that. Since the
  // first distributes over |, the fixpoint computes it once for the parts of a target that stay
  // fixed while X iterates.
  bdd system_can(const bdd& target) const;
  bdd force(const bdd& system_can) const;

  // Splits rho_s and rho_e, where larger than `max_cluster_nodes`, into conjunctive partitions of
  // their requirements' top-level conjuncts (transition_partition.hpp), which system_can and force
  // then use. A relation split into several clusters gives its monolithic BDD up: sys_trans or
  // env_trans becomes bddfalse, and is read through sys_trans_at / env_trans_at. Kept alive, the
  // monolithic BDD would fill the node table and steer every reordering toward a diagram nothing
  // reads (factory_assembly_7x5_2_10: rho_e 139 000 nodes against 7 200 in its clusters). A later
  // assignment to env_trans or sys_trans (a game over some requirements only) is noticed, and the
  // monolithic relation used again; calling this again splits anew.
  void partition_transitions(int max_cluster_nodes);
  const TransitionPartition& sys_partition() const { return sys_partition_; }
  const TransitionPartition& env_partition() const { return env_partition_; }

  // rho_s and rho_e restricted to a state (a cube over every current-state variable): BDDs over the
  // next-state variables, whether or not the relation is partitioned.
  bdd sys_trans_at(const bdd& state) const;
  bdd env_trans_at(const bdd& state) const;
  // The relations as the conjunctions they are read as: the clusters where split, else the one BDD
  // (what a symbolic controller saves, symbolic_export.hpp).
  std::vector<bdd> sys_trans_conjuncts() const;
  std::vector<bdd> env_trans_conjuncts() const;

  const Gr1Spec& spec;
  bdd env_init, sys_init, env_trans, sys_trans;
  std::vector<bdd> env_liveness, sys_liveness;  // never empty (an empty list is one `true`)
  bdd inputs, outputs;                          // cubes of the current-state variables
  bdd next_inputs, next_outputs;                // cubes of the primed ones

 private:
  std::vector<Formula> env_conjuncts_, sys_conjuncts_;  // top-level conjuncts of the requirements
  // Whether a side is read through its partition: split, and not assigned since.
  bool sys_split() const { return sys_partition_.clusters() > 1 && sys_trans == sys_partitioned_; }
  bool env_split() const { return env_partition_.clusters() > 1 && env_trans == env_partitioned_; }

  TransitionPartition env_partition_, sys_partition_;
  // What env_trans and sys_trans held right after partitioning (bddfalse where given up).
  bdd env_partitioned_ = bddfalse, sys_partitioned_ = bddfalse;
  bddPair* to_next_ = nullptr;
  bddPair* to_current_ = nullptr;
};

}  // namespace mnemo
