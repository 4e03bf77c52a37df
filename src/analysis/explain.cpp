#include "analysis/explain.hpp"

#include <chrono>
#include <set>

#include <nlohmann/json.hpp>

#include "analysis/play.hpp"
#include "io/controller_json.hpp"

namespace mnemo::analysis {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

std::string where(const UserSentence& s) {
  std::string out = s.where.file;
  if (s.where.line > 0) {
    out += ':';
    out += std::to_string(s.where.line);
  }
  return out;
}

// The sentence a goal of spec[part] came from, or -1.
int goal_sentence(const Problem& p, Part part, int requirement) {
  if (requirement < 0 || requirement >= static_cast<int>(p.spec[part].size())) return -1;
  return p.spec[part][static_cast<std::size_t>(requirement)].origin;
}

template <class Sentence>
nlohmann::json play_json(const Problem& p, const BestPlay& play, const Sentence& sentence) {
  using nlohmann::json;
  std::set<int> bits(p.region_bits.begin(), p.region_bits.end()), memory;
  for (const auto& m : p.memories) memory.insert(m.var);
  auto cited = [&](const std::vector<Citation>& cs) {
    json out = json::array();
    for (const auto& c : cs) {
      json one = sentence(c.sentence);
      one["why"] = c.words;
      out.push_back(std::move(one));
    }
    return out;
  };
  auto parts = [&](const std::vector<bool>& v) {
    json inputs = json::object(), outputs = json::object(), memories = json::object();
    for (int k = 0; k < p.spec.num_vars(); ++k) {
      const auto& var = p.spec.variables[static_cast<std::size_t>(k)];
      const bool value = v[static_cast<std::size_t>(k)];
      if (var.owner == Owner::Env) inputs[var.name] = value;
      else if (memory.count(k)) memories[var.name] = value;
      else if (!bits.count(k)) outputs[var.name] = value;
    }
    json j{{"inputs", inputs}, {"outputs", outputs}, {"memory", memories}};
    if (!p.regions.empty()) j["region"] = p.region_of(v);
    return j;
  };
  json steps = json::array();
  for (const PlayStep& s : play.steps) {
    json step = parts(s.valuation);
    if (s.state >= 0) step["state"] = s.state;
    step["distance"] = s.distance;
    step["stands_still"] = s.stands_still;
    step["options"] = s.options;
    step["cited"] = cited(s.why);
    steps.push_back(std::move(step));
  }
  auto goal = [&](int q) {
    const int s = goal_sentence(p, Part::SysLiveness, q);
    return s >= 0 ? sentence(s) : json(nullptr);
  };
  json j{{"passive", play.passive}, {"goal", goal(play.goal)}, {"named_goal", goal(named_goal(play))},
         {"start", cited(play.start)}, {"steps", steps}, {"loop_start", play.loop_start},
         {"dead_end", play.dead_end}, {"truncated", play.truncated}};
  if (play.dead_end) {
    json move = parts(play.dead_end_move);
    j["dead_end_move"] = move["inputs"];
    j["dead_end_cited"] = cited(play.dead_end_why);
  }
  return j;
}

}  // namespace

Explanation explain(const Problem& problem, const ExplainOptions& options) {
  Explanation e;
  SentenceGame game(problem);
  auto start = Clock::now();
  e.classification = classify(game);
  e.classify_seconds = seconds_since(start);
  if (!e.problem()) return e;
  const bool environment_side = is_environment_side(e.classification.cause);
  if (options.find_core) {
    start = Clock::now();
    e.core = find_core(game, environment_side);
    e.core_seconds = seconds_since(start);
  }
  if (!environment_side && options.counterstrategy) {
    start = Clock::now();
    game.select_all();
    e.counterstrategy = extract_counterstrategy(game, options.max_states);
    // The robot pursues the blamed goal; against the counterstrategy, or, where even the
    // environment's help would not do, against a passive environment.
    const int goal = e.classification.goals.empty() ? -1 : e.classification.goals.front();
    if (e.classification.cause == Cause::SysLivenessUnsat) e.best_play = best_passive_run(game, goal);
    // Too many outputs to enumerate a passive environment's run: the counterstrategy's play is a
    // loss all the same.
    if (!e.best_play || (e.best_play->steps.empty() && e.best_play->truncated)) e.best_play = best_play(game, *e.counterstrategy, goal);
    e.play = tell_play(problem, *e.best_play);
    e.counterstrategy_seconds = seconds_since(start);
  }
  return e;
}

std::string explanation_text(const Problem& p, const Explanation& e) {
  const Classification& c = e.classification;
  std::string out = std::string("RESULT: ") + (c.realizable ? "realizable" : "unrealizable") + "\n";
  if (!e.problem()) return out;
  out += std::string(c.realizable ? "warning: " : "why: ") + cause_words(c.cause) + " [" + cause_id(c.cause) + "]\n";
  if (c.realizable) out += "note: the specification is realizable only because the environment's assumptions cannot hold\n";
  const Part goal_part = is_environment_side(c.cause) ? Part::EnvLiveness : Part::SysLiveness;
  for (int q : c.goals) {
    int s = goal_sentence(p, goal_part, q);
    if (s >= 0) out += "  the liveness to blame: " + where(p.sentences[static_cast<std::size_t>(s)]) + ": " +
                       p.sentences[static_cast<std::size_t>(s)].text + "\n";
  }
  if (e.core) {
    const auto& core = e.core->sentences;
    if (core.empty()) {
      out += "core: none of the sentences: the background alone (region topology) is to blame\n";
    } else {
      out += "core: " + std::to_string(core.size()) + " of " + std::to_string(p.num_sentences()) +
             " sentences; together they are " + (is_environment_side(c.cause) ? "the problem" : "unsynthesizable") +
             ", and without any one of them the rest is not:\n";
      for (int s : core)
        out += "  " + where(p.sentences[static_cast<std::size_t>(s)]) + ": " + p.sentences[static_cast<std::size_t>(s)].text + "\n";
    }
  }
  if (!e.play.empty()) {
    out += "how the environment wins";
    if (e.counterstrategy)
      out += " (counterstrategy: " + std::to_string(e.counterstrategy->automaton.states.size()) + " states" +
             (e.counterstrategy->truncated ? ", truncated" : "") + ")";
    out += ":\n";
    for (std::size_t k = 0; k < e.play.size(); ++k) out += "  " + std::to_string(k + 1) + ". " + e.play[k] + "\n";
  }
  return out;
}

std::string explanation_json(const Problem& p, const Explanation& e) {
  using nlohmann::json;
  const Classification& c = e.classification;
  json j;
  j["realizable"] = c.realizable;
  j["cause"] = cause_id(c.cause);
  j["cause_words"] = cause_words(c.cause);
  auto sentence = [&](int s) {
    const UserSentence& u = p.sentences[static_cast<std::size_t>(s)];
    return json{{"sentence", s}, {"file", u.where.file}, {"line", u.where.line}, {"column", u.where.column}, {"text", u.text}};
  };
  json goals = json::array();
  const Part goal_part = is_environment_side(c.cause) ? Part::EnvLiveness : Part::SysLiveness;
  for (int q : c.goals)
    if (int s = goal_sentence(p, goal_part, q); s >= 0) goals.push_back(sentence(s));
  j["goals"] = goals;
  if (e.core) {
    json core = json::array();
    for (int s : e.core->sentences) core.push_back(sentence(s));
    j["core"] = core;
    j["checks"] = e.core->checks;
  }
  if (!e.play.empty()) j["play"] = e.play;
  if (e.best_play) j["play_steps"] = play_json(p, *e.best_play, sentence);
  if (e.counterstrategy) {
    j["counterstrategy"] = json::parse(write_controller_json(e.counterstrategy->automaton));
    j["counterstrategy_truncated"] = e.counterstrategy->truncated;
  }
  j["seconds"] = {{"classify", e.classify_seconds}, {"core", e.core_seconds}, {"counterstrategy", e.counterstrategy_seconds}};
  return j.dump(1) + "\n";
}

std::string unrealizability_report(const Problem& problem) {
  ExplainOptions options;
  options.counterstrategy = false;
  Explanation e = explain(problem, options);
  std::string text = explanation_text(problem, e);
  // The caller prints its own RESULT line.
  return text.substr(text.find('\n') + 1);
}

std::string unrealizability_report(const Gr1Spec& spec, InitSemantics semantics) {
  return unrealizability_report(problem_from_slugsin(spec, semantics));
}

}  // namespace mnemo::analysis
