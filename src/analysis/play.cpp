#include "analysis/play.hpp"

#include <algorithm>
#include <set>

namespace mnemo::analysis {

namespace {

std::string join(const std::vector<std::string>& items, const std::string& last_word) {
  std::string out;
  for (std::size_t k = 0; k < items.size(); ++k) {
    if (k > 0) out += k + 1 == items.size() ? " " + last_word + " " : ", ";
    out += items[k];
  }
  return out;
}

class Teller {
 public:
  Teller(const Problem& p, const Controller& c) : p_(p), c_(c) {
    for (int b : p.region_bits) bits_.insert(b);
  }

  bool is_task() const { return !p_.regions.empty(); }

  std::vector<bool> valuation(int state) const {
    const auto& s = c_.states[static_cast<std::size_t>(state)];
    std::vector<bool> v(static_cast<std::size_t>(p_.spec.num_vars()), false);
    for (int k = 0; k < p_.spec.num_vars(); ++k) {
      auto col = c_.column(p_.spec.variables[static_cast<std::size_t>(k)].name);
      if (col) v[static_cast<std::size_t>(k)] = s.valuation[static_cast<std::size_t>(*col)];
    }
    return v;
  }

  std::vector<std::string> true_props(const std::vector<bool>& v, Owner owner) const {
    std::vector<std::string> out;
    for (int k = 0; k < p_.spec.num_vars(); ++k) {
      const auto& var = p_.spec.variables[static_cast<std::size_t>(k)];
      if (var.owner == owner && !bits_.count(k) && v[static_cast<std::size_t>(k)]) out.push_back(var.name);
    }
    return out;
  }

  std::string senses(const std::vector<bool>& v) const {
    auto on = true_props(v, Owner::Env);
    if (is_task()) return on.empty() ? "the environment senses nothing" : "the environment senses " + join(on, "and");
    return on.empty() ? "the environment sets every input false" : "the environment sets " + join(on, "and") + " (the other inputs false)";
  }

  // Where the robot is and what it does, e.g. "in deck, with pick_up".
  std::string place(const std::vector<bool>& v) const {
    auto on = true_props(v, Owner::Sys);
    std::string where = is_task() ? "in " + (p_.region_of(v).empty() ? "no region" : p_.region_of(v)) : "";
    std::string doing;
    if (is_task()) doing = on.empty() ? "" : " with " + join(on, "and") + " on";
    else doing = on.empty() ? "every output false" : join(on, "and") + " true";
    return where.empty() ? doing : where + doing;
  }

 private:
  const Problem& p_;
  const Controller& c_;
  std::set<int> bits_;
};

}  // namespace

std::vector<std::string> tell_play(const Problem& problem, const Controller& cs,
                                   const std::vector<std::string>& goal_texts,
                                   const std::map<int, std::vector<bool>>& dead_end_moves, std::size_t max_steps) {
  std::vector<std::string> story;
  Teller t(problem, cs);
  const std::string robot = t.is_task() ? "the robot" : "the system";
  if (cs.initial.empty()) {
    story.push_back(robot + " has no initial state its initial condition allows for the environment's start");
    return story;
  }
  int state = cs.initial.front();
  {
    std::vector<bool> v = t.valuation(state);
    story.push_back(t.senses(v) + " at the start");
    std::set<std::string> starts;
    for (int s : cs.initial) starts.insert(t.place(t.valuation(s)));
    if (starts.size() > 1)
      story.push_back(robot + " may start " + join(std::vector<std::string>(starts.begin(), starts.end()), "or") +
                      "; it starts " + t.place(v));
    else
      story.push_back(robot + (t.is_task() ? " starts " : " starts with ") + t.place(v));
  }
  std::set<int> seen{state};
  for (std::size_t step = 0; step < max_steps; ++step) {
    const auto& succ = cs.states[static_cast<std::size_t>(state)].successors;
    if (succ.empty()) {
      if (auto move = dead_end_moves.find(state); move != dead_end_moves.end()) story.push_back(t.senses(move->second));
      story.push_back("now " + robot + " has no move that keeps its safety: it has lost");
      return story;
    }
    const std::vector<bool> next = t.valuation(succ.front());
    story.push_back(t.senses(next));
    // For a task the places the robot may go to; otherwise the system's possible outputs.
    std::vector<std::string> options;
    for (int s : succ) {
      const std::vector<bool> v = t.valuation(s);
      std::string o = t.is_task() ? (problem.region_of(v).empty() ? "no region" : problem.region_of(v)) : t.place(v);
      if (std::find(options.begin(), options.end(), o) == options.end()) options.push_back(o);
    }
    if (options.size() > 5) {
      options.resize(5);
      options.push_back("...");
    }
    const std::string what = t.place(next);
    if (options.size() > 1)
      story.push_back(robot + (t.is_task() ? " may only go to " : " may only answer ") + join(options, "or") +
                      (t.is_task() ? "; say it is " : "; say it answers ") + what);
    else
      story.push_back(robot + (t.is_task() ? " can only be " : " can only answer ") + what);
    state = succ.front();
    if (!seen.insert(state).second) {
      const std::string& rank = cs.states[static_cast<std::size_t>(state)].rank;
      std::size_t comma = rank.find(',');
      std::string goal;
      if (comma != std::string::npos) {
        std::size_t j = static_cast<std::size_t>(std::stoul(rank.substr(comma + 1)));
        if (j < goal_texts.size()) goal = goal_texts[j];
      }
      story.push_back("this repeats for ever (the environment keeps its assumptions) and " + robot + " never " +
                      (goal.empty() ? "meets all its goals" : "achieves '" + goal + "'"));
      return story;
    }
  }
  story.push_back("... (the play goes on; the environment keeps " + robot + " from winning)");
  return story;
}

}  // namespace mnemo::analysis
