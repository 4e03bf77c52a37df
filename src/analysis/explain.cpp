#include "analysis/explain.hpp"

#include <chrono>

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
    std::vector<std::string> goal_texts;
    for (int q : game.sys_goal_requirements()) {
      int s = goal_sentence(problem, Part::SysLiveness, q);
      goal_texts.push_back(s >= 0 ? problem.sentences[static_cast<std::size_t>(s)].text : "");
    }
    e.play = tell_play(problem, e.counterstrategy->automaton, goal_texts, e.counterstrategy->dead_end_moves);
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
