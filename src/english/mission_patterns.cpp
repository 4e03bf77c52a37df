// The meaning of the mission patterns of Menghi, Tsigkanos, Pelliccione, Ghezzi and Berger,
// "Specification Patterns for Robotic Missions" (IEEE TSE 2019), as GR(1) with memory
// propositions (the paper's Definition 1, memory.hpp). Their LTL templates are mostly outside
// GR(1); each one here is made of memories that remember the part of the past the template reads,
// safeties over them and one liveness. docs/grammar.md gives every template and formula.
//
// Conventions, those of Table I (table1.cpp), so that the patterns mix with its forms:
// - A run is read from its first move: position 0, where the robot was put, is no visit and no
//   sensing (memories are false there, and set by what holds in the next state). Each template is
//   the catalogue's, evaluated at position 1 of the run.
// - A place is visited at a position where the robot is in it (F A, G F A, !B U A). Where the
//   catalogue forbids visiting a place *again* (strict orders, fair patrolling, counts), a visit is
//   an entry: a step from outside the place into it (!A & X A), so that staying in a place, or a
//   stay-there step, is one visit, not many.
// - A memory set by a sensor gets the stay-there condition of Problem 2 (memory.cpp); memories set
//   by the robot's own arrival get none.
#include <functional>
#include <string>
#include <vector>

#include "english/translator.hpp"

namespace mnemo::english {

namespace {

Formula X(const Formula& f) { return f_next(f); }
// The robot enters the place in the next step.
Formula entry(const Formula& place) { return f_and(f_not(place), X(place)); }

// Bits enough for the values 0..n.
int width(int n) {
  int w = 1;
  while ((1 << w) <= n) ++w;
  return w;
}

// The counter over `bits` (bit 0 lowest) holds k.
Formula holds_value(const std::vector<int>& bits, int k, bool primed = false) {
  std::vector<Formula> parts;
  for (std::size_t i = 0; i < bits.size(); ++i) {
    Formula b = f_atom(bits[i], primed);
    parts.push_back(((k >> i) & 1) != 0 ? b : f_not(b));
  }
  return f_and(parts);
}

// A phrase as a word of a memory's name: letters, digits and single underscores.
std::string name_word(const std::string& text) {
  std::string out;
  for (char c : text) {
    bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (ok) out += c;
    else if (!out.empty() && out.back() != '_') out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out.empty() ? "place" : out;
}

std::string join(const std::vector<std::string>& words, const std::string& between) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) out += (i ? between : "") + words[i];
  return out;
}

bool reads(const Formula& f, const Vocabulary& v, PropKind kind) {
  bool found = false;
  for_each_atom(f, [&](int var, bool) { found = found || v[var].kind == kind; });
  return found;
}

// The names of the task's propositions a formula reads (not memories), for a memory's name.
std::string atom_words(const Formula& f, const Vocabulary& v) {
  std::vector<std::string> words;
  for_each_atom(f, [&](int var, bool) {
    if (v[var].kind == PropKind::Memory || v[var].kind == PropKind::Stay) return;
    std::string w = name_word(v[var].name);
    for (const auto& seen : words)
      if (seen == w) return;
    words.push_back(w);
  });
  return words.empty() ? "event" : join(words, "_");
}

class Pattern {
 public:
  Pattern(Translator& t, const Sentence& s) : t_(t), s_(s) {}

  void run() {
    switch (s_.form) {
      case Form::SequencedVisit:
      case Form::OrderedVisit:
      case Form::StrictOrderedVisit: return visit_in_order();
      case Form::FairVisit:
      case Form::FairPatrolling: return visit_fairly();
      case Form::Patrolling: return patrol();
      case Form::SequencedPatrolling:
      case Form::OrderedPatrolling:
      case Form::StrictOrderedPatrolling: return patrol_in_order();
      case Form::AtMostVisits:
      case Form::AtLeastVisits:
      case Form::ExactlyVisits: return count_visits();
      case Form::PastAvoidance: return avoid_before();
      case Form::Wait: return wait();
      case Form::DelayedReaction:
      case Form::PromptReaction:
      case Form::BoundReaction:
      case Form::BoundDelay: return react();
      default: return;
    }
  }

 private:
  Translator& t_;
  const Sentence& s_;
  std::vector<Formula> at_;          // the places, read now
  std::vector<std::string> text_;    // their words
  std::vector<std::string> word_;    // as words of names

  // The places, a group (bare or `all G`) standing for its members in order.
  void read_places(std::size_t at_least, const std::string& why) {
    Reading r{Mode::Memory};
    r.robot_only = true;
    r.what = "a place of a mission pattern";
    for (const ExprPtr& e : s_.places) {
      Expr all = *e;
      bool group = e->kind == Expr::All ||
                   (e->kind == Expr::Name && t_.v_.find(e->name) < 0 &&
                    (t_.v_.groups.count(e->name) != 0 || t_.v_.all_groups.count(e->name) != 0));
      all.kind = group ? Expr::All : e->kind;
      for (const Member& m : t_.members(s_, all, r)) {
        at_.push_back(m.formula);
        text_.push_back(m.text);
        word_.push_back(name_word(m.text));
      }
    }
    if (at_.size() < at_least) {
      const Expr& first = *s_.places.front();
      const Expr& last = *s_.places.back();
      t_.fail(s_, first.column, last.column + last.length - first.column, why,
              {at_least == 1 ? "name one place"
                             : "for one place write 'patrol <region>' or 'repeatedly visit <region>' (the same), or "
                               "'visit <region>' (at least once)"});
    }
    // Each place is read one step ahead somewhere: `start of` has no place here.
    for (std::size_t i = 0; i < at_.size(); ++i) t_.next(s_, *s_.places.front(), at_[i]);
  }

  void push(Part part, const Formula& f) { t_.push(part, f); }

  // A memory of Table I's shape, shared with any sentence that needs the same one.
  int memory(const std::string& name, const Formula& set, const Formula& reset, const std::string& remembers) {
    bool created = false;
    const MemoryProposition& m = t_.registry_.get(t_.v_, name, set, reset, remembers, s_.index, created);
    int var = m.var;
    if (created) define_requirements(var);
    return var;
  }
  int reserve(const std::string& name, const std::string& remembers) {
    return t_.registry_.reserve(t_.v_, name, remembers, s_.index);
  }
  void define(int var, const Formula& set, const Formula& reset, const Formula& stay_when = nullptr) {
    t_.registry_.define(var, set, reset, t_.v_, stay_when);
    define_requirements(var);
  }
  void define_requirements(int var) {
    for (const auto& m : t_.registry_.memories())
      if (m.var == var)
        for (auto& r : MemoryRegistry::definition(m, t_.v_, t_.options_.stay_there)) push(r.part, r.formula);
  }

  std::string all_words() const { return join(word_, "_"); }

  // Sequenced visit F(A1 & F(A2 & ... F An)): p_i remembers that A1, ..., Ai were visited in this
  // order (p_i set by X Ai & X p_{i-1}), the goal is GF p_n. Ordered visit adds (!A_{i+1} U A_i) as
  // G(!X p_i -> !X A_{i+1}); strict ordered visit adds that A_i is not entered again before
  // A_{i+1}: G(p_i & !A_i & X A_i -> X p_{i+1}).
  void visit_in_order() {
    read_places(2, "a visit in order needs two places or more");
    std::vector<int> p;
    for (std::size_t i = 0; i < at_.size(); ++i) {
      Formula set = i == 0 ? X(at_[0]) : f_and(X(at_[i]), f_atom(p[i - 1], true));
      std::vector<std::string> done(text_.begin(), text_.begin() + static_cast<long>(i) + 1);
      p.push_back(memory("m_seq_" + all_words() + "_" + std::to_string(i + 1), set, f_false(),
                         "that the robot has visited " + join(done, ", then ")));
    }
    push(Part::SysLiveness, f_atom(p.back()));
    if (s_.form == Form::SequencedVisit) return;
    for (std::size_t i = 0; i + 1 < at_.size(); ++i)
      push(Part::SysTrans, f_implies(f_not(f_atom(p[i], true)), f_not(X(at_[i + 1]))));
    if (s_.form != Form::StrictOrderedVisit) return;
    for (std::size_t i = 0; i + 1 < at_.size(); ++i)
      push(Part::SysTrans,
           f_implies(f_and({f_atom(p[i]), f_not(at_[i]), X(at_[i])}), f_atom(p[i + 1], true)));
  }

  // Patrolling: G F Ai for each place. One place is LTLMoP's `Patrol A`: GF A, exactly what
  // `Repeatedly visit A` says.
  void patrol() {
    read_places(1, "a patrol needs a place");
    for (const auto& a : at_) push(t_.liveness_part(a), a);
  }

  // Sequenced patrolling G F(A1 & F(A2 & ... F An)): q_i remembers that A1..Ai were visited in
  // order in this round; a round ends where An is reached with q_{n-1} (the goal, GF of it), and
  // the q's start again in the next step. Ordered patrolling adds, for i < n, that A_{i+1} is not
  // visited before A_i at first (states, as the ordered visit), and not entered again before A_i
  // was visited since the last entry into A_{i+1};
  // strict ordered patrolling adds, cyclically, that A_i is not entered again before A_{i+1}.
  void patrol_in_order() {
    read_places(2, "a patrol in an order needs two places or more");
    const std::size_t n = at_.size();
    std::vector<int> q;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      std::vector<std::string> done(text_.begin(), text_.begin() + static_cast<long>(i) + 1);
      q.push_back(reserve("m_patrol_" + all_words() + "_" + std::to_string(i + 1),
                          "that the robot has visited " + join(done, ", then ") + " in this round (a round ends on reaching " +
                              text_.back() + ")"));
    }
    Formula round_ends = f_and(at_.back(), f_atom(q.back()));
    for (std::size_t i = 0; i + 1 < n; ++i) {
      Formula set = i == 0 ? X(at_[0]) : f_and(X(at_[i]), f_atom(q[i - 1], true));
      // (set | q) & !(round_ends & !set) = set | (q & !round_ends): a new round may start at once
      define(q[i], set, f_and(round_ends, f_not(set)));
    }
    push(Part::SysLiveness, round_ends);
    if (s_.form == Form::SequencedPatrolling) return;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      int w = memory("m_" + word_[i] + "_since_" + word_[i + 1], X(at_[i]), entry(at_[i + 1]),
                     "that the robot has visited " + text_[i] + " since it last entered " + text_[i + 1]);
      push(Part::SysTrans, f_implies(entry(at_[i + 1]), f_or(f_atom(w), X(at_[i]))));
      // the first visit is a state, as in the ordered visit: a robot put in A_{i+1} leaves it
      // before A_i (Table I's type 2 memory of A_i, shared with "visit A_i")
      int v = memory("m_" + word_[i], X(at_[i]), f_false(), "that the robot has visited " + text_[i] + " at least once");
      push(Part::SysTrans, f_implies(f_not(f_atom(v, true)), f_not(X(at_[i + 1]))));
    }
    if (s_.form != Form::StrictOrderedPatrolling) return;
    for (std::size_t i = 0; i < n; ++i) {
      std::size_t k = (i + 1) % n;
      int z = memory("m_" + word_[i] + "_awaits_" + word_[k], entry(at_[i]), f_and(X(at_[k]), f_not(entry(at_[i]))),
                     "that the robot has entered " + text_[i] + " and not visited " + text_[k] + " since");
      push(Part::SysTrans, f_implies(f_and(f_atom(z), entry(at_[i])), X(at_[k])));
    }
  }

  // Fair patrolling: G F Ai for each place, and the numbers of entries into the places never
  // differ by more than one (fair_rounds). Fair visit: the same fairness, each place visited at
  // least once (F Ai: Table I's type 2 memory m_<Ai>, shared with "visit Ai").
  void visit_fairly() {
    read_places(2, s_.form == Form::FairVisit ? "a fair visit needs two places or more" : "a fair patrol needs two places or more");
    fair_rounds();
    for (std::size_t i = 0; i < at_.size(); ++i) {
      if (s_.form == Form::FairPatrolling) {
        push(t_.liveness_part(at_[i]), at_[i]);
        continue;
      }
      int v = memory("m_" + word_[i], X(at_[i]), f_false(), "that the robot has visited " + text_[i] + " at least once");
      push(Part::SysLiveness, f_atom(v));
    }
  }

  // The numbers of entries into the places never differ by more than one: r_i remembers that A_i
  // was entered in this round (its count is the highest); the round ends when every place has
  // been; entering A_i again in a round is allowed only in the step that ends it.
  void fair_rounds() {
    std::vector<int> r;
    for (std::size_t i = 0; i < at_.size(); ++i)
      r.push_back(reserve("m_fair_" + word_[i], "that the robot has entered " + text_[i] +
                                                    " in this round of the fair " +
                                                    (s_.form == Form::FairVisit ? "visit" : "patrol") +
                                                    " (a round ends when every place has been entered)"));
    std::vector<Formula> each;
    for (std::size_t j = 0; j < at_.size(); ++j) each.push_back(f_or(f_atom(r[j]), entry(at_[j])));
    Formula round_ends = f_and(each);
    for (std::size_t i = 0; i < at_.size(); ++i) {
      // next r_i = round_ends ? (r_i & entry_i) : (r_i | entry_i)
      define(r[i], f_and(entry(at_[i]), f_not(round_ends)), f_and(round_ends, f_not(entry(at_[i]))));
      push(Part::SysTrans, f_implies(f_and(f_atom(r[i]), entry(at_[i])), round_ends));
    }
  }

  // Restricted avoidance (at most N entries) and its duals: a binary counter of entries into A.
  // At most / exactly: the counter counts every entry and A is not entered at N; at least: the
  // counter stops at N. At least / exactly: GF (count = N).
  void count_visits() {
    read_places(1, "name the place whose visits are counted");
    if (at_.size() != 1) {
      const Expr& e = *s_.places.front();
      t_.fail(s_, e.column, e.length, "visits are counted for one place at a time",
              {"write one sentence for each member of the group"});
    }
    const int n = s_.count;
    const Formula enters = entry(at_[0]);
    std::vector<int> bits;
    for (int i = 0; i < width(n); ++i)
      bits.push_back(reserve("m_" + word_[0] + "_visits_" + std::to_string(1 << i),
                             "bit " + std::to_string(i) + " (worth " + std::to_string(1 << i) +
                                 ") of the number of times the robot has entered " + text_[0] +
                                 (s_.form == Form::AtLeastVisits ? " (counted up to " + std::to_string(n) + ")" : "")));
    const Formula full = holds_value(bits, n);
    for (std::size_t i = 0; i < bits.size(); ++i) {
      std::vector<Formula> carry = {enters};
      for (std::size_t l = 0; l < i; ++l) carry.push_back(f_atom(bits[l]));
      if (s_.form == Form::AtLeastVisits) carry.push_back(f_not(full));
      Formula flips = f_xor(f_atom(bits[i]), f_and(carry));
      define(bits[i], flips, f_not(flips));
    }
    if (s_.form != Form::AtLeastVisits) push(Part::SysTrans, f_implies(full, f_not(enters)));
    if (s_.form != Form::AtMostVisits) push(Part::SysLiveness, full);
  }

  Formula condition(Formula& now) {
    Reading r{Mode::Memory};
    now = t_.read(s_, *s_.cond, r);
    return t_.next(s_, *s_.cond, now);
  }

  // Past avoidance (!R U C, weak): R is not done before C has held: G(!X m_c -> X R) for
  // "never R before C" (R the negated requirement).
  void avoid_before() {
    if (s_.req.kind != Requirement::Safety)
      t_.fail(s_, s_.req.column, s_.req.length, "expected 'never <formula>' before 'before'",
              {"never <formula> before <condition>"});
    Formula c;
    Formula c_next = condition(c);
    int m = t_.memory(s_, {c}, c_next, f_false(), "that " + t_.text(s_, *s_.cond));
    Formula req = t_.read(s_, *s_.req.expr, Reading{Mode::Memory});
    push(Part::SysTrans, f_implies(f_not(f_atom(m, true)), t_.next(s_, *s_.req.expr, req)));
  }

  // Wait (A W C: the robot cannot make C happen): G(!X m_c -> X A).
  void wait() {
    read_places(1, "name the place to stay in");
    Formula c;
    Formula c_next = condition(c);
    int m = t_.memory(s_, {c}, c_next, f_false(), "that " + t_.text(s_, *s_.cond));
    push(Part::SysTrans, f_implies(f_not(f_atom(m, true)), X(f_or(at_))));
  }

  // Triggers after "after each time C, R": delayed G(C -> F R), prompt G(C -> X R), bound
  // G(C -> R | X R | ... | X^N R), bound delay G(C <-> X R).
  void react() {
    const Requirement& q = s_.req;
    if (q.kind == Requirement::Stay || q.kind == Requirement::VisitAndStay)
      t_.fail(s_, q.column, q.length, "'stay there' cannot be the reaction of a trigger",
              {"write 'if <condition> then stay there'"});
    Formula c;
    Formula c_next = condition(c);
    const std::string c_text = t_.text(s_, *s_.cond);
    for (const Member& req : t_.members(s_, *q.expr, Reading{Mode::Memory})) {
      Formula r_next = t_.next(s_, *q.expr, req.formula);
      if (s_.form == Form::DelayedReaction) {
        // Table I's *4 memory: pending from C to R; the goal is that none stays pending for ever.
        int m = t_.memory(s_, {c, req.formula}, c_next, r_next,
                          "that " + c_text + " (forgotten once '" + req.text + "' holds)");
        push(Part::SysLiveness, f_not(f_atom(m)));
      } else if (s_.form == Form::PromptReaction || s_.form == Form::BoundDelay) {
        // The run is read from its first move: C in the initial state asks for nothing (and, for
        // the bound delay, forbids nothing).
        int started = memory("m_started", f_true(), f_false(), "that the robot has made its first move");
        if (s_.form == Form::PromptReaction) push(Part::SysTrans, f_implies(f_and(f_atom(started), c), r_next));
        else push(Part::SysTrans, f_implies(f_atom(started), f_iff(c, r_next)));
      } else {
        bound(c, c_next, req, r_next);
      }
    }
  }

  // A counter of the steps the oldest unanswered C has waited: 0 none, v = its age + 1; R resets
  // it, it must not reach N + 1: G(count = N -> X R).
  void bound(const Formula& c, const Formula& c_next, const Member& req, const Formula& r_next) {
    const int n = s_.count;
    const std::string stem = "m_" + atom_words(f_and(c, req.formula), t_.v_) + "_wait_";
    std::vector<int> bits;
    for (int i = 0; i < width(n); ++i)
      bits.push_back(reserve(stem + std::to_string(1 << i),
                             "bit " + std::to_string(i) + " (worth " + std::to_string(1 << i) + ") of the steps since " +
                                 t_.text(s_, *s_.cond) + " without '" + req.text + "' (0: none waiting)"));
    std::vector<Formula> any;
    for (int b : bits) any.push_back(f_atom(b));
    Formula waiting = f_or(any);
    const bool sensed = reads(c, t_.v_, PropKind::Sensor) && !reads(c, t_.v_, PropKind::Region);
    // The stay is on C' whatever R': an answer chosen with a move would be applied on arrival only,
    // after a short pulse, and the executor's new choice without C would forget the call.
    Formula starts = f_and(f_not(waiting), c_next);
    for (std::size_t i = 0; i < bits.size(); ++i) {
      std::vector<Formula> lower;
      for (std::size_t l = 0; l < i; ++l) lower.push_back(f_atom(bits[l]));
      Formula older = f_and(waiting, f_xor(f_atom(bits[i]), f_and(lower)));  // bit i of v + 1
      Formula value = f_and(f_not(r_next), i == 0 ? f_or(older, f_and(f_not(waiting), c_next)) : older);
      define(bits[i], value, f_not(value), i == 0 && sensed ? starts : f_false());
    }
    push(Part::SysTrans, f_implies(holds_value(bits, n), r_next));
  }
};

}  // namespace

void Translator::mission(const Sentence& s) { Pattern(*this, s).run(); }

}  // namespace mnemo::english
