#include "synth/symbolic_export.hpp"

#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "synth/bdd_manager.hpp"

namespace mnemo {

namespace {

// Numbers BuDDy nodes into the table children first, each node once, whatever root it is met from.
class NodeTable {
 public:
  explicit NodeTable(std::vector<SymbolicNode>& nodes) : nodes_(nodes) {}

  std::uint32_t add(const bdd& root) {
    // An explicit stack: no recursion as deep as the diagram.
    std::vector<std::pair<BDD, bool>> stack{{root.id(), false}};
    while (!stack.empty()) {
      auto [node, children_done] = stack.back();
      stack.pop_back();
      if (node < 2 || index_.count(node)) continue;
      if (!children_done) {
        stack.push_back({node, true});
        stack.push_back({bdd_high(node), false});
        stack.push_back({bdd_low(node), false});
        continue;
      }
      index_[node] = static_cast<std::uint32_t>(nodes_.size() + 2);
      nodes_.push_back({bdd_var(node), id_of(bdd_low(node)), id_of(bdd_high(node))});
    }
    return id_of(root.id());
  }

  std::vector<std::uint32_t> add(const std::vector<bdd>& roots) {
    std::vector<std::uint32_t> out;
    for (const bdd& r : roots) out.push_back(add(r));
    return out;
  }

 private:
  std::uint32_t id_of(BDD node) const { return node < 2 ? static_cast<std::uint32_t>(node) : index_.at(node); }
  std::vector<SymbolicNode>& nodes_;
  std::unordered_map<BDD, std::uint32_t> index_;
};

}  // namespace

SymbolicController export_symbolic(const SymbolicGame& game, const WinningRegion& region, InitSemantics semantics,
                                   StrategyKind strategy) {
  const Gr1Spec& spec = game.spec;
  if (region.goals.size() != game.sys_liveness.size())
    throw std::logic_error("export_symbolic: the region keeps no strategy");
  SymbolicController c;
  c.variables = spec.names();
  c.num_inputs = spec.inputs().size();
  c.robotics = semantics == InitSemantics::Robotics;
  c.eager = strategy == StrategyKind::Eager;
  // Encoding the requirements may reorder; nothing may move while node numbers are collected.
  SymbolicGame::EncodeMemo memo;
  std::vector<bdd> assumptions;
  for (const Requirement& r : spec[Part::EnvTrans]) assumptions.push_back(SymbolicGame::encode(r.formula, memo));
  bdd_disable_reorder();
  // The order the diagrams have now, so that a loader builds them bottom-up in it, at no cost.
  for (int level = 0; level < 2 * spec.num_vars(); ++level) {
    int var = bdd_level2var(level);
    if (var % 2 == 0) c.order.push_back(var / 2);
  }
  NodeTable table(c.nodes);
  c.z = table.add(region.z);
  c.env_init = table.add(game.env_init);
  c.sys_init = table.add(game.sys_init);
  c.env_trans = table.add(game.env_trans_conjuncts());
  c.sys_trans = table.add(game.sys_trans_conjuncts());
  c.env_liveness = table.add(game.env_liveness);
  c.sys_liveness = table.add(game.sys_liveness);
  for (const GoalStrategy& g : region.goals) {
    SymbolicGoal goal;
    goal.y = table.add(g.y);
    goal.forced = g.forced;
    goal.moves_down = table.add(g.moves_down);
    goal.goal_moves = table.add(g.goal_moves);
    for (const auto& layer : g.x) goal.x.push_back(table.add(layer));
    c.goals.push_back(std::move(goal));
  }
  for (std::size_t k = 0; k < assumptions.size(); ++k) {
    const SourceLocation& where = spec[Part::EnvTrans][k].where;
    c.assumptions.push_back({table.add(assumptions[k]), where.file, where.line, where.column, where.text});
  }
  bdd_enable_reorder();
  return c;
}

SymbolicSizes symbolic_sizes(const WinningRegion& region) {
  std::vector<bdd> ys, all;
  for (const GoalStrategy& g : region.goals) {
    ys.insert(ys.end(), g.y.begin(), g.y.end());
    all.insert(all.end(), g.y.begin(), g.y.end());
    for (const auto& layer : g.x) all.insert(all.end(), layer.begin(), layer.end());
    all.insert(all.end(), g.moves_down.begin(), g.moves_down.end());
    all.insert(all.end(), g.goal_moves.begin(), g.goal_moves.end());
  }
  auto count = [](std::vector<bdd>& v) { return v.empty() ? 0 : bdd_anodecount(v.data(), static_cast<int>(v.size())); };
  return {count(ys), count(all)};
}

std::vector<bdd> import_nodes(const SymbolicController& c) {
  // In the order the file was written in, each node is one ite on nodes already built: linear when
  // the manager has the file's variable order.
  bdd_disable_reorder();
  std::vector<bdd> built(c.nodes.size() + 2);
  built[0] = bddfalse;
  built[1] = bddtrue;
  for (std::size_t k = 0; k < c.nodes.size(); ++k) {
    const SymbolicNode& node = c.nodes[k];
    built[k + 2] = bdd_ite(bdd_ithvar(node.var), built.at(node.high), built.at(node.low));
  }
  bdd_enable_reorder();
  return built;
}

}  // namespace mnemo
