#include "analysis/checks/pulse_lost_in_motion.hpp"

#include <algorithm>
#include <cctype>
#include <regex>

#include "analysis/checks/support.hpp"
#include "analysis/game_checks.hpp"
#include "analysis/sentence_game.hpp"
#include "synth/bdd_manager.hpp"

namespace mnemo::analysis {

namespace {

bdd next_holds(int var) { return bdd_ithvar(BddManager::primed(var)); }

// The sensors f reads in the next state, and whether it reads `var` in the current one.
void reads(const Formula& f, const Problem& p, int var, std::vector<int>& sensors, bool& latch) {
  for_each_atom(f, [&](int v, bool primed) {
    if (v == var && !primed) latch = true;
    if (primed && p.spec.variables[static_cast<std::size_t>(v)].owner == Owner::Env) sensors.push_back(v);
  });
  std::sort(sensors.begin(), sensors.end());
  sensors.erase(std::unique(sensors.begin(), sensors.end()), sensors.end());
}

// The robot's region changes in the step: some region bit (or region proposition) differs.
bdd moving(const Problem& p) {
  bdd out = bddfalse;
  for (int b : p.region_bits) out |= holds(b) ^ next_holds(b);
  return out;
}

bool is_ltl(const Problem& p, int s) {
  const std::string& text = p.sentences[static_cast<std::size_t>(s)].text;
  return text.find("[]") != std::string::npos || text.find("next(") != std::string::npos;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string name(const Problem& p, int var) { return p.spec.variables[static_cast<std::size_t>(var)].name; }

std::string joined(const std::vector<std::string>& parts, const std::string& between) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? between : "") + parts[i];
  return out;
}

// The stay-there, in the task's grammar: structured English, or LTLMoP's `parser: ltl`.
std::string stay_sentence(const Problem& p, const SensorMemory& m, const std::vector<int>& setters, bool ltl) {
  std::vector<std::string> sensed;
  if (ltl) {
    for (int s : setters) sensed.push_back("next(e." + name(p, s) + ")");
    std::vector<std::string> stay;
    for (const auto& r : p.region_names)
      if (!r.locative) stay.push_back("(next(s." + r.name + ") <-> s." + r.name + ")");
    const std::string any = sensed.size() > 1 ? "(" + joined(sensed, " | ") + ")" : sensed.front();
    return "[]((!s." + name(p, m.var) + " & " + any + ") -> (" + joined(stay, " & ") + "))";
  }
  for (int s : setters) sensed.push_back("you are sensing " + name(p, s));
  const std::string any = sensed.size() > 1 ? "(" + joined(sensed, " or ") + ")" : sensed.front();
  return "If you were not activating " + name(p, m.var) + " and " + any + " then stay there";
}

// The memory grammar's own sentence for a memory with no reset, when the task says what it is for
// as Listing 3 does ("If you are activating memo_truck then visit memo_dock", memo_dock remembering
// "you are in loading_dock"): "After the first time you have sensed truck, go to loading_dock.".
std::string memory_grammar_sentence(const Problem& p, const SensorMemory& m, const std::vector<int>& setters,
                                    bool resets) {
  if (resets || setters.size() != 1) return {};
  const std::string v = lower(name(p, m.var));
  std::string requirement;
  for (const auto& s : p.sentences) {
    std::smatch what;
    const std::string text = lower(s.text);
    if (std::regex_match(text, what, std::regex("if you are activating (\\w+) then (.+?)\\.?")) && what[1] == v)
      requirement = what[2];
  }
  if (requirement.empty()) return {};
  std::smatch visit;
  if (std::regex_match(requirement, visit, std::regex("(visit|go to) (\\w+)"))) {
    // A hand-written memory of a region stands for the visit itself.
    const std::string w = visit[2];
    for (const auto& s : p.sentences) {
      std::smatch region;
      const std::string text = lower(s.text);
      if (std::regex_match(text, region,
                           std::regex("do (\\w+) if and only if you are in (\\w+) or you were activating (\\w+)\\.?")) &&
          region[1] == w && region[3] == w)
        requirement = "go to " + region[2].str();
    }
  }
  return "After the first time you have sensed " + name(p, setters.front()) + ", " + requirement + ".";
}

}  // namespace

std::vector<SensorMemory> sensor_memories(const Problem& p) {
  std::vector<SensorMemory> out;
  if (p.region_bits.empty()) return out;  // no motion, nothing set on arrival
  std::vector<bool> is_bit(p.spec.variables.size(), false);
  for (int b : p.region_bits) is_bit[static_cast<std::size_t>(b)] = true;
  for (const Requirement& r : p.spec[Part::SysTrans]) {
    if (r.origin < 0) continue;
    for (const Formula& c : top_level_conjuncts(r.formula)) {
      // X v <-> F, F <-> X v, or F -> X v, with v a robot proposition other than the region's.
      Formula v, f;
      auto next_atom = [&](const Formula& a) {
        return a->op == Op::Atom && a->primed && p.spec.variables[static_cast<std::size_t>(a->var)].owner == Owner::Sys &&
               !is_bit[static_cast<std::size_t>(a->var)];
      };
      if (c->op == Op::Iff && next_atom(c->lhs)) v = c->lhs, f = c->rhs;
      else if (c->op == Op::Iff && next_atom(c->rhs)) v = c->rhs, f = c->lhs;
      else if (c->op == Op::Implies && next_atom(c->rhs)) v = c->rhs, f = c->lhs;
      else continue;
      SensorMemory m;
      m.var = v->var;
      bool latch = false;
      reads(f, p, m.var, m.sensors, latch);
      // A memory keeps what it saw: it reads itself (`G(X beep <-> X visitor)` or `If you are sensing
      // visitor then do beep` is a reaction, which a pulse during a motion misses but nothing remembers).
      if (m.sensors.empty() || !latch) continue;
      if (std::any_of(out.begin(), out.end(), [&](const SensorMemory& o) { return o.var == m.var; })) continue;
      m.sentence = r.origin;
      m.update = f;
      m.iff = c->op == Op::Iff;
      out.push_back(std::move(m));
    }
  }
  return out;
}

namespace {

bdd sensed_by(const std::vector<int>& sensors) {
  bdd out = bddfalse;
  for (int s : sensors) out |= next_holds(s);
  return out;
}

// The steps of reachable states, allowed by both safeties, that sense a sensor setting m, set m
// and move the robot.
bdd forgetting_steps(const SymbolicGame& g, const Problem& p, const bdd& reached, int var, const bdd& sensed) {
  return reached & g.env_trans & g.sys_trans & !holds(var) & next_holds(var) & sensed & moving(p);
}

}  // namespace

std::vector<Finding> check_pulse_lost_in_motion(const Problem& p) {
  std::vector<SensorMemory> memories = sensor_memories(p);
  if (memories.empty()) return {};
  SentenceGame sg(p);
  SymbolicGame& g = sg.game();
  const bdd reached = reachable_states(g);
  std::vector<Finding> out;
  for (const SensorMemory& m : memories) {
    // The sensors that set it (true, they can make F true with v false: not a reset read negated),
    // and whether it resets (F with v true is not always true).
    SymbolicGame::EncodeMemo memo;
    const bdd update = SymbolicGame::encode(m.update, memo);
    const bdd unset = bdd_restrict(update, !holds(m.var));
    std::vector<int> setters;
    for (int s : m.sensors)
      if ((bdd_restrict(unset, next_holds(s)) & !bdd_restrict(unset, !next_holds(s))) != bddfalse) setters.push_back(s);
    const bool resets = m.iff && bdd_restrict(update, holds(m.var)) != bddtrue;
    if (setters.empty()) continue;
    const bdd sensed = sensed_by(setters);
    const bdd steps = forgetting_steps(g, p, reached, m.var, sensed);
    if (steps == bddfalse) continue;
    // An example step: where the robot is, what it senses, and where the step goes.
    const bdd next_cube = g.next_inputs & g.next_outputs;
    const bdd from = bdd_exist(steps, next_cube);
    const std::vector<bool> at = example_valuation(p, from);
    bdd here = bddtrue;
    for (int k = 0; k < p.spec.num_vars(); ++k) here &= at[static_cast<std::size_t>(k)] ? holds(k) : !holds(k);
    const std::vector<bool> to = example_valuation(p, g.unprime(bdd_exist(steps & here, current_cube(g))));
    const std::string v = name(p, m.var);
    std::vector<std::string> sensor_names;
    for (int s : setters) sensor_names.push_back(name(p, s));
    const std::string sensors = joined(sensor_names, " or ");

    // The stay-there added to the safety: is the task still realizable with it?
    bdd stay = bddtrue;
    for (int b : p.region_bits) stay &= bdd_biimp(holds(b), next_holds(b));
    const bdd kept = g.sys_trans;
    const bool realizable_before = realizable(g, p.semantics);
    g.sys_trans = kept & bdd_imp((!holds(m.var)) & sensed, stay);
    const bool realizable_with_stay = realizable(g, p.semantics);
    g.sys_trans = kept;

    const bool ltl = is_ltl(p, m.sentence);
    const int line = p.sentences[static_cast<std::size_t>(m.sentence)].where.line;
    std::vector<std::string> notes = {
        "'" + v + "' remembers that " + sensors + " was sensed, but the step that sets it may also move the robot (" +
            "e.g. from " + p.region_of(at) + " toward " + p.region_of(to) + " with " + sensors + " sensed" +
            "); the executor sets '" + v + "' only on arrival, so a pulse of " + sensors +
            " that ends during that motion is lost and '" + v + "' is never set (Problem 2 of Raman, Xu, Kress-Gazit, "
            "\"Avoiding Forgetfulness\", IROS 2012)",
        "fix: add after line " + std::to_string(line) + ": `" + stay_sentence(p, m, setters, ltl) +
            "`, so that the step that starts remembering keeps the robot where it is and is committed at once" +
            (realizable_with_stay ? std::string(realizable_before ? " (checked: the task stays realizable with it)"
                                                                  : "")
                                  : std::string(" (but with it the task is unrealizable: the sensor can hold the robot "
                                                "in place for ever)"))};
    if (!ltl) {
      const std::string own = memory_grammar_sentence(p, m, setters, resets);
      notes.push_back(own.empty()
                          ? "or write it in the memory grammar (`parser: memory`: `" +
                                (resets ? "After you have sensed " + sensors + " then ... until ..."
                                        : "After the first time you have sensed " + sensors + ", ...") +
                                "`), which adds the stay-there itself"
                          : "or write it in the memory grammar (`parser: memory`), which adds the stay-there itself: `" +
                                own + "`");
    }
    out.push_back(warning(kPulseLostInMotion, sentence_where(p, m.sentence),
                          "a pulse of " + sensors + " that ends while the robot moves is forgotten: '" + v +
                              "' has no stay-there",
                          std::move(notes), {m.sentence}));
  }
  return out;
}

}  // namespace mnemo::analysis
