#include "english/meaning.hpp"

#include <stdexcept>

#include "english/translator.hpp"

namespace mnemo::english {

Translation translate(const std::vector<Sentence>& sentences, Vocabulary vocabulary, const MeaningOptions& options) {
  return Translator(std::move(vocabulary), options).run(sentences);
}

Translation Translator::run(const std::vector<Sentence>& sentences) {
  // Groups are known in advance only to say "used before it is defined" rather than "unknown".
  for (const auto& s : sentences)
    if (s.form == Form::Group) v_.all_groups.emplace(s.name.name, Group{s.name.name, {}, s.index, s.source.line, {}});
  Translation t;
  t.sentences.resize(sentences.size());
  for (std::size_t i = 0; i < sentences.size(); ++i) {
    out_ = &t.sentences[i];
    const Sentence& s = sentences[i];
    if (is_mission(s.form)) mission(s);
    else if (*memory_type(s.form) != '\0') memory_form(s);
    else base(s);
  }
  out_ = nullptr;
  t.memories = registry_.memories();
  t.vocabulary = std::move(v_);
  return t;
}

std::string Translator::text(const Sentence& s, int column, int length) const {
  const std::string& line = s.source.line_text;
  std::size_t from = static_cast<std::size_t>(std::max(1, column) - 1);
  if (from >= line.size()) return "";
  return line.substr(from, static_cast<std::size_t>(std::max(0, length)));
}

void Translator::fail(const Sentence& s, int column, int length, const std::string& message,
                      std::vector<std::string> notes) const {
  throw InputError(s.source.span(column, length), message, std::move(notes));
}

Part Translator::safety_part(const Formula& f) const {
  bool robot = false, any = false;
  for_each_atom(f, [&](int var, bool) {
    any = true;
    robot = robot || v_.is_robot(var);
  });
  return (robot || !any) ? Part::SysTrans : Part::EnvTrans;
}

Part Translator::liveness_part(const Formula& f) const {
  return safety_part(f) == Part::SysTrans ? Part::SysLiveness : Part::EnvLiveness;
}

Formula Translator::next(const Sentence& s, const Expr& where, const Formula& f) {
  try {
    return f_next(f);
  } catch (const std::invalid_argument&) {
    fail(s, where.column, where.length, "'start of' / 'end of' cannot be read one step later here",
         {"a GR(1) formula reads at most one step ahead"});
  }
}

int Translator::resolve(const Sentence& s, const Expr& e, const Reading& r) {
  int var = v_.find(e.name);
  if (e.kind == Expr::Locative) {
    // The compiler puts every locative the sentences use into the vocabulary (compile.cpp).
    if (var < 0 || v_[var].kind != PropKind::Region)
      fail(s, e.column, e.length, "the region '" + e.locative.text() + "' is not part of the task's map",
           {"locatives are regions of the decomposed map: compile the whole task (english/compile.hpp)"});
  } else if (var < 0 || v_[var].kind == PropKind::Stay) {
    if (v_.groups.count(e.name) != 0 || v_.all_groups.count(e.name) != 0)
      fail(s, e.column, e.length, "'" + e.name + "' is a group, not a proposition",
           {"write 'any " + e.name + "' (one of them) or 'all " + e.name + "' (each of them)"});
    for (const auto& d : v_.disabled)
      if (d == e.name)
        fail(s, e.column, e.length, "'" + e.name + "' is disabled in this task",
             {"it is declared with 0 in the Sensors:/Actions: list; set it to 1 to use it"});
    std::vector<std::string> known;
    for (const auto& p : v_.propositions())
      if (p.kind != PropKind::Stay) known.push_back(p.name);
    std::string near = closest_name(e.name, known);
    std::vector<std::string> notes;
    if (!near.empty()) notes.push_back("did you mean '" + near + "'?");
    notes.push_back("known names are the enabled sensors and actions, the customs and the regions of the map");
    fail(s, e.column, e.length, "unknown proposition or region '" + e.name + "'", notes);
  }
  PropKind kind = v_[var].kind;
  const std::string shown = e.kind == Expr::Locative ? e.locative.text() : e.name;  // the user's words
  std::string where = *r.what ? std::string(" (in ") + r.what + ")" : std::string();
  if (r.robot_only && kind == PropKind::Sensor)
    fail(s, e.column, e.length, "sensor '" + e.name + "' where only robot propositions may stand" + where,
         {"the robot cannot choose a sensor's value; use an action, a custom proposition or a region"});
  if (r.sensors_only && kind != PropKind::Sensor)
    fail(s, e.column, e.length, "robot proposition '" + shown + "' where only sensors may stand" + where,
         {"the environment's initial condition speaks of sensors only"});
  if (r.regions_only && kind != PropKind::Region)
    fail(s, e.column, e.length, "'" + e.name + "' is not a region" + where, {"expected a region of the map"});
  if (r.no_regions && kind == PropKind::Region)
    fail(s, e.column, e.length, "region '" + shown + "' where only actions and customs may stand" + where,
         {r.mode == Mode::Event ? "a region is where the robot is: only actions and customs are set, reset or toggled"
                                : "write the initial region as 'robot starts in <region>'"});
  return var;
}

const Group& Translator::group(const Sentence& s, const Expr& e) {
  for (const std::string& name : {e.name, e.name + "s", e.name + "es"}) {
    auto it = v_.groups.find(name);
    if (it != v_.groups.end()) return it->second;
  }
  for (const std::string& name : {e.name, e.name + "s", e.name + "es"}) {
    auto it = v_.all_groups.find(name);
    if (it != v_.all_groups.end())
      fail(s, e.column, e.length, "group '" + name + "' is used before it is defined",
           {"it is defined on line " + std::to_string(it->second.line) + "; define a group above its first use"});
  }
  std::vector<std::string> known;
  for (const auto& [name, g] : v_.groups) known.push_back(name);
  std::string near = closest_name(e.name, known);
  std::vector<std::string> notes;
  if (!near.empty()) notes.push_back("did you mean '" + near + "'?");
  notes.push_back("define it first: group " + e.name + " is <a>, <b>, <c>");
  fail(s, e.column, e.length, "unknown group '" + e.name + "'", notes);
}

// A group's member read as a name, located where the group was named (for its diagnostics).
static Expr member_atom(const Expr& group_ref, const std::string& member) {
  Expr atom;
  atom.kind = Expr::Name;
  atom.name = member;
  atom.column = group_ref.column;
  atom.length = group_ref.length;
  return atom;
}

Formula Translator::read(const Sentence& s, const Expr& e, const Reading& r, bool prime) {
  switch (e.kind) {
    case Expr::True: return f_true();
    case Expr::False: return f_false();
    case Expr::Not: return f_not(read(s, *e.a, r, prime));
    case Expr::And: return f_and(read(s, *e.a, r, prime), read(s, *e.b, r, prime));
    case Expr::Or: return f_or(read(s, *e.a, r, prime), read(s, *e.b, r, prime));
    case Expr::Name:
    case Expr::Locative: {
      int var = resolve(s, e, r);
      if (r.mode == Mode::Event) prime = !v_.is_robot(var);
      return f_atom(var, prime && !(r.env && v_.is_robot(var)));
    }
    case Expr::Any:
    case Expr::All: {
      const Group& g = group(s, e);
      std::vector<Formula> parts;
      for (const auto& m : g.members) {
        parts.push_back(read(s, member_atom(e, m), r, prime));
      }
      return e.kind == Expr::Any ? f_or(parts) : f_and(parts);
    }
    case Expr::StartOf:
    case Expr::EndOf: {
      Formula now = read(s, *e.a, r, false);
      Formula later = next(s, e, now);
      return e.kind == Expr::StartOf ? f_and(f_not(now), later) : f_and(now, f_not(later));
    }
    case Expr::Tensed: {
      if (r.mode == Mode::Requirement || r.mode == Mode::Init)
        fail(s, e.column, e.length, "a condition phrase cannot stand here", {"it belongs after 'if', 'once', 'after', 'while' or 'unless'"});
      Reading inner = r;
      if (e.verb == Verb::Activate) {
        inner.robot_only = true;
        inner.what = "'activating'";
      }
      if (e.verb == Verb::In) {
        inner.regions_only = true;
        inner.what = "'in'/'visited'";
      }
      if (r.mode == Mode::Memory) {
        if (e.tense == Tense::Past)
          fail(s, e.column, e.length, "the past tense has no meaning in a memory sentence",
               {"write 'you have sensed/activated/visited ...' for what happened before, or 'you are ...' for now"});
        return read(s, *e.a, inner, false);
      }
      if (e.tense == Tense::Perfect)
        fail(s, e.column, e.length, "the perfect tense only conditions the memory forms",
             {"use it after 'once', 'after', 'only once', 'after each time', 'after the first time', 'while'"});
      bool p = e.tense == Tense::Present && (r.mode == Mode::Event || r.next);
      if (r.mode == Mode::Event) {
        inner.mode = Mode::Condition;
        inner.next = true;
      }
      return read(s, *e.a, inner, p);
    }
  }
  return f_false();
}

std::vector<Member> Translator::members(const Sentence& s, const Expr& e, const Reading& r) {
  std::vector<Member> out;
  if (e.kind == Expr::All) {
    const Group& g = group(s, e);
    for (std::size_t i = 0; i < g.members.size(); ++i) {
      out.push_back({read(s, member_atom(e, g.members[i]), r, r.next), i < g.words.size() ? g.words[i] : g.members[i]});
    }
  } else {
    out.push_back({read(s, e, r, r.next), text(s, e)});
  }
  return out;
}

void Translator::define_group(const Sentence& s) {
  if (v_.groups.count(s.name.name) != 0)
    fail(s, s.name.column, s.name.length, "group '" + s.name.name + "' is defined twice");
  if (v_.find(s.name.name) >= 0)
    fail(s, s.name.column, s.name.length, "'" + s.name.name + "' is already a proposition; a group needs a name of its own");
  Group g{s.name.name, {}, s.index, s.source.line, {}};
  for (std::size_t i = 0; i < s.members.size(); ++i) {
    const NameRef& m = s.members[i];
    const ExprPtr& locative = i < s.member_exprs.size() ? s.member_exprs[i] : nullptr;
    Expr atom;
    atom.kind = Expr::Name;
    atom.name = m.name;
    atom.column = m.column;
    atom.length = m.length;
    resolve(s, locative ? *locative : atom, Reading{});
    g.members.push_back(m.name);
    g.words.push_back(locative ? locative->locative.text() : m.name);
  }
  v_.groups[g.name] = g;
}

void Translator::initial(const Sentence& s) {
  if (s.form == Form::EnvStarts) {
    const Expr& e = *s.init_with;
    if (e.kind == Expr::True || e.kind == Expr::False) {
      std::vector<Formula> all;
      for (int var = 0; var < static_cast<int>(v_.propositions().size()); ++var)
        if (v_[var].kind == PropKind::Sensor) all.push_back(e.kind == Expr::True ? f_atom(var) : f_not(f_atom(var)));
      push(Part::EnvInit, f_and(all));
      return;
    }
    Reading r{Mode::Init};
    r.sensors_only = true;
    r.what = "the environment's initial condition";
    push(Part::EnvInit, read(s, e, r));
    return;
  }
  if (s.init_region) {
    Reading r{Mode::Init};
    r.regions_only = true;
    r.what = "the robot's initial region";
    push(Part::SysInit, read(s, *s.init_region, r));
  }
  if (s.init_with) {
    const Expr& e = *s.init_with;
    if (e.kind == Expr::True || e.kind == Expr::False) {
      // LTLMoP: every action and custom proposition (memory propositions start false anyway).
      std::vector<Formula> all;
      for (int var = 0; var < static_cast<int>(v_.propositions().size()); ++var) {
        PropKind k = v_[var].kind;
        if (k == PropKind::Action || k == PropKind::Custom)
          all.push_back(e.kind == Expr::True ? f_atom(var) : f_not(f_atom(var)));
      }
      push(Part::SysInit, f_and(all));
      return;
    }
    Reading r{Mode::Init};
    r.robot_only = true;
    r.no_regions = true;
    r.what = "the robot's initial condition";
    push(Part::SysInit, read(s, e, r));
  }
}

void Translator::event(const Sentence& s) {
  Expr target;
  target.kind = Expr::Name;
  target.name = s.name.name;
  target.column = s.name.column;
  target.length = s.name.length;
  Reading t{Mode::Event};
  t.robot_only = true;
  t.no_regions = true;
  t.what = "a set/reset/toggle macro";
  int var = resolve(s, target, t);
  Reading r{Mode::Event};
  Formula now = f_atom(var), later = f_atom(var, true);
  Formula set = read(s, *s.cond, r);
  if (s.form == Form::Toggle) {
    push(Part::SysTrans, f_iff(later, f_xor(now, set)));
    return;
  }
  Formula reset = read(s, *s.cond2, r);
  push(Part::SysTrans, f_iff(later, f_and(f_or(set, now), f_not(reset))));
}

void Translator::conditional(const Sentence& s) {
  const Requirement& q = s.req;
  auto combine = [&](const Formula& c, const Formula& r) {
    if (s.form == Form::IfThen) return f_implies(c, r);
    if (s.form == Form::Unless) return f_or(r, c);
    return f_iff(c, r);
  };
  Reading cond{Mode::Condition};
  if (q.kind == Requirement::Safety || q.kind == Requirement::Stay) {
    Formula r;
    Part part = Part::SysTrans;
    if (q.kind == Requirement::Stay) {
      r = f_atom(v_.stay());
    } else {
      Reading rr{Mode::Requirement};
      rr.next = true;
      r = read(s, *q.expr, rr, true);
      part = safety_part(r);
    }
    cond.next = true;
    cond.env = part == Part::EnvTrans;
    push(part, combine(read(s, *s.cond, cond), r));
    return;
  }
  // Goals: inside a liveness nothing is primed, one goal per member of "visit all G".
  Reading rr{Mode::Requirement};
  Formula c = read(s, *s.cond, cond);
  for (const auto& m : members(s, *q.expr, rr)) {
    push(liveness_part(m.formula), combine(c, m.formula));
    if (q.kind == Requirement::VisitAndStay) {
      Reading now_cond{Mode::Condition};
      now_cond.next = true;
      push(Part::SysTrans, f_implies(f_and(read(s, *s.cond, now_cond), m.formula), f_atom(v_.stay())));
    }
  }
}

void Translator::base(const Sentence& s) {
  switch (s.form) {
    case Form::Group: define_group(s); return;
    case Form::EnvStarts:
    case Form::RobotStarts: initial(s); return;
    case Form::SetReset:
    case Form::Toggle: event(s); return;
    case Form::IfThen:
    case Form::Unless:
    case Form::Iff: conditional(s); return;
    default: break;
  }
  const Requirement& q = s.req;
  bool memory = options_.grammar == Grammar::Memory;
  if (memory && (q.at_least_once || q.eventually || q.kind == Requirement::Visit)) {
    at_least_once(s, false);
    return;
  }
  switch (q.kind) {
    case Requirement::Safety: {
      Reading r{Mode::Requirement};
      r.next = true;
      Formula f = read(s, *q.expr, r, true);
      push(safety_part(f), f);
      return;
    }
    case Requirement::Stay: push(Part::SysTrans, f_atom(v_.stay())); return;
    case Requirement::Visit:
    case Requirement::Repeatedly:
    case Requirement::VisitAndStay: {
      for (const auto& m : members(s, *q.expr, Reading{Mode::Requirement})) {
        push(liveness_part(m.formula), m.formula);
        // LTLMoP's "go to r and stay there": once there, never leave.
        if (q.kind == Requirement::VisitAndStay) push(Part::SysTrans, f_implies(m.formula, f_atom(v_.stay())));
      }
      return;
    }
  }
}

}  // namespace mnemo::english
