#include "synth/variable_order.hpp"

#include <algorithm>
#include <numeric>

namespace mnemo {

namespace {

using Hyperedge = std::vector<int>;

// The propositions a formula reads, primed or not, each once.
Hyperedge support(const Formula& f) {
  Hyperedge vars;
  for_each_atom(f, [&](int var, bool /*primed*/) { vars.push_back(var); });
  std::sort(vars.begin(), vars.end());
  vars.erase(std::unique(vars.begin(), vars.end()), vars.end());
  return vars;
}

double total_span(const std::vector<Hyperedge>& edges, const std::vector<double>& position) {
  double span = 0;
  for (const Hyperedge& e : edges) {
    auto [lo, hi] = std::minmax_element(e.begin(), e.end(),
                                        [&](int a, int b) { return position[a] < position[b]; });
    span += position[*hi] - position[*lo];
  }
  return span;
}

}  // namespace

std::vector<int> force_variable_order(const Gr1Spec& spec) {
  const int n = spec.num_vars();
  std::vector<Hyperedge> edges;
  for (Part p : kAllParts)
    for (const Requirement& r : spec[p])
      for (const Formula& f : top_level_conjuncts(r.formula))
        if (Hyperedge e = support(f); e.size() > 1) edges.push_back(std::move(e));
  std::vector<std::vector<int>> edges_of(n);
  for (std::size_t e = 0; e < edges.size(); ++e)
    for (int v : edges[e]) edges_of[v].push_back(static_cast<int>(e));

  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> position(n);
  for (int level = 0; level < n; ++level) position[order[level]] = level;
  std::vector<int> best = order;
  double best_span = total_span(edges, position);
  // The published heuristic converges in O(log n) rounds; a few without gain end it.
  constexpr int kMaxRounds = 60, kPatience = 5;
  std::vector<double> gravity(edges.size()), target(n);
  for (int round = 0, stale = 0; round < kMaxRounds && stale < kPatience; ++round) {
    for (std::size_t e = 0; e < edges.size(); ++e) {
      double sum = 0;
      for (int v : edges[e]) sum += position[v];
      gravity[e] = sum / static_cast<double>(edges[e].size());
    }
    for (int v = 0; v < n; ++v) {
      if (edges_of[v].empty()) {
        target[v] = position[v];
        continue;
      }
      double sum = 0;
      for (int e : edges_of[v]) sum += gravity[e];
      target[v] = sum / static_cast<double>(edges_of[v].size());
    }
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return target[a] != target[b] ? target[a] < target[b] : position[a] < position[b];
    });
    for (int level = 0; level < n; ++level) position[order[level]] = level;
    const double span = total_span(edges, position);
    if (span < best_span) {
      best_span = span;
      best = order;
      stale = 0;
    } else {
      ++stale;
    }
  }
  return best;
}

}  // namespace mnemo
