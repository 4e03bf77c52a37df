// The owner of BuDDy's global state, and the settings GR(1) synthesis runs best with.
//
// BuDDy keeps one node table per process; a BddManager initializes it (bdd_init) and shuts it down
// (bdd_done), so only one may be alive at a time, and every `bdd` must be destroyed before it. BuDDy
// is re-initialized cleanly by the next manager.
//
// The settings follow what was measured on the slugsin corpus (shared/notes/buddy-tuning.md):
// BuDDy reorders only inside a garbage collection, so the table starts small (20 000 nodes) and
// grows; automatic SIFT reordering with a block per (x, x') pair, each primed copy next to its
// unprimed variable; an operation cache of 50 000 entries that grows with the table (one entry per
// two nodes; the numbers are in bdd_manager.cpp). BuDDy's own printing is silenced and its errors become BddError exceptions
// instead of exit().
#pragma once

#include <stdexcept>
#include <vector>

#include <bdd.h>

namespace mnemo {

// A failure inside BuDDy (out of memory, misuse): an internal error, not bad input.
class BddError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class BddManager {
 public:
  // Allocates 2 * num_props BuDDy variables: variable k of the specification is BuDDy variable 2k,
  // its primed copy 2k+1, and each pair is one reordering block. The pairs start in the order of
  // `order` (a permutation of 0 .. num_props-1, proposition at each level; empty: 0, 1, 2, ...),
  // from which sifting goes on; the numbering stays the same whatever the order.
  // `initial_nodes` (0: the default above) starts the table larger, for a caller that knows it
  // will hold a diagram of that size at once (a loaded symbolic controller): growing the table
  // later costs a collection and a rehash in the middle of the work.
  explicit BddManager(int num_props, const std::vector<int>& order = {}, int initial_nodes = 0);
  ~BddManager();
  BddManager(const BddManager&) = delete;
  BddManager& operator=(const BddManager&) = delete;

  static int unprimed(int prop) { return 2 * prop; }
  static int primed(int prop) { return 2 * prop + 1; }

  // Automatic reorderings and garbage collections so far, and the largest node table allocated.
  int reorderings() const;
  double reorder_seconds() const;  // CPU seconds spent inside automatic reorderings
  int garbage_collections() const;
  int peak_table_nodes() const;
  // Nodes BuDDy has made so far: a measure of the work done that, unlike seconds, does not drift
  // with the machine's load (the same run on the same input gives the same count).
  long produced_nodes() const;
};

}  // namespace mnemo
