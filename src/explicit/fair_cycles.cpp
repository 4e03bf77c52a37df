#include "explicit/fair_cycles.hpp"

#include <algorithm>
#include <deque>

namespace mnemo {

namespace {

// Tarjan's strongly connected components without recursion; component[v] numbers v's component.
std::vector<int> components(int n, const std::vector<std::vector<int>>& out, const std::vector<GraphEdge>& edges) {
  std::vector<int> index(static_cast<std::size_t>(n), -1), low(static_cast<std::size_t>(n), 0),
      component(static_cast<std::size_t>(n), -1);
  std::vector<char> on_stack(static_cast<std::size_t>(n), 0);
  std::vector<int> stack;
  struct Frame {
    int v;
    std::size_t next_edge;
  };
  std::vector<Frame> call;
  int counter = 0, count = 0;
  for (int root = 0; root < n; ++root) {
    if (index[static_cast<std::size_t>(root)] >= 0) continue;
    call.push_back({root, 0});
    while (!call.empty()) {
      Frame& f = call.back();
      const auto v = static_cast<std::size_t>(f.v);
      if (f.next_edge == 0 && index[v] < 0) {
        index[v] = low[v] = counter++;
        stack.push_back(f.v);
        on_stack[v] = 1;
      }
      if (f.next_edge < out[v].size()) {
        const auto w = static_cast<std::size_t>(edges[static_cast<std::size_t>(out[v][f.next_edge++])].to);
        if (index[w] < 0) {
          call.push_back({static_cast<int>(w), 0});
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], index[w]);
        }
        continue;
      }
      if (low[v] == index[v]) {
        int w;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[static_cast<std::size_t>(w)] = 0;
          component[static_cast<std::size_t>(w)] = count;
        } while (w != f.v);
        ++count;
      }
      const int done = f.v;
      call.pop_back();
      if (!call.empty()) {
        const auto parent = static_cast<std::size_t>(call.back().v);
        low[parent] = std::min(low[parent], low[static_cast<std::size_t>(done)]);
      }
    }
  }
  return component;
}

// States of a shortest path from `from` to `to` inside component c (excluding `from`).
std::vector<int> path_within(int from, int to, int c, const std::vector<int>& component,
                             const std::vector<std::vector<int>>& out, const std::vector<GraphEdge>& edges) {
  if (from == to) return {};
  std::vector<int> parent(component.size(), -2);
  std::deque<int> queue{from};
  parent[static_cast<std::size_t>(from)] = -1;
  while (!queue.empty() && parent[static_cast<std::size_t>(to)] == -2) {
    int v = queue.front();
    queue.pop_front();
    for (int e : out[static_cast<std::size_t>(v)]) {
      int w = edges[static_cast<std::size_t>(e)].to;
      if (component[static_cast<std::size_t>(w)] != c || parent[static_cast<std::size_t>(w)] != -2) continue;
      parent[static_cast<std::size_t>(w)] = v;
      queue.push_back(w);
    }
  }
  std::vector<int> path;
  for (int v = to; v != from; v = parent[static_cast<std::size_t>(v)]) path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

std::optional<std::vector<int>> find_fair_cycle(int num_states, const std::vector<GraphEdge>& edges,
                                                const std::vector<std::vector<char>>& fair) {
  std::vector<std::vector<int>> out(static_cast<std::size_t>(num_states));
  for (std::size_t e = 0; e < edges.size(); ++e) out[static_cast<std::size_t>(edges[e].from)].push_back(static_cast<int>(e));
  const std::vector<int> component = components(num_states, out, edges);
  auto internal = [&](const GraphEdge& e) {
    return component[static_cast<std::size_t>(e.from)] == component[static_cast<std::size_t>(e.to)];
  };
  // For each component: one internal edge, and one internal witness edge per fairness condition.
  const int count = num_states == 0 ? 0 : *std::max_element(component.begin(), component.end()) + 1;
  std::vector<int> any_edge(static_cast<std::size_t>(count), -1);
  std::vector<std::vector<int>> witness(static_cast<std::size_t>(count), std::vector<int>(fair.size(), -1));
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (!internal(edges[e])) continue;
    const auto c = static_cast<std::size_t>(component[static_cast<std::size_t>(edges[e].from)]);
    if (any_edge[c] < 0) any_edge[c] = static_cast<int>(e);
    for (std::size_t i = 0; i < fair.size(); ++i)
      if (fair[i][e] && witness[c][i] < 0) witness[c][i] = static_cast<int>(e);
  }
  for (std::size_t c = 0; c < static_cast<std::size_t>(count); ++c) {
    if (any_edge[c] < 0) continue;
    if (std::find(witness[c].begin(), witness[c].end(), -1) != witness[c].end()) continue;
    // Walk the witness edges in turn, joined by shortest paths inside the component, and return.
    std::vector<int> walk_edges = witness[c];
    if (walk_edges.empty()) walk_edges.push_back(any_edge[c]);
    const int start = edges[static_cast<std::size_t>(walk_edges.front())].from;
    std::vector<int> walk{start};
    int at = start;
    for (int e : walk_edges) {
      const GraphEdge& edge = edges[static_cast<std::size_t>(e)];
      for (int v : path_within(at, edge.from, static_cast<int>(c), component, out, edges)) walk.push_back(v);
      walk.push_back(edge.to);
      at = edge.to;
    }
    for (int v : path_within(at, start, static_cast<int>(c), component, out, edges)) walk.push_back(v);
    return walk;
  }
  return std::nullopt;
}

}  // namespace mnemo
