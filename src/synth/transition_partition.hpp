// A transition relation kept as a conjunction of clusters, with an early-quantification schedule
// (Ranjan, Aziz, Brayton, Plessier and Pixley, "Efficient BDD algorithms for FSM synthesis and
// verification", IWLS 1995, as in VIS and NuSMV's image computation):
//
//   exists V. (T_1 & ... & T_n & Q)  =  exists V_n. (T_n & ... exists V_1. (T_1 & exists V_0. Q))
//   forall V. (T_1 & ... & T_n -> Q) =  forall V_n. (T_n -> ... forall V_1. (T_1 -> forall V_0. Q))
//
// where V_k are the variables of V whose last occurrence is in cluster k (V_0: in none). Each step
// is one combined BuDDy operation (bdd_appex / bdd_appall), so no product of the whole relation with
// Q is ever built. The conjuncts are ordered greedily, each time the one that brings the most
// variables closest to their last occurrence, then neighbours are conjoined into one cluster while
// it stays within a node budget. Exact: the results equal those on the monolithic relation.
#pragma once

#include <cstddef>
#include <vector>

#include <bdd.h>

namespace mnemo {

class TransitionPartition {
 public:
  TransitionPartition() = default;
  // `quantified`: the BuDDy variables the operations quantify (primed outputs, primed inputs).
  TransitionPartition(const std::vector<bdd>& conjuncts, const std::vector<int>& quantified, int max_cluster_nodes);

  bdd exists_and(const bdd& q) const;
  bdd forall_implies(const bdd& q) const;
  // The relation restricted to `state`, a cube over current-state variables: the clusters'
  // restrictions conjoined, each small, so the whole relation is never built.
  bdd restricted_to(const bdd& state) const;
  bdd whole() const;  // the conjunction of the clusters
  const std::vector<bdd>& cluster_list() const { return clusters_; }

  std::size_t clusters() const { return clusters_.size(); }
  int largest_cluster_nodes() const;
  int total_cluster_nodes() const;  // the sum of the clusters' sizes

 private:
  bdd free_cube_ = bddtrue;  // V_0
  std::vector<bdd> clusters_, cubes_;
};

}  // namespace mnemo
