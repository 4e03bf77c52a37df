#include "analysis/repair.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <nlohmann/json.hpp>

#include "analysis/checks/game_support.hpp"
#include "analysis/checks/well_separation.hpp"
#include "analysis/game_checks.hpp"

namespace mnemo::analysis {

namespace {

using Clock = std::chrono::steady_clock;

// Causes that hold whatever the environment does: no assumption can help.
bool robot_conflict(Cause c) {
  return c == Cause::SysInitUnsat || c == Cause::SysSafetyUnsat || c == Cause::SysSafetyUnsatLater ||
         c == Cause::SysInitVsSafety || c == Cause::SysLivenessUnsat;
}

bool well_separated(SentenceGame& sg) { return well_separation(sg).separation == Separation::WellSeparated; }

// The checks, on the repaired task read again from its text. `added`: lines of the new sentences.
RepairCheck check_repaired(const RereadTask& reread, bool was_well_separated, const std::string& text,
                           const std::vector<int>& added) {
  RepairCheck check;
  const Problem q = reread(text);
  SentenceGame sg(q);
  check.realizable = realizable(sg.game(), q.semantics);
  if (!check.realizable) return check;
  std::vector<int> new_sentences;
  for (int s = 0; s < q.num_sentences(); ++s)
    if (std::count(added.begin(), added.end(), q.sentences[static_cast<std::size_t>(s)].where.line)) new_sentences.push_back(s);
  const SeparationVerdict separation = well_separation(sg);
  check.already_not_well_separated = !was_well_separated;
  check.well_separated =
      separation.separation == Separation::WellSeparated ||
      (!was_well_separated && std::none_of(new_sentences.begin(), new_sentences.end(), [&](int s) {
        return std::count(separation.core.begin(), separation.core.end(), s) > 0;
      }));
  check.each_needed = new_sentences.size() == added.size();
  for (int s : new_sentences) {
    if (!check.each_needed) break;
    std::vector<bool> keep(q.sentences.size(), true);
    keep[static_cast<std::size_t>(s)] = false;
    sg.select(keep);
    check.each_needed = !realizable(sg.game(), q.semantics);
  }
  if (added.empty()) check.each_needed = true;
  return check;
}

// Weakenings: one sentence of the robot's in the core left out.
void weakenings(const Problem& p, const Explanation& e, const std::string& text, const RereadTask& reread,
                bool was_well_separated, const RepairOptions& options, RepairReport& report) {
  if (!e.core) return;
  const std::vector<bool> system = sentences_of(p, Side::System);
  for (int s : e.core->sentences) {
    if (report.repairs.size() >= options.max_repairs) break;
    if (!system[static_cast<std::size_t>(s)]) continue;
    Repair r;
    r.kind = Repair::Kind::Weakening;
    r.removed_sentence = s;
    r.sentences = {p.sentences[static_cast<std::size_t>(s)].text};
    r.lines = {p.sentences[static_cast<std::size_t>(s)].where.line};
    r.edit.comment_out = r.lines.front();
    r.checked = check_repaired(reread, was_well_separated, edited_text(text, r.edit), {});
    if (r.checked.ok()) report.repairs.push_back(std::move(r));
    else ++report.refused;
  }
}

std::string percent(double share) {
  const double pc = share * 100;
  if (pc > 0 && pc < 1) return "under 1%";
  return std::to_string(static_cast<int>(std::lround(pc))) + "%";
}

std::string checked_words(const Repair& r) {
  std::string out = "checked: the repaired task is realizable; ";
  out += r.checked.already_not_well_separated ? "it was not well separated before, and the added sentences are not to blame"
                                              : "it is well separated (the robot cannot force the environment to break "
                                                "its assumptions)";
  if (r.kind == Repair::Kind::Assumption)
    out += r.assumptions.size() == 1 ? "; the assumption is needed (without it the task is unrealizable)"
                                     : "; each added assumption is needed (without any one the task is unrealizable)";
  return out;
}

}  // namespace

RereadTask reread_as_file(const Problem& problem) {
  return [path = problem.file, semantics = problem.semantics](const std::string& text) {
    return problem_from_text(text, path, semantics);
  };
}

RepairReport find_repairs(const Problem& problem, const Explanation& e, const std::string& text, const RereadTask& reread,
                          const RepairOptions& options) {
  RepairReport report;
  const Cause cause = e.classification.cause;
  if (e.classification.realizable || cause == Cause::None || is_environment_side(cause)) return report;
  const auto start = Clock::now();
  report.attempted = true;
  report.language = task_language(text, problem.file);
  report.assumptions_cannot_help = robot_conflict(cause);
  MiningResult mined;
  bool was_well_separated = true;
  {
    SentenceGame game(problem);
    was_well_separated = well_separated(game);
    MiningOptions mining = options.mining;
    mining.well_separated = was_well_separated;
    if (!report.assumptions_cannot_help)
      mined = mine_assumptions(game, e.counterstrategy ? &*e.counterstrategy : nullptr, mining);
  }
  report.games = mined.games;
  report.mining_timed_out = mined.timed_out;
  for (const MinedRepair& m : mined.repairs) {
    Repair r;
    r.assumptions = m.assumptions;
    r.forbidden = m.forbidden;
    r.edit = place_assumptions(problem, report.language, text, m.assumptions);
    const std::string repaired = edited_text(text, r.edit, &r.lines);
    for (const auto& a : m.assumptions) r.sentences.push_back(assumption_sentence(problem, report.language, a));
    if (r.lines.size() != r.sentences.size()) {  // each sentence on a line of its own, or no repair
      ++report.refused;
      continue;
    }
    r.checked = check_repaired(reread, was_well_separated, repaired, r.lines);
    if (r.checked.ok()) report.repairs.push_back(std::move(r));
    else ++report.refused;
  }
  if (report.repairs.empty()) weakenings(problem, e, text, reread, was_well_separated, options, report);
  report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return report;
}

std::string repaired_text(const std::string& text, const Repair& r) { return edited_text(text, r.edit); }

std::string repairs_text(const Problem& p, const RepairReport& report) {
  if (!report.attempted) return "";
  std::string out = "REPAIRS";
  const bool any_assumption = std::any_of(report.repairs.begin(), report.repairs.end(),
                                          [](const Repair& r) { return r.kind == Repair::Kind::Assumption; });
  if (report.assumptions_cannot_help) {
    out += ": no assumption about the environment can make this possible: the robot's own sentences conflict "
           "whatever the environment does (the core above)\n";
  } else if (!any_assumption) {
    out += ": no assumption about the environment was found that makes this possible (safeties and livenesses "
           "of one sensor were tried";
    out += report.mining_timed_out ? ", until the time bound" : "";
    out += ")\n";
  } else {
    out += std::string(" (best first, in ") + std::string(language_name(report.language)) + "):\n";
  }
  if (!any_assumption && !report.repairs.empty())
    out += "the task becomes possible by weakening your goals:\n";
  int k = 0;
  for (const Repair& r : report.repairs) {
    out += std::string("  ") + std::to_string(++k) + ". ";
    if (r.kind == Repair::Kind::Assumption) {
      const bool live = std::all_of(r.assumptions.begin(), r.assumptions.end(), [](const auto& a) { return a.liveness; });
      out += std::string("assume of the environment") + (live ? std::string(" (a liveness)") : std::string(" (it forbids ") + percent(r.forbidden) + " of its moves)") + ":\n";
      for (std::size_t i = 0; i < r.sentences.size(); ++i)
        out += std::string("       ") + p.file + std::string(":") + std::to_string(r.lines[i]) + std::string(": ") + r.sentences[i] + "\n";
    } else {
      out += std::string("weaken your goals: leave out ") + p.file + std::string(":") + std::to_string(r.lines.front()) + std::string(": ") + r.sentences.front() + "\n";
    }
    out += std::string("     ") + checked_words(r) + "\n";
  }
  if (report.repairs.empty() && report.assumptions_cannot_help)
    out += "  no weakening of one sentence of the core makes it possible either\n";
  if (report.refused > 0)
    out += std::string("  (") + std::to_string(report.refused) + std::string(" candidate") + (report.refused == 1 ? "" : "s") +
           " failed the checks and are not shown)\n";
  return out;
}

nlohmann::json repairs_json(const Problem& p, const RepairReport& report) {
  using nlohmann::json;
  json list = json::array();
  for (const Repair& r : report.repairs) {
    json sentences = json::array();
    for (std::size_t i = 0; i < r.sentences.size(); ++i)
      sentences.push_back({{"file", p.file}, {"line", r.lines[i]}, {"text", r.sentences[i]}});
    json one{{"kind", r.kind == Repair::Kind::Assumption ? "assumption" : "weakening"},
             {"sentences", sentences},
             {"checked", {{"realizable", r.checked.realizable}, {"well_separated", r.checked.well_separated},
                          {"already_not_well_separated", r.checked.already_not_well_separated},
                          {"each_needed", r.checked.each_needed}}}};
    if (r.kind == Repair::Kind::Assumption) {
      json parts = json::array();
      for (const auto& a : r.assumptions) parts.push_back(a.liveness ? "env_liveness" : "env_safety");
      one["parts"] = parts;
      one["forbidden"] = r.forbidden;
      one["after_line"] = r.edit.insertions.empty() ? 0 : r.edit.insertions.front().after;
    } else {
      one["sentence"] = r.removed_sentence;
    }
    list.push_back(std::move(one));
  }
  return json{{"attempted", report.attempted}, {"language", language_name(report.language)},
              {"assumptions_cannot_help", report.assumptions_cannot_help}, {"timed_out", report.mining_timed_out},
              {"refused", report.refused}, {"games", report.games}, {"seconds", report.seconds}, {"repairs", list}};
}

}  // namespace mnemo::analysis
