// Each mission pattern (Menghi et al., TSE 2019; docs/grammar.md "Mission patterns") compiles to the
// formulas the grammar reference documents: compared on meaning over all assignments, part by part,
// as test_table1.cpp does for Table I (helpers.hpp's expect_row). The patterns' memories get their documented names, what they
// remember, and a stay-there exactly when a sensor sets them.
#include <cctype>

#include "helpers.hpp"

namespace mnemo::english {
namespace {

using testing::equivalent;
using testing::list_of;
using testing::part_of;
using testing::same_livenesses;

// small_vocabulary() and a third region w: s t a b c r q stay w, then the memories.
Vocabulary vocabulary() {
  Vocabulary v = testing::small_vocabulary();
  v.add("w", PropKind::Region);
  return v;
}
const Formula s = f_atom(0), t = f_atom(1), a = f_atom(2), b = f_atom(3), r = f_atom(5), q = f_atom(6),
              stay = f_atom(7), w = f_atom(8);
Formula X(const Formula& f) { return f_next(f); }
Formula m(int k, bool primed = false) { return f_atom(9 + k, primed); }
Formula enters(const Formula& f) { return f_and(f_not(f), X(f)); }
// G(X m <-> ((set | m) & !reset)): every memory's update (memory.hpp).
Formula update(const Formula& mem, const Formula& set, const Formula& reset = f_false()) {
  return f_iff(X(mem), f_and(f_or(set, mem), f_not(reset)));
}

Translation translate(const std::string& text, bool stay_there = false) {
  return testing::translate_text(text, Grammar::Memory, stay_there, vocabulary());
}

using Expected = testing::ExpectedParts;

void expect_pattern(const std::string& sentence, const Expected& e, bool stay_there = false) {
  testing::expect_row(sentence, e, stay_there, vocabulary());
}

// p_1 = visited r, p_2 = r then q, p_3 = r then q then w.
Formula sequence_memories() {
  return f_and({update(m(0), X(r)), update(m(1), f_and(X(q), m(0, true))), update(m(2), f_and(X(w), m(1, true)))});
}

TEST(MissionPatterns, SequencedVisit) {
  // F(r & F(q & F w)): one memory per prefix, the goal GF p_3.
  for (const char* text : {"Visit r, then q, then w.", "Go to r, then go to q, then visit w.", "Visit r and then q and then w."})
    expect_pattern(text, {sequence_memories(), {m(2)}, 3});
}

TEST(MissionPatterns, OrderedVisit) {
  // + (!q U r) & (!w U q): G(!X p_1 -> !X q), G(!X p_2 -> !X w)
  expect_pattern("Visit r, q and w in this order.",
                 {f_and({sequence_memories(), f_implies(f_not(m(0, true)), f_not(X(q))),
                         f_implies(f_not(m(1, true)), f_not(X(w)))}),
                  {m(2)},
                  3});
}

TEST(MissionPatterns, StrictOrderedVisit) {
  // + r is not entered again before q, q not before w: G(p_i & !A_i & X A_i -> X p_{i+1})
  expect_pattern("Visit r, q, and w in strict order.",
                 {f_and({sequence_memories(), f_implies(f_not(m(0, true)), f_not(X(q))),
                         f_implies(f_not(m(1, true)), f_not(X(w))), f_implies(f_and(m(0), enters(r)), m(1, true)),
                         f_implies(f_and(m(1), enters(q)), m(2, true))}),
                  {m(2)},
                  3});
}

TEST(MissionPatterns, Patrolling) {
  expect_pattern("Patrol r, q and w.", {f_true(), {r, q, w}, 0});
}

// Sequenced patrolling of r, q, w: q_1, q_2 restart after a round ends (w reached with q_2).
Formula round_memories() {
  Formula ends = f_and(w, m(1));
  Formula set1 = X(r), set2 = f_and(X(q), m(0, true));
  return f_and(update(m(0), set1, f_and(ends, f_not(set1))), update(m(1), set2, f_and(ends, f_not(set2))));
}

TEST(MissionPatterns, SequencedPatrolling) {
  // G F(r & F(q & F w))
  expect_pattern("Patrol r, q and w in sequence.", {round_memories(), {f_and(w, m(1))}, 2});
}

// Patrols of r and q: the round (m0), then for ordered "r visited since the last entry into q"
// (m1) with "r visited at least once" (m2, the first visit read on states); for strict also "r
// entered, q not reached since" (m3) and "q entered, r not reached since" (m4). Two places, to keep
// the assignments few.
const Formula round_ends = f_and(q, m(0));
Formula rounds() { return update(m(0), X(r), f_and(round_ends, f_not(X(r)))); }
Formula ordered() {
  return f_and({update(m(1), X(r), enters(q)), f_implies(enters(q), f_or(m(1), X(r))), update(m(2), X(r)),
                f_implies(f_not(m(2, true)), f_not(X(q)))});
}

TEST(MissionPatterns, OrderedPatrolling) {
  expect_pattern("Patrol r and q in this order.", {f_and(rounds(), ordered()), {round_ends}, 3});
  // three places: two round memories, two "since", two "at least once"
  EXPECT_EQ(translate("Patrol r, q and w in this order.").memories.size(), 6u);
}

TEST(MissionPatterns, StrictOrderedPatrolling) {
  // and, cyclically, A_i not entered again before A_{i+1}: z_i set on entering A_i, reset on
  // reaching A_{i+1}
  Formula strict = f_and({update(m(3), enters(r), f_and(X(q), f_not(enters(r)))), f_implies(f_and(m(3), enters(r)), X(q)),
                          update(m(4), enters(q), f_and(X(r), f_not(enters(q)))), f_implies(f_and(m(4), enters(q)), X(r))});
  expect_pattern("Patrol r and q in strict order.", {f_and({rounds(), ordered(), strict}), {round_ends}, 5});
  EXPECT_EQ(translate("Patrol r, q and w in strict order.").memories.size(), 9u);
}

TEST(MissionPatterns, FairPatrolling) {
  // r_i: entered A_i in this round; the round ends when every place has been entered.
  Formula ends = f_and(f_or(m(0), enters(r)), f_or(m(1), enters(q)));
  Formula next0 = f_or(f_and(ends, f_and(m(0), enters(r))), f_and(f_not(ends), f_or(m(0), enters(r))));
  Formula next1 = f_or(f_and(ends, f_and(m(1), enters(q))), f_and(f_not(ends), f_or(m(1), enters(q))));
  expect_pattern("Patrol r and q fairly.",
                 {f_and({f_iff(X(m(0)), next0), f_iff(X(m(1)), next1), f_implies(f_and(m(0), enters(r)), ends),
                         f_implies(f_and(m(1), enters(q)), ends)}),
                  {r, q},
                  2});
}

TEST(MissionPatterns, FairVisit) {
  // fair patrolling's rounds (m0, m1), and each place visited at least once: Table I's type 2
  // memories m_r (m2), m_q (m3), whose goals replace the patrol's GF r, GF q
  Formula ends = f_and(f_or(m(0), enters(r)), f_or(m(1), enters(q)));
  Formula next0 = f_or(f_and(ends, f_and(m(0), enters(r))), f_and(f_not(ends), f_or(m(0), enters(r))));
  Formula next1 = f_or(f_and(ends, f_and(m(1), enters(q))), f_and(f_not(ends), f_or(m(1), enters(q))));
  Formula rounds = f_and({f_iff(X(m(0)), next0), f_iff(X(m(1)), next1), f_implies(f_and(m(0), enters(r)), ends),
                          f_implies(f_and(m(1), enters(q)), ends)});
  for (const char* text : {"Visit r and q fairly.", "Go to r and q fairly."})
    expect_pattern(text, {f_and({rounds, update(m(2), X(r)), update(m(3), X(q))}), {m(2), m(3)}, 4});
  // the visited memory is the one "visit r" makes, shared
  Translation tr = translate("Visit r.\nVisit r, q and w fairly.");
  ASSERT_EQ(tr.memories.size(), 6u);
  EXPECT_EQ(tr.memories[0].name, "m_r");
  EXPECT_EQ(tr.memories[4].name, "m_q");
  EXPECT_EQ(tr.memories[5].name, "m_w");
}

TEST(MissionPatterns, BoundDelay) {
  // G(s <-> X a) from the first move: G(m_started -> (s <-> X a)), the prompt reaction's m_started
  for (const char* text : {"After each time you have sensed s, do a next, and only then.",
                           "After each time you are sensing s, do a next and only then."})
    expect_pattern(text, {f_and(update(m(0), f_true()), f_implies(m(0), f_iff(s, X(a)))), {}, 1});
  expect_pattern("After each time you have sensed s, go to r next, and only then.",
                 {f_and(update(m(0), f_true()), f_implies(m(0), f_iff(s, X(r)))), {}, 1});
  Translation tr = translate("After each time you have sensed s, do a next.\n"
                             "After each time you have sensed t, do b next, and only then.");
  ASSERT_EQ(tr.memories.size(), 1u);
  EXPECT_EQ(tr.memories[0].name, "m_started");
}

// A two-bit counter of entries into r (bit 0 = m(0)), counting while `counting`.
Formula counter(const Formula& counting) {
  Formula c0 = f_and(enters(r), counting), c1 = f_and({enters(r), m(0), counting});
  return f_and(f_iff(X(m(0)), f_xor(m(0), c0)), f_iff(X(m(1)), f_xor(m(1), c1)));
}
Formula count_is(int k) { return f_and((k & 1) ? m(0) : f_not(m(0)), (k & 2) ? m(1) : f_not(m(1))); }

TEST(MissionPatterns, CountedVisits) {
  // at most 2: no entry at 2; exactly 2: and GF(count = 2); at least 2: the counter stops at 2
  expect_pattern("Visit r at most 2 times.", {f_and(counter(f_true()), f_implies(count_is(2), f_not(enters(r)))), {}, 2});
  expect_pattern("Visit r exactly 2 times.",
                 {f_and(counter(f_true()), f_implies(count_is(2), f_not(enters(r)))), {count_is(2)}, 2});
  expect_pattern("Visit r at least 2 times.", {counter(f_not(count_is(2))), {count_is(2)}, 2});
  // bits enough for N: one for 1, three for 4 to 7
  EXPECT_EQ(translate("Go to r at most 1 time.").memories.size(), 1u);
  EXPECT_EQ(translate("Visit r at least 4 times.").memories.size(), 3u);
  EXPECT_EQ(translate("Visit r exactly 7 times.").memories.size(), 3u);
}

TEST(MissionPatterns, FutureAndPastAvoidance) {
  // future: Table I type 1, G(X m_r -> !X q); past: !q W r, G(!X m_r -> !X q)
  expect_pattern("Once you have visited r, never go to q.", {f_and(update(m(0), X(r)), f_implies(m(0, true), f_not(X(q)))), {}, 1});
  expect_pattern("Never go to q before you have visited r.",
                 {f_and(update(m(0), X(r)), f_implies(f_not(m(0, true)), f_not(X(q)))), {}, 1});
  expect_pattern("Never visit q before you have sensed s.",
                 {f_and(update(m(0), X(s)), f_implies(f_not(m(0, true)), f_not(X(q)))), {}, 1});
}

TEST(MissionPatterns, Wait) {
  // r W s: G(!X m_s -> X r)
  expect_pattern("Stay in r until you have sensed s.", {f_and(update(m(0), X(s)), f_implies(f_not(m(0, true)), X(r))), {}, 1});
  expect_pattern("Stay in r until you are sensing s.", {f_and(update(m(0), X(s)), f_implies(f_not(m(0, true)), X(r))), {}, 1});
}

TEST(MissionPatterns, InstantaneousDelayedAndPromptReactions) {
  // instantaneous: G(s -> a) read as "if you are sensing s then do a"
  expect_pattern("Whenever you are sensing s, do a.", {f_implies(X(s), X(a)), {}, 0});
  expect_pattern("Whenever you are sensing s then do a.", {f_implies(X(s), X(a)), {}, 0});
  // delayed G(s -> F a): Table I's *4 memory, pending until a; goal: not pending, again and again
  expect_pattern("After each time you have sensed s, do a eventually.", {update(m(0), X(s), X(a)), {f_not(m(0))}, 1});
  // prompt G(s -> X a), read from the first move on: m_started
  expect_pattern("After each time you have sensed s, do a next.",
                 {f_and(update(m(0), f_true()), f_implies(f_and(m(0), s), X(a))), {}, 1});
}

TEST(MissionPatterns, BoundReaction) {
  // G(s -> a | X a | X X a): v = 0 none waiting, v = age + 1; a resets; v = 2 asks a next.
  Formula waiting = f_or(m(0), m(1));
  Formula v_next = f_and(f_not(X(a)), f_or(waiting, X(s)));  // some age, unless a
  // the next value: 0 if a'; v + 1 if waiting; 1 if s' starts one; else 0
  Formula bit0 = f_and(f_not(X(a)), f_or(f_and(waiting, f_not(m(0))), f_and(f_not(waiting), X(s))));
  Formula bit1 = f_and({f_not(X(a)), waiting, f_xor(m(1), m(0))});
  (void)v_next;
  expect_pattern("After each time you have sensed s, do a within 2 steps.",
                 {f_and({f_iff(X(m(0)), bit0), f_iff(X(m(1)), bit1), f_implies(f_and(f_not(m(0)), m(1)), X(a))}), {}, 2});
  EXPECT_EQ(translate("After each time you have sensed s, do a within 1 step.").memories.size(), 1u);
  EXPECT_EQ(translate("After each time you have sensed s, do a in 7 steps.").memories.size(), 3u);
}

TEST(MissionMemories, NamesSayWhatTheyRemember) {
  Translation tr = translate("Visit r, then q.\nPatrol r and w in sequence.\nVisit q at most 3 times.\n"
                             "After each time you have sensed s, do a within 3 steps.");
  std::vector<std::string> names, remembers;
  for (const auto& mem : tr.memories) {
    names.push_back(mem.name);
    remembers.push_back(mem.remembers);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"m_seq_r_q_1", "m_seq_r_q_2", "m_patrol_r_w_1", "m_q_visits_1",
                                             "m_q_visits_2", "m_s_a_wait_1", "m_s_a_wait_2"}));
  EXPECT_EQ(remembers[1], "that the robot has visited r, then q");
  EXPECT_EQ(remembers[3], "bit 0 (worth 1) of the number of times the robot has entered q");
  // legal in every output format: letters, digits and underscores
  for (const auto& n : names)
    for (char c : n) EXPECT_TRUE(std::isalnum(static_cast<unsigned char>(c)) || c == '_') << n;
}

TEST(MissionMemories, GroupsAndLocativeWordsMakeLegalNames) {
  Translation tr = translate("Group spots is r, q, w.\nVisit spots in this order.\nPatrol all spots fairly.");
  ASSERT_EQ(tr.memories.size(), 6u);
  EXPECT_EQ(tr.memories[2].name, "m_seq_r_q_w_3");
  EXPECT_EQ(tr.memories[5].name, "m_fair_w");
}

TEST(MissionMemories, SensorSetMemoriesStayThere) {
  // wait and delayed reaction: the Table I stay (!m & X s -> stay_there)
  Translation tr = translate("Stay in r until you have sensed s.", true);
  int n = static_cast<int>(tr.vocabulary.propositions().size());
  ASSERT_EQ(tr.memories.size(), 1u);
  EXPECT_TRUE(tr.memories[0].stay);
  EXPECT_TRUE(equivalent(part_of(tr, Part::SysTrans),
                         f_and({update(m(0), X(s)), f_implies(f_and(f_not(m(0)), X(s)), stay),
                                f_implies(f_not(m(0, true)), X(r))}),
                         n));
  // bound reaction: only the start of a wait is a sensor's step, on the lowest bit; motionless also
  // when the answer comes at once (an action chosen with a move is applied on arrival only)
  tr = translate("After each time you have sensed s, do a within 2 steps.", true);
  ASSERT_EQ(tr.memories.size(), 2u);
  EXPECT_TRUE(tr.memories[0].stay);
  EXPECT_FALSE(tr.memories[1].stay);
  Formula stays = f_true();
  for (const auto& f : list_of(tr, Part::SysTrans))
    if (testing::reads_var(f, 7)) stays = f_and(stays, f);
  EXPECT_TRUE(equivalent(stays, f_implies(f_and({f_not(m(0)), f_not(m(1)), X(s)}), stay), n));
  // memories the robot's own moves set get none
  for (const char* text : {"Visit r, q and w in strict order.", "Patrol r and q in strict order.", "Patrol r and q fairly.",
                           "Visit r and q fairly.", "After each time you have sensed s, do a next, and only then.",
                           "Visit r at least 3 times.", "Never go to q before you have visited r."}) {
    tr = translate(text, true);
    for (const auto& mem : tr.memories) EXPECT_FALSE(mem.stay) << text << ": " << mem.name;
    for (const auto& f : list_of(tr, Part::SysTrans)) EXPECT_FALSE(testing::reads_var(f, 7)) << text;
  }
}

}  // namespace
}  // namespace mnemo::english
