// What the eager tests walk: a controller's reachable states, a valuation's index in the explicit
// oracle's tables (bit k is variable k), and their seeds.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "automaton/controller.hpp"

namespace mnemo::testing {

inline std::size_t index_of(const std::vector<bool>& v) {
  std::size_t s = 0;
  for (std::size_t k = 0; k < v.size(); ++k) s |= static_cast<std::size_t>(v[k]) << k;
  return s;
}

// The states reachable from the initial ones, each once.
inline std::vector<int> reachable_states(const Controller& c) {
  std::vector<char> seen(c.states.size(), 0);
  std::vector<int> stack(c.initial.begin(), c.initial.end()), out;
  while (!stack.empty()) {
    const int s = stack.back();
    stack.pop_back();
    if (seen[static_cast<std::size_t>(s)]) continue;
    seen[static_cast<std::size_t>(s)] = 1;
    out.push_back(s);
    for (int t : c.states[static_cast<std::size_t>(s)].successors) stack.push_back(t);
  }
  return out;
}

// Calls check(seed) for `count` seeds from `first` (`sanitized` of them under AddressSanitizer,
// slower), stopping once `failures` reaches 5.
template <class Check>
void for_seeds(std::uint64_t first, std::uint64_t count, std::uint64_t sanitized, const int& failures, Check check) {
#ifdef __SANITIZE_ADDRESS__
  count = sanitized;
#else
  (void)sanitized;
#endif
  for (std::uint64_t seed = first; seed < first + count && failures < 5; ++seed) check(seed);
}

}  // namespace mnemo::testing
