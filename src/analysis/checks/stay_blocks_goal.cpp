#include "analysis/checks/stay_blocks_goal.hpp"

#include <algorithm>

#include "analysis/checks/game_support.hpp"
#include "analysis/game_checks.hpp"

namespace mnemo::analysis {

namespace {

// rho_s without the stay requirements `dropped` (indices into spec[SysTrans]).
bdd sys_trans_without(const SentenceGame& sg, const std::vector<std::size_t>& dropped) {
  const auto& trans = sg.problem().spec[Part::SysTrans];
  bdd c = bddtrue;
  for (std::size_t q = 0; q < trans.size(); ++q)
    if (std::find(dropped.begin(), dropped.end(), q) == dropped.end()) c &= sg.requirement(Part::SysTrans, q);
  return c;
}

int goal_sentence(const Problem& p, int requirement) {
  if (requirement < 0) return -1;
  return p.spec[Part::SysLiveness][static_cast<std::size_t>(requirement)].origin;
}

}  // namespace

std::vector<Finding> check_stay_blocks_goal(const Problem& p) {
  const std::vector<StayRequirement> stays = stay_requirements(p);
  if (stays.empty()) return {};
  SentenceGame sg(p);
  SymbolicGame& g = sg.game();
  const InitSemantics sem = p.semantics;
  if (realizable(g, sem)) return {};
  std::vector<std::size_t> all;
  for (const auto& s : stays) all.push_back(s.requirement);
  const bdd with_stays = g.sys_trans;
  g.sys_trans = sys_trans_without(sg, all);
  const bool realizable_without = realizable(g, sem);
  g.sys_trans = with_stays;
  if (!realizable_without) return {};

  // The goals the stays block: with the stays, that goal alone is out of reach.
  std::vector<int> goals;
  const std::vector<bdd> livenesses = g.sys_liveness;
  for (std::size_t j = 0; j < livenesses.size(); ++j) {
    g.sys_liveness = {livenesses[j]};
    if (!realizable(g, sem)) {
      int s = goal_sentence(p, sg.sys_goal_requirements()[j]);
      if (s >= 0 && std::find(goals.begin(), goals.end(), s) == goals.end()) goals.push_back(s);
    }
  }
  g.sys_liveness = livenesses;
  // The stays to blame: those whose removal alone restores realizability, else all of them.
  std::vector<int> blamed;
  for (const auto& s : stays) {
    g.sys_trans = sys_trans_without(sg, {s.requirement});
    if (realizable(g, sem) && std::find(blamed.begin(), blamed.end(), s.sentence) == blamed.end())
      blamed.push_back(s.sentence);
  }
  g.sys_trans = with_stays;
  if (blamed.empty())
    for (const auto& s : stays)
      if (std::find(blamed.begin(), blamed.end(), s.sentence) == blamed.end()) blamed.push_back(s.sentence);
  std::sort(blamed.begin(), blamed.end());

  std::vector<Finding> out;
  for (int at : blamed) {
    std::string remembers;
    for (const auto& s : stays)
      if (s.sentence == at) remembers = p.memories[static_cast<std::size_t>(s.memory)].remembers;
    std::vector<std::string> notes;
    notes.push_back("the step in which the robot starts remembering that " + remembers +
                    " must leave it where it is (the stay-there condition this sentence adds), and a sensor "
                    "pattern the assumptions allow can bring such steps for ever");
    for (int goal : goals) notes.push_back("goal kept from being reached: " + cite(p, goal));
    if (blamed.size() > 1) notes.push_back("together with the stay-there of the other sentences warned about");
    notes.push_back("without the stay-there conditions the task is realizable; add an assumption that the "
                    "sensor does not keep triggering (e.g. not where the robot goes to answer it)");
    std::vector<int> involved = {at};
    involved.insert(involved.end(), goals.begin(), goals.end());
    out.push_back(warning_at(kStayBlocksGoal, p, at,
                             "a stay-there condition of this sentence can keep the robot from reaching a goal",
                             std::move(notes), std::move(involved)));
  }
  return out;
}

}  // namespace mnemo::analysis
