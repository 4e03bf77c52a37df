#include "analysis/checks/unreachable_region.hpp"

#include "analysis/checks/support.hpp"
#include "analysis/sentence_game.hpp"

namespace mnemo::analysis {

namespace {

// A region as the user names it, and the states of its pieces.
struct Place {
  std::string name;
  bdd states;
};

// The map's regions and `others` (locatives are the sentences' own phrases, not places of the map);
// each piece by its label when the Problem does not say which pieces a name has.
std::vector<Place> places(const Problem& p) {
  std::vector<Place> out;
  for (const auto& n : p.region_names) {
    if (n.locative) continue;
    bdd states = bddfalse;
    for (int code : n.codes) states |= region_states(p, static_cast<std::size_t>(code));
    out.push_back({n.name, states});
  }
  if (p.region_names.empty())
    for (std::size_t code = 0; code < p.regions.size(); ++code) out.push_back({p.regions[code], region_states(p, code)});
  return out;
}

bool reachable(SentenceGame& game, const bdd& place, const std::vector<bool>& keep) {
  game.select(keep);
  return (reachable_states(game.game()) & place) != bddfalse;
}

// Whether sentence s forbids the place outright in every next state ("Always not pharmacy"): the
// user knows, so its unreachability is no news.
bool forbids(SentenceGame& game, int s, const bdd& place) {
  const auto& trans = game.problem().spec[Part::SysTrans];
  bdd own = bddtrue;
  bool any = false;
  for (std::size_t q = 0; q < trans.size(); ++q)
    if (trans[q].origin == s) {
      own &= game.requirement(Part::SysTrans, q);
      any = true;
    }
  return any && (own & game.game().prime(place)) == bddfalse;
}

bool only_initial(const Problem& p, int s) {
  for (Part part : {Part::EnvTrans, Part::SysTrans, Part::EnvLiveness, Part::SysLiveness})
    for (const Requirement& r : p.spec[part])
      if (r.origin == s) return false;
  return true;
}

}  // namespace

std::vector<std::string> unreachable_regions(const Problem& problem) {
  if (problem.region_bits.empty()) return {};
  SentenceGame game(problem);
  const bdd reached = reachable_states(game.game());
  std::vector<std::string> out;
  for (const Place& place : places(problem))
    if ((reached & place.states) == bddfalse) out.push_back(place.name);
  return out;
}

std::vector<Finding> check_unreachable_region(const Problem& problem) {
  if (problem.region_bits.empty()) return {};
  SentenceGame game(problem);
  const bdd reached = reachable_states(game.game());
  // Only initial conditions and safeties bound where a run goes.
  std::vector<bool> candidate(problem.sentences.size(), false);
  for (Part part : {Part::EnvInit, Part::SysInit, Part::EnvTrans, Part::SysTrans})
    for (int s : sentences_in(problem, part)) candidate[static_cast<std::size_t>(s)] = true;
  const std::vector<bool> none(problem.sentences.size(), false);

  std::vector<Finding> out;
  for (const Place& place : places(problem)) {
    if ((reached & place.states) != bddfalse) continue;
    const std::string& name = place.name;
    const std::string message = "region '" + name + "' can never be reached";
    const std::string why = "no run that keeps the robot's and the environment's safety enters " + name +
                            ", from any start the task allows";
    if (!reachable(game, place.states, none)) {
      SourceLocation at = problem.region_file_where.line > 0 ? problem.region_file_where : whole_file(problem);
      out.push_back(warning(kUnreachableRegion, at, message,
                            {why, "the map alone cuts it off: no path of adjacent regions leads there",
                             "connect it to the rest of the map, or remove it"}));
      continue;
    }
    std::vector<bool> keep = candidate;  // shrinks to a smallest set that still cuts it off
    for (std::size_t s = 0; s < keep.size(); ++s) {
      if (!keep[s]) continue;
      keep[s] = false;
      if (reachable(game, place.states, keep)) keep[s] = true;
    }
    std::vector<int> cut;
    bool starts_only = true, forbidden = false;
    for (std::size_t s = 0; s < keep.size(); ++s)
      if (keep[s]) {
        cut.push_back(static_cast<int>(s));
        starts_only = starts_only && only_initial(problem, static_cast<int>(s));
        forbidden = forbidden || forbids(game, static_cast<int>(s), place.states);
      }
    if (forbidden) continue;
    std::vector<std::string> notes = {why};
    if (starts_only) {
      notes.push_back("from where the robot may start, no path of adjacent regions leads there: the map cuts it off from");
    } else {
      notes.push_back(cut.size() == 1 ? "this sentence cuts it off (without it " + name + " is reachable):"
                                      : "these sentences cut it off together (without any one of them " + name +
                                            " is reachable):");
    }
    for (int s : cut) notes.push_back("  " + cite(problem, s));
    notes.push_back(starts_only ? "connect it to where the robot starts, or remove it"
                                : "if the robot should be able to go there, weaken one of them; otherwise the region is not needed");
    // At the sentence that does the cutting, rather than at the start it cuts from.
    int at = cut.front();
    for (int s : cut)
      if (!only_initial(problem, s)) {
        at = s;
        break;
      }
    out.push_back(warning(kUnreachableRegion, sentence_where(problem, at), message, std::move(notes), cut));
  }
  return out;
}

}  // namespace mnemo::analysis
