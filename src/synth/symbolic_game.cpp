#include "synth/symbolic_game.hpp"

#include <unordered_map>
#include <utility>

namespace mnemo {

namespace {

// A balanced tree of conjunctions keeps the intermediate products small; conjoining thousands of
// requirements one by one onto a growing relation costs more.
bdd conjoin(std::vector<bdd> layer) {
  if (layer.empty()) return bddtrue;
  while (layer.size() > 1) {
    std::vector<bdd> next;
    for (std::size_t k = 0; k + 1 < layer.size(); k += 2) next.push_back(layer[k] & layer[k + 1]);
    if (layer.size() % 2) next.push_back(layer.back());
    layer = std::move(next);
  }
  return layer.front();
}

bdd cube(const std::vector<int>& props, bool primed) {
  bdd c = bddtrue;
  for (int k : props) c &= bdd_ithvar(primed ? BddManager::primed(k) : BddManager::unprimed(k));
  return c;
}

}  // namespace

SymbolicGame::SymbolicGame(const Gr1Spec& s) : spec(s) {
  to_next_ = bdd_newpair();
  to_current_ = bdd_newpair();
  for (int k = 0; k < spec.num_vars(); ++k) {
    bdd_setpair(to_next_, BddManager::unprimed(k), BddManager::primed(k));
    bdd_setpair(to_current_, BddManager::primed(k), BddManager::unprimed(k));
  }
  inputs = cube(spec.inputs(), false);
  outputs = cube(spec.outputs(), false);
  next_inputs = cube(spec.inputs(), true);
  next_outputs = cube(spec.outputs(), true);

  EncodeMemo memo;
  auto requirements = [&](Part p) {
    std::vector<bdd> r;
    for (const Requirement& q : spec[p]) r.push_back(encode(q.formula, memo));
    return r;
  };
  // The relations are built from whole requirements, as before partitions existed: conjoining
  // the top-level conjuncts instead led the reorderings elsewhere (lift50: rho_e 431 -> 13 013 nodes,
  // 1.2 -> 2.5 s). The conjuncts are kept as formulas for partition_transitions.
  for (const Requirement& q : spec[Part::EnvTrans])
    for (Formula& f : top_level_conjuncts(q.formula)) env_conjuncts_.push_back(std::move(f));
  for (const Requirement& q : spec[Part::SysTrans])
    for (Formula& f : top_level_conjuncts(q.formula)) sys_conjuncts_.push_back(std::move(f));
  env_init = conjoin(requirements(Part::EnvInit));
  sys_init = conjoin(requirements(Part::SysInit));
  env_trans = conjoin(requirements(Part::EnvTrans));
  sys_trans = conjoin(requirements(Part::SysTrans));
  for (const Formula& f : spec.livenesses(Part::EnvLiveness)) env_liveness.push_back(encode(f, memo));
  for (const Formula& f : spec.livenesses(Part::SysLiveness)) sys_liveness.push_back(encode(f, memo));
}

SymbolicGame::~SymbolicGame() {
  bdd_freepair(to_next_);
  bdd_freepair(to_current_);
}

bdd SymbolicGame::encode(const Formula& root, EncodeMemo& done) {
  // Post-order over the DAG with an explicit stack: formulas can be deep (long conjunctions).
  std::vector<std::pair<const FormulaNode*, bool>> stack{{root.get(), false}};
  while (!stack.empty()) {
    auto [node, children_done] = stack.back();
    stack.pop_back();
    if (done.count(node)) continue;
    if (!children_done && (node->lhs || node->rhs)) {
      stack.push_back({node, true});
      if (node->rhs) stack.push_back({node->rhs.get(), false});
      if (node->lhs) stack.push_back({node->lhs.get(), false});
      continue;
    }
    auto arg = [&](const Formula& f) -> const bdd& { return done.at(f.get()); };
    bdd r;
    switch (node->op) {
      case Op::False: r = bddfalse; break;
      case Op::True: r = bddtrue; break;
      case Op::Atom:
        r = bdd_ithvar(node->primed ? BddManager::primed(node->var) : BddManager::unprimed(node->var));
        break;
      case Op::Not: r = !arg(node->lhs); break;
      case Op::And: r = arg(node->lhs) & arg(node->rhs); break;
      case Op::Or: r = arg(node->lhs) | arg(node->rhs); break;
      case Op::Xor: r = arg(node->lhs) ^ arg(node->rhs); break;
      case Op::Implies: r = arg(node->lhs) >> arg(node->rhs); break;
      case Op::Iff: r = bdd_biimp(arg(node->lhs), arg(node->rhs)); break;
    }
    done.emplace(node, r);
  }
  return done.at(root.get());
}

bdd SymbolicGame::prime(const bdd& current) const { return bdd_replace(current, to_next_); }
bdd SymbolicGame::unprime(const bdd& next) const { return bdd_replace(next, to_current_); }

void SymbolicGame::partition_transitions(int max_cluster_nodes) {
  std::vector<int> primed_inputs, primed_outputs;
  for (int k : spec.inputs()) primed_inputs.push_back(BddManager::primed(k));
  for (int k : spec.outputs()) primed_outputs.push_back(BddManager::primed(k));
  EncodeMemo memo;
  auto split = [&](bdd& relation, bdd& partitioned, TransitionPartition& partition, bool was_split,
                   const std::vector<Formula>& conjuncts, const std::vector<int>& quantified) {
    partition = TransitionPartition();
    // A relation within the budget is one cluster: the monolithic relation. One given up by an
    // earlier split is over the budget.
    if (was_split || bdd_nodecount(relation) > max_cluster_nodes) {
      std::vector<bdd> parts;
      for (const Formula& f : conjuncts) parts.push_back(encode(f, memo));
      partition = TransitionPartition(parts, quantified, max_cluster_nodes);
      if (partition.clusters() > 1) relation = bddfalse;
      else if (was_split) relation = partition.whole();
    }
    partitioned = relation;
  };
  split(sys_trans, sys_partitioned_, sys_partition_, sys_split(), sys_conjuncts_, primed_outputs);
  split(env_trans, env_partitioned_, env_partition_, env_split(), env_conjuncts_, primed_inputs);
}

bdd SymbolicGame::system_can(const bdd& target) const {
  if (sys_split()) return sys_partition_.exists_and(target);
  return bdd_appex(sys_trans, target, bddop_and, next_outputs);
}

bdd SymbolicGame::force(const bdd& can) const {
  if (env_split()) return env_partition_.forall_implies(can);
  return bdd_appall(env_trans, can, bddop_imp, next_inputs);
}

bdd SymbolicGame::sys_trans_at(const bdd& state) const {
  return sys_split() ? sys_partition_.restricted_to(state) : bdd_restrict(sys_trans, state);
}

bdd SymbolicGame::env_trans_at(const bdd& state) const {
  return env_split() ? env_partition_.restricted_to(state) : bdd_restrict(env_trans, state);
}

std::vector<bdd> SymbolicGame::sys_trans_conjuncts() const {
  return sys_split() ? sys_partition_.cluster_list() : std::vector<bdd>{sys_trans};
}

std::vector<bdd> SymbolicGame::env_trans_conjuncts() const {
  return env_split() ? env_partition_.cluster_list() : std::vector<bdd>{env_trans};
}

}  // namespace mnemo
