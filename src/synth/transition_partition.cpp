#include "synth/transition_partition.hpp"

#include <algorithm>
#include <unordered_set>

namespace mnemo {

namespace {

// The variables f reads. BuDDy's bdd_support keeps a buffer across bdd_done that the next manager
// then uses freed (a crash on the second specification in one process), so the walk is ours.
std::vector<int> support_of(const bdd& f) {
  std::vector<char> reads(static_cast<std::size_t>(bdd_varnum()), 0);
  std::unordered_set<BDD> seen;
  std::vector<BDD> stack{f.id()};
  while (!stack.empty()) {
    BDD node = stack.back();
    stack.pop_back();
    if (node < 2 || !seen.insert(node).second) continue;
    reads[static_cast<std::size_t>(bdd_var(node))] = 1;
    stack.push_back(bdd_low(node));
    stack.push_back(bdd_high(node));
  }
  std::vector<int> vars;
  for (std::size_t v = 0; v < reads.size(); ++v)
    if (reads[v]) vars.push_back(static_cast<int>(v));
  return vars;
}

bdd cube_of(const std::vector<int>& vars) {
  bdd c = bddtrue;
  for (int v : vars) c &= bdd_ithvar(v);
  return c;
}

}  // namespace

TransitionPartition::TransitionPartition(const std::vector<bdd>& conjuncts, const std::vector<int>& quantified,
                                         int max_cluster_nodes) {
  const int num_vars = bdd_varnum();
  std::vector<char> is_quantified(static_cast<std::size_t>(num_vars), 0);
  for (int v : quantified) is_quantified[static_cast<std::size_t>(v)] = 1;

  // Distinct non-trivial conjuncts and the quantified variables each reads.
  std::vector<bdd> parts;
  std::vector<std::vector<int>> reads;
  std::unordered_set<int> seen;
  for (const bdd& c : conjuncts) {
    if (c == bddtrue || !seen.insert(c.id()).second) continue;
    std::vector<int> vars;
    for (int v : support_of(c))
      if (is_quantified[static_cast<std::size_t>(v)]) vars.push_back(v);
    parts.push_back(c);
    reads.push_back(std::move(vars));
  }

  // Greedy order: next the conjunct whose variables are nearest to their last occurrence (a variable
  // read by m remaining conjuncts counts 1/m); conjuncts reading none go first.
  std::vector<int> remaining(static_cast<std::size_t>(num_vars), 0);
  for (const auto& vars : reads)
    for (int v : vars) ++remaining[static_cast<std::size_t>(v)];
  std::vector<std::size_t> order;
  std::vector<char> used(parts.size(), 0);
  for (std::size_t k = 0; k < parts.size(); ++k)
    if (reads[k].empty()) {
      order.push_back(k);
      used[k] = 1;
    }
  while (order.size() < parts.size()) {
    std::size_t best = parts.size();
    double best_score = -1;
    for (std::size_t k = 0; k < parts.size(); ++k) {
      if (used[k]) continue;
      double score = 0;
      for (int v : reads[k]) score += 1.0 / remaining[static_cast<std::size_t>(v)];
      if (score > best_score) best_score = score, best = k;
    }
    used[best] = 1;
    order.push_back(best);
    for (int v : reads[best]) --remaining[static_cast<std::size_t>(v)];
  }

  // Neighbours conjoined while the cluster stays within the budget.
  std::vector<std::vector<int>> cluster_reads;
  for (std::size_t k : order) {
    if (!clusters_.empty()) {
      bdd merged = clusters_.back() & parts[k];
      if (bdd_nodecount(merged) <= max_cluster_nodes) {
        clusters_.back() = merged;
        cluster_reads.back().insert(cluster_reads.back().end(), reads[k].begin(), reads[k].end());
        continue;
      }
    }
    clusters_.push_back(parts[k]);
    cluster_reads.push_back(reads[k]);
  }

  // Each variable is quantified right after the last cluster reading it.
  std::vector<int> last(static_cast<std::size_t>(num_vars), -1);
  for (std::size_t k = 0; k < cluster_reads.size(); ++k)
    for (int v : cluster_reads[k]) last[static_cast<std::size_t>(v)] = static_cast<int>(k);
  std::vector<std::vector<int>> after(clusters_.size());
  std::vector<int> unread;
  for (int v : quantified) {
    int k = last[static_cast<std::size_t>(v)];
    if (k < 0) unread.push_back(v);
    else after[static_cast<std::size_t>(k)].push_back(v);
  }
  free_cube_ = cube_of(unread);
  for (const auto& vars : after) cubes_.push_back(cube_of(vars));
}

bdd TransitionPartition::exists_and(const bdd& q) const {
  bdd r = bdd_exist(q, free_cube_);
  for (std::size_t k = 0; k < clusters_.size(); ++k) r = bdd_appex(clusters_[k], r, bddop_and, cubes_[k]);
  return r;
}

bdd TransitionPartition::forall_implies(const bdd& q) const {
  bdd r = bdd_forall(q, free_cube_);
  for (std::size_t k = 0; k < clusters_.size(); ++k) r = bdd_appall(clusters_[k], r, bddop_imp, cubes_[k]);
  return r;
}

bdd TransitionPartition::restricted_to(const bdd& state) const {
  bdd r = bddtrue;
  for (const bdd& c : clusters_) r &= bdd_restrict(c, state);
  return r;
}

bdd TransitionPartition::whole() const {
  bdd r = bddtrue;
  for (const bdd& c : clusters_) r &= c;
  return r;
}

int TransitionPartition::largest_cluster_nodes() const {
  int n = 0;
  for (const bdd& c : clusters_) n = std::max(n, bdd_nodecount(c));
  return n;
}

int TransitionPartition::total_cluster_nodes() const {
  int n = 0;
  for (const bdd& c : clusters_) n += bdd_nodecount(c);
  return n;
}

}  // namespace mnemo
