// Table I of Raman, Xu and Kress-Gazit, "Avoiding Forgetfulness" (IROS 2012): the memory forms.
//
// phi is the Boolean formula of a phrase read as a state formula; D is G for a safety requirement
// ("do", "activate", "sense") and GF for a liveness ("visit", "go to", "repeatedly"). A requirement
// D(f) over a state formula f is emitted as the system safety X f (so it binds from the first move
// on, as LTLMoP's G(X phi) does) or as the system liveness f. Every memory is a system proposition,
// false initially, updated by G(X m <-> ((set | m) & !reset)) (memory.hpp). "visit all G" gives one
// requirement per member and, where the memory remembers the requirement, one memory per member.
//
//   1   once C then R from now on        D(m_c -> phi_R)          m_c:  set X phi_C
//   *1  only once/after C then R ...     type 1 + G(!X m_c -> !X phi_R)
//   2   R [at least once]                GF(m_r)                  m_r:  set X phi_R
//   *2  eventually R only once           type 2 + G(m_r -> !X phi_R)
//   3   while C then R                   D(phi_C -> m_cr)         m_cr: set X phi_R & phi_C
//   *3  if C then [eventually] R only once   type 3 + G(m_cr -> !X phi_R)
//   4   after/once C1 then R until C2    D(m_12 -> phi_R)         m_12: set X phi_1, reset X phi_2
//   *4  after each time C, R             D(m_cr -> phi_R)         m_cr: set X phi_C, reset X phi_R
//   *5  after the first time C, R        D(m_c -> m_cr)           m_c: set X phi_C;
//                                                                 m_cr: set X phi_R & X m_c
//
// Readings decided where the paper leaves room (memory-grammar.md agrees with the paper's Table I):
// - "After C then R" with neither "repeatedly" nor "until" is type 1; "If C then visit r" keeps the
//   base grammar's GF(C -> r) in both grammars (Table I's conditional forms are "only once" ones).
// - Type *5 needs two memories; Listing 2's list of five omits the requirement's (m_truck_loading_dock).
// - Memories are named after the full proposition names (m_check_in_desk where the paper says
//   m_check_in, m_loading_dock for m_dock).
// - Conditions are state formulas: the past tense ("you were in") has no place in them.
#include <set>

#include "english/translator.hpp"

namespace mnemo::english {

namespace {

// A locative's key (between$r1$and$r2$, near$r1$50$) as a word of a memory's name: between_r1_and_r2.
std::string name_word(const std::string& name) {
  std::string out;
  for (char c : name) out += c == '$' ? '_' : c;
  while (name.find('$') != std::string::npos && !out.empty() && out.back() == '_') out.pop_back();
  return out;
}

void atom_names(const Formula& f, const Vocabulary& v, std::vector<std::string>& out) {
  for_each_atom(f, [&](int var, bool) {
    if (v[var].kind == PropKind::Memory || v[var].kind == PropKind::Stay) return;
    std::string word = name_word(v[var].name);
    for (const auto& n : out)
      if (n == word) return;
    out.push_back(word);
  });
}

}  // namespace

int Translator::memory(const Sentence& s, const std::vector<Formula>& named_after, const Formula& set,
                       const Formula& reset, const std::string& remembers) {
  std::vector<std::string> names;
  for (const auto& f : named_after) atom_names(f, v_, names);
  std::string stem = "m";
  for (const auto& n : names) stem += "_" + n;
  if (names.empty()) stem += "_event";
  bool created = false;
  const MemoryProposition& m = registry_.get(v_, stem, set, reset, remembers, s.index, created);
  int var = m.var;
  if (created)
    for (auto& r : MemoryRegistry::definition(m, v_, options_.stay_there)) push(r.part, r.formula);
  return var;
}

namespace {

// D is G for a safety requirement, GF for a liveness.
bool is_liveness(const Requirement& q) { return q.kind != Requirement::Safety; }

std::string done(const Requirement& q, const std::string& what) {
  return is_liveness(q) ? "the robot has visited " + what : "'" + what + "' has held";
}

}  // namespace

void Translator::at_least_once(const Sentence& s, bool only_once) {
  const Requirement& q = s.req;
  if (q.kind == Requirement::Stay || q.kind == Requirement::VisitAndStay)
    fail(s, q.column, q.length, "'stay there' cannot be remembered", {"write 'if <condition> then stay there'"});
  Reading r{Mode::Memory};
  for (const auto& m : members(s, *q.expr, r)) {
    Formula later = next(s, *q.expr, m.formula);
    int mem = memory(s, {m.formula}, later, f_false(), "that " + done(q, m.text) + " at least once");
    push(Part::SysLiveness, f_atom(mem));
    if (only_once) push(Part::SysTrans, f_implies(f_atom(mem), f_not(later)));
  }
}

void Translator::memory_form(const Sentence& s) {
  const Requirement& q = s.req;
  if (s.form == Form::EventuallyOnlyOnce) {
    at_least_once(s, true);
    return;
  }
  if (q.kind == Requirement::Stay || q.kind == Requirement::VisitAndStay)
    fail(s, q.column, q.length, "'stay there' cannot be the requirement of a memory sentence",
         {"write 'if <condition> then stay there'"});
  Reading r{Mode::Memory};
  bool live = is_liveness(q);
  auto emit = [&](const Formula& f) {
    if (live) push(Part::SysLiveness, f);
    else push(Part::SysTrans, next(s, *q.expr, f));
  };
  Formula c = read(s, *s.cond, r);
  Formula c_next = next(s, *s.cond, c);
  std::string c_text = text(s, *s.cond);
  std::vector<Member> reqs = members(s, *q.expr, r);

  switch (s.form) {
    case Form::Once:
    case Form::OnlyOnce: {
      int m = memory(s, {c}, c_next, f_false(), "that " + c_text);
      for (const auto& req : reqs) {
        emit(f_implies(f_atom(m), req.formula));
        if (s.form == Form::OnlyOnce)
          push(Part::SysTrans, f_implies(f_not(f_atom(m, true)), f_not(next(s, *q.expr, req.formula))));
      }
      return;
    }
    case Form::While:
    case Form::IfThenOnlyOnce: {
      for (const auto& req : reqs) {
        Formula req_next = next(s, *q.expr, req.formula);
        int m = memory(s, {c, req.formula}, f_and(req_next, c), f_false(),
                       "that " + done(q, req.text) + " while " + c_text);
        emit(f_implies(c, f_atom(m)));
        if (s.form == Form::IfThenOnlyOnce) push(Part::SysTrans, f_implies(f_atom(m), f_not(req_next)));
      }
      return;
    }
    case Form::Until: {
      Formula c2 = read(s, *s.cond2, r);
      int m = memory(s, {c, c2}, c_next, next(s, *s.cond2, c2),
                     "that " + c_text + " (forgotten when " + text(s, *s.cond2) + ")");
      for (const auto& req : reqs) emit(f_implies(f_atom(m), req.formula));
      return;
    }
    case Form::EachTime: {
      for (const auto& req : reqs) {
        int m = memory(s, {c, req.formula}, c_next, next(s, *q.expr, req.formula),
                       "that " + c_text + " (forgotten " +
                           (live ? "on reaching " + req.text : "once '" + req.text + "' holds") + ")");
        emit(f_implies(f_atom(m), req.formula));
      }
      return;
    }
    case Form::FirstTime: {
      int mc = memory(s, {c}, c_next, f_false(), "that " + c_text);
      for (const auto& req : reqs) {
        int mcr = memory(s, {c, req.formula}, f_and(next(s, *q.expr, req.formula), f_atom(mc, true)), f_false(),
                         "that " + done(q, req.text) + " after the first time " + c_text);
        emit(f_implies(f_atom(mc), f_atom(mcr)));
      }
      return;
    }
    default: base(s); return;
  }
}

}  // namespace mnemo::english
