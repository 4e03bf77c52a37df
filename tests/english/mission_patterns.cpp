#include "mission_patterns.hpp"

namespace mnemo::english::testing {

using namespace oracle;

std::string listed(const std::vector<std::string>& names, const std::string& last_joint) {
  std::string out;
  for (std::size_t k = 0; k < names.size(); ++k)
    out += (k == 0 ? "" : k + 1 == names.size() ? last_joint : ", ") + names[k];
  return out;
}

std::string then_listed(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t k = 0; k < names.size(); ++k) out += (k == 0 ? "" : ", then ") + names[k];
  return out;
}

namespace {

// F(l1 & F(l2 & ... F ln)): the catalogue's sequence
Ltl sequence(const std::vector<int>& l, std::size_t from = 0) {
  if (from + 1 == l.size()) return F(in(l[from]));
  return F(l_and(in(l[from]), sequence(l, from + 1)));
}

// /\_{i<n} (!l_{i+1}) U l_i: no place before the one before it
Ltl no_place_before_its_predecessor(const std::vector<int>& l) {
  std::vector<Ltl> parts;
  for (std::size_t i = 0; i + 1 < l.size(); ++i) parts.push_back(U(l_not(in(l[i + 1])), in(l[i])));
  return l_and(parts);
}

// k entries into l, then (when exact) none again: the catalogue's restricted avoidance, nested
Ltl entries(int l, int k, bool exact) {
  if (k == 0) return exact ? G(l_not(entered(l))) : l_true();
  Ltl rest = entries(l, k - 1, exact);
  Ltl here = k == 1 && !exact ? entered(l) : l_and(entered(l), X(rest));
  return exact ? U(l_not(entered(l)), here) : F(here);
}

Ltl first_move(Ltl f) { return X(std::move(f)); }

}  // namespace

std::vector<MissionPattern> table1_patterns() {
  std::vector<MissionPattern> out;
  // Table I type 2 = the catalogue's Visit for one place: F l.
  out.push_back({"visit (Table I type 2)", 1, 1, false,
                 [](const PatternInstance& p) { return "Visit " + p.names[0] + "."; },
                 [](const PatternInstance& p) { return first_move(F(in(p.places[0]))); }});
  // Table I *4 = the catalogue's Delayed Reaction with a place: G(s -> F l).
  out.push_back({"delayed reaction (Table I *4)", 1, 1, false,
                 [](const PatternInstance& p) { return "After each time you have sensed s, go to " + p.names[0] + "."; },
                 [](const PatternInstance& p) { return first_move(G(l_implies(prop(p.sensor), F(in(p.places[0]))))); }});
  // Table I *2, the paper's G(m_r -> !X phi_r): one STATE in r, not one entry (a robot waiting two
  // steps in r breaks it); so the catalogue's exact restricted avoidance for n = 1 read on states:
  // (!l) U (l & X G !l).
  out.push_back({"visit only once (Table I *2)", 1, 1, false,
                 [](const PatternInstance& p) { return "Eventually visit " + p.names[0] + " only once."; },
                 [](const PatternInstance& p) {
                   Ltl l = in(p.places[0]);
                   return first_move(U(l_not(l), l_and(l, X(G(l_not(l))))));
                 }});
  return out;
}

std::vector<MissionPattern> mission_patterns() {
  std::vector<MissionPattern> out;
  // ---- core movement ----
  out.push_back({"sequenced visit", 2, 4, false,
                 [](const PatternInstance& p) { return "Visit " + then_listed(p.names) + "."; },
                 [](const PatternInstance& p) { return first_move(sequence(p.places)); }});
  out.push_back({"ordered visit", 2, 4, false,
                 [](const PatternInstance& p) { return "Visit " + listed(p.names, " and ") + " in this order."; },
                 [](const PatternInstance& p) {
                   return first_move(l_and(sequence(p.places), no_place_before_its_predecessor(p.places)));
                 }});
  // The catalogue's (!l_i) U (l_i & X(!l_i U l_{i+1})) read on states forbids waiting in l_i; the
  // pattern's intent ("none of them again before the next") is about visits, so the second !l_i is
  // read on entries: once in l_i, no new entry into l_i before l_{i+1}.
  out.push_back({"strict ordered visit", 2, 4, false,
                 [](const PatternInstance& p) { return "Visit " + listed(p.names, " and ") + " in strict order."; },
                 [](const PatternInstance& p) {
                   std::vector<Ltl> parts{sequence(p.places), no_place_before_its_predecessor(p.places)};
                   for (std::size_t i = 0; i + 1 < p.places.size(); ++i) {
                     Ltl li = in(p.places[i]);
                     parts.push_back(U(l_not(li), l_and(li, X(U(l_not(entered(p.places[i])), in(p.places[i + 1]))))));
                   }
                   return first_move(l_and(parts));
                 }});
  // Fair visit: the catalogue's AND_i F l_i & AND_i G(l_i -> X(!l_i W l_{(i+1)%n})) approximates,
  // as for fair patrolling, "visit all the locations in a fair way", whose example counts visits
  // (l1 three times against l2 once is unfair): each place at least once, and the numbers of entries
  // (from the first move) never differing by more than one, checked explicitly beside it.
  out.push_back({"fair visit", 2, 4, false,
                 [](const PatternInstance& p) { return "Visit " + listed(p.names, " and ") + " fairly."; },
                 [](const PatternInstance& p) {
                   std::vector<Ltl> parts;
                   for (int v : p.places) parts.push_back(F(in(v)));
                   return first_move(l_and(parts));
                 },
                 [](const Lasso& l, const PatternInstance& p) { return entry_counts_within_one(l, p.places, 1); }});
  out.push_back({"patrolling", 1, 4, false,
                 [](const PatternInstance& p) { return "Patrol " + listed(p.names, " and ") + "."; },
                 [](const PatternInstance& p) {
                   std::vector<Ltl> parts;
                   for (int v : p.places) parts.push_back(G(F(in(v))));
                   return first_move(l_and(parts));
                 }});
  out.push_back({"sequenced patrolling", 2, 4, false,
                 [](const PatternInstance& p) { return "Patrol " + listed(p.names, " and ") + " in sequence."; },
                 [](const PatternInstance& p) { return first_move(G(sequence(p.places))); }});
  // Ordered and strict ordered patrolling. The catalogue's text indexes l_{(i+1)%n} with i from 1,
  // which names an l_0 that does not exist and makes its ordered and strict formulas coincide for
  // two places; its examples say what is meant, and that is what is written here:
  // ordered (l1 l1 l2 l4 l4 l3 (l1 l2 l3)^w satisfies, l3 before l2 violates): the sequence, no
  // place before its predecessor at first, and l_{i+1} not visited again before l_i, for i < n;
  // strict ("l1 visited twice before l2" violates): also l_i not visited again before l_{i+1},
  // cyclically (l_n not again before l_1: each round visits each place once).
  // "Again" is read on entries (waiting in a place is one visit), the first visit on states.
  auto again_before = [](int place, int other) {
    return G(l_implies(entered(place), X(U(l_not(entered(place)), in(other)))));
  };
  auto ordered_patrol = [again_before](const PatternInstance& p) {
    std::vector<Ltl> parts{G(sequence(p.places)), no_place_before_its_predecessor(p.places)};
    for (std::size_t i = 0; i + 1 < p.places.size(); ++i) parts.push_back(again_before(p.places[i + 1], p.places[i]));
    return parts;
  };
  out.push_back({"ordered patrolling", 2, 4, false,
                 [](const PatternInstance& p) { return "Patrol " + listed(p.names, " and ") + " in this order."; },
                 [ordered_patrol](const PatternInstance& p) { return first_move(l_and(ordered_patrol(p))); }});
  out.push_back({"strict ordered patrolling", 2, 4, false,
                 [](const PatternInstance& p) { return "Patrol " + listed(p.names, " and ") + " in strict order."; },
                 [ordered_patrol, again_before](const PatternInstance& p) {
                   const std::size_t n = p.places.size();
                   auto parts = ordered_patrol(p);
                   for (std::size_t i = 0; i < n; ++i) parts.push_back(again_before(p.places[i], p.places[(i + 1) % n]));
                   return first_move(l_and(parts));
                 }});
  // Fair patrolling: the catalogue's G(l_i -> X(!l_i W l_{i+1})) is, in its own words, "a necessary
  // approximation since LTL does not allow counting"; the issue asks the property itself, "the
  // numbers of visits never differ by more than one". G F l_i is the template; the counts (of
  // entries, from the first move) are checked explicitly beside it (counts_within_one).
  out.push_back({"fair patrolling", 2, 4, false,
                 [](const PatternInstance& p) { return "Patrol " + listed(p.names, " and ") + " fairly."; },
                 [](const PatternInstance& p) {
                   std::vector<Ltl> parts;
                   for (int v : p.places) parts.push_back(G(F(in(v))));
                   return first_move(l_and(parts));
                 },
                 [](const Lasso& l, const PatternInstance& p) { return entry_counts_within_one(l, p.places, 1); }});
  // ---- avoidance ----
  // Restricted avoidance counts visits, so entries (the catalogue's "enter l1 exactly 3 times").
  out.push_back({"upper restricted avoidance", 1, 1, true,
                 [](const PatternInstance& p) { return "Visit " + p.names[0] + " at most " + std::to_string(p.n) + " times."; },
                 [](const PatternInstance& p) { return first_move(l_not(entries(p.places[0], p.n + 1, false))); }});
  out.push_back({"lower restricted avoidance", 1, 1, true,
                 [](const PatternInstance& p) { return "Visit " + p.names[0] + " at least " + std::to_string(p.n) + " times."; },
                 [](const PatternInstance& p) { return first_move(entries(p.places[0], p.n, false)); }});
  out.push_back({"exact restricted avoidance", 1, 1, true,
                 [](const PatternInstance& p) { return "Visit " + p.names[0] + " exactly " + std::to_string(p.n) + " times."; },
                 [](const PatternInstance& p) { return first_move(entries(p.places[0], p.n, true)); }});
  // Future avoidance: the catalogue's G(c -> G !l) with c the visit of A.
  out.push_back({"future avoidance", 2, 2, false,
                 [](const PatternInstance& p) { return "Once you have visited " + p.names[0] + ", never go to " + p.names[1] + "."; },
                 [](const PatternInstance& p) { return first_move(G(l_implies(in(p.places[0]), G(l_not(in(p.places[1])))))); }});
  // Past avoidance: the catalogue's (!l) U p is strong, it also asks p to happen; the sentence only
  // forbids A before B and asks no visit of B (that would be "Visit B."), so the weak until.
  out.push_back({"past avoidance", 2, 2, false,
                 [](const PatternInstance& p) { return "Never go to " + p.names[0] + " before you have visited " + p.names[1] + "."; },
                 [](const PatternInstance& p) { return first_move(W(l_not(in(p.places[0])), in(p.places[1]))); }});
  // ---- triggers ----
  // Wait: the catalogue's l U p; the robot cannot make the sensor come, so the weak until.
  out.push_back({"wait", 1, 1, false,
                 [](const PatternInstance& p) { return "Stay in " + p.names[0] + " until you have sensed s."; },
                 [](const PatternInstance& p) { return first_move(W(in(p.places[0]), prop(p.sensor))); }});
  out.push_back({"instantaneous reaction", 0, 0, false,
                 [](const PatternInstance&) { return std::string("Whenever you are sensing s, do a."); },
                 [](const PatternInstance& p) { return first_move(G(l_implies(prop(p.sensor), prop(p.action)))); }});
  // Bound reaction within N steps: G(s -> (a | X a | ... | X^N a)).
  out.push_back({"bounded reaction", 0, 0, true,
                 [](const PatternInstance& p) { return "After each time you have sensed s, do a within " + std::to_string(p.n) + " steps."; },
                 [](const PatternInstance& p) {
                   Ltl within = prop(p.action);
                   for (int k = 0; k < p.n; ++k) within = l_or(prop(p.action), X(within));
                   return first_move(G(l_implies(prop(p.sensor), within)));
                 }});
  out.push_back({"delayed reaction", 0, 0, false,
                 [](const PatternInstance&) { return std::string("After each time you have sensed s, do a eventually."); },
                 [](const PatternInstance& p) { return first_move(G(l_implies(prop(p.sensor), F(prop(p.action))))); }});
  out.push_back({"prompt reaction", 0, 0, false,
                 [](const PatternInstance&) { return std::string("After each time you have sensed s, do a next."); },
                 [](const PatternInstance& p) { return first_move(G(l_implies(prop(p.sensor), X(prop(p.action))))); }});
  // Bound delay: the catalogue's G(p1 <-> X p2), the reaction an action or a place.
  auto iff = [](Ltl a, Ltl b) { return l_and(l_implies(a, b), l_implies(b, a)); };
  out.push_back({"bound delay", 0, 0, false,
                 [](const PatternInstance&) { return std::string("After each time you have sensed s, do a next, and only then."); },
                 [iff](const PatternInstance& p) { return first_move(G(iff(prop(p.sensor), X(prop(p.action))))); }});
  out.push_back({"bound delay (a place)", 1, 1, false,
                 [](const PatternInstance& p) {
                   return "After each time you are sensing s, go to " + p.names[0] + " next and only then.";
                 },
                 [iff](const PatternInstance& p) { return first_move(G(iff(prop(p.sensor), X(in(p.places[0]))))); }});
  return out;
}

}  // namespace mnemo::english::testing
