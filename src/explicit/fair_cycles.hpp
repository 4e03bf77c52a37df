// Fair cycles in a controller's graph: the verifier's liveness check.
//
// A controller misses the system liveness J^s_j exactly when some play that the environment can
// produce (every edge keeps rho_e) eventually avoids J^s_j for ever while every environment liveness
// J^e_i still holds infinitely often. Such a play ends inside one strongly connected component of the
// graph of edges that do not satisfy J^s_j, and it can visit all of that component's edges; so the
// controller is wrong iff some component with an internal edge has, for every i, an internal edge on
// which J^e_i holds (Emerson-Lei style check with Tarjan's SCCs, here iterative for deep graphs).
#pragma once

#include <optional>
#include <vector>

namespace mnemo {

struct GraphEdge {
  int from, to;
};

// A closed walk (first state == last state) through edges of `edges` that uses, for every i, some
// edge e with fair[i][e]; none if there is no such walk. States are numbered 0 .. num_states - 1.
std::optional<std::vector<int>> find_fair_cycle(int num_states, const std::vector<GraphEdge>& edges,
                                                const std::vector<std::vector<char>>& fair);

}  // namespace mnemo
