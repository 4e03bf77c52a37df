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
  explicit Teller(const Problem& p) : p_(p) {
    for (int b : p.region_bits) bits_.insert(b);
  }

  bool is_task() const { return !p_.regions.empty(); }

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

  // Where the robot is and what it does, e.g. "in deck, with pick_up on".
  std::string place(const std::vector<bool>& v) const {
    auto on = true_props(v, Owner::Sys);
    if (!is_task()) return on.empty() ? "every output false" : join(on, "and") + " true";
    std::string where = "in " + (p_.region_of(v).empty() ? "no region" : p_.region_of(v));
    return on.empty() ? where : where + " with " + join(on, "and") + " on";
  }

  std::string distance(int d, int goal) const {
    std::string which = "its goal";
    if (goal >= 0 && goal < static_cast<int>(p_.spec[Part::SysLiveness].size()))
      if (int s = p_.spec[Part::SysLiveness][static_cast<std::size_t>(goal)].origin; s >= 0)
        which = "the goal of line " + std::to_string(p_.sentences[static_cast<std::size_t>(s)].where.line);
    if (d < 0) return which + " out of reach";
    if (d == 0) return "where " + which + " can be met";
    return std::to_string(d) + (d == 1 ? " step" : " steps") + " from " + which;
  }

  std::string goal_words(int goal) const {
    if (goal < 0 || goal >= static_cast<int>(p_.spec[Part::SysLiveness].size())) return "";
    const int s = p_.spec[Part::SysLiveness][static_cast<std::size_t>(goal)].origin;
    if (s < 0) return "";
    const UserSentence& u = p_.sentences[static_cast<std::size_t>(s)];
    return "'" + u.text + "' (line " + std::to_string(u.where.line) + ")";
  }

 private:
  const Problem& p_;
  std::set<int> bits_;
};

// Reasons are sentences of their own, with their own "and"s: set apart by semicolons.
std::string reasons(const std::vector<Citation>& cs) {
  std::string out;
  for (const auto& c : cs) out += (out.empty() ? "" : "; ") + c.words;
  return out;
}

std::vector<std::string> words_of(const std::vector<Citation>& cs) {
  std::vector<std::string> out;
  for (const auto& c : cs) out.push_back(c.words);
  return out;
}

}  // namespace

int named_goal(const BestPlay& play) {
  if (play.unmet_goals.empty()) return -1;
  if (std::find(play.unmet_goals.begin(), play.unmet_goals.end(), play.goal) != play.unmet_goals.end()) return play.goal;
  return play.unmet_goals.front();
}

std::vector<std::string> tell_play(const Problem& problem, const BestPlay& play) {
  std::vector<std::string> story;
  Teller t(problem);
  const std::string robot = t.is_task() ? "the robot" : "the system";
  if (play.steps.empty()) {
    std::string line = play.truncated ? "(too many outputs to tell a play)"
                                      : robot + " has no initial state its initial condition allows for the environment's start";
    if (!play.start.empty()) line += " (" + join(words_of(play.start), "and") + ")";
    story.push_back(line);
    return story;
  }
  const PlayStep& first = play.steps.front();
  story.push_back(t.senses(first.valuation) + " at the start" +
                  (play.passive ? " and stays passive all along (even its help would not do)" : ""));
  std::string start = robot + (first.options.size() > 1 ? " may start " + join(first.options, "or") + "; it starts " : " starts ") +
                      t.place(first.valuation);
  if (!play.start.empty()) start += " (" + join(words_of(play.start), "and") + ")";
  story.push_back(start);
  for (std::size_t k = 1; k < play.steps.size(); ++k) {
    const PlayStep& s = play.steps[k];
    std::vector<std::string> options = s.options;
    if (options.size() > 5) {
      options.resize(5);
      options.push_back("...");
    }
    std::string line = t.senses(s.valuation) + "; ";
    if (s.options.size() > 1)
      line += robot + (t.is_task() ? " may only go to " : " may only answer ") + join(options, "or") + " and " +
              (!t.is_task() ? "answers " + t.place(s.valuation)
               : s.stands_still ? "stays " + t.place(s.valuation)
                                : "goes to" + t.place(s.valuation).substr(2));
    else
      line += robot + " can only be " + t.place(s.valuation);
    line += " (" + t.distance(s.distance, s.goal) + ")";
    if (!s.why.empty()) line += "; it cannot do better: " + reasons(s.why);
    story.push_back(line);
  }
  if (play.dead_end) {
    std::string line = t.senses(play.dead_end_move) + "; now " + robot + " has no move that keeps its safety: it has lost";
    if (!play.dead_end_why.empty()) line += ": " + reasons(play.dead_end_why);
    story.push_back(line);
  } else if (play.loop_start >= 0) {
    const std::string goal = t.goal_words(named_goal(play));
    const int line = play.loop_start == 0 ? 2 : play.loop_start + 2;  // the story's own numbering
    story.push_back(robot + " is back where it was in line " + std::to_string(line) +
                    ": the play repeats from there for ever (the environment keeps its assumptions) and " + robot +
                    " never achieves " + (goal.empty() ? "all its goals" : goal));
  } else if (play.truncated) {
    story.push_back("... (the play goes on; the environment keeps " + robot + " from winning)");
  }
  return story;
}

}  // namespace mnemo::analysis
