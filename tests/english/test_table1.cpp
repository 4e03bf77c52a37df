// Every row of Table I (memory-grammar.md; the paper's Table I), compiled from an English sentence,
// gives the paper's formulas: compared on meaning over all assignments, part by part.
#include "helpers.hpp"

namespace mnemo::english {
namespace {

using testing::equivalent;
using testing::list_of;
using testing::part_of;
using testing::same_livenesses;
using testing::translate_text;

// Variables of small_vocabulary(), then memories in creation order.
const Formula s = f_atom(0), t = f_atom(1), a = f_atom(2), r = f_atom(5), stay = f_atom(7);
Formula X(const Formula& f) { return f_next(f); }
Formula m(int k) { return f_atom(8 + k); }

using testing::expect_row;

// G(X m <-> (X phi | m)): the basic memory (Definition 1).
Formula remember(const Formula& mem, const Formula& set) { return f_iff(X(mem), f_or(set, mem)); }
Formula remember_until(const Formula& mem, const Formula& set, const Formula& reset) {
  return f_iff(X(mem), f_and(f_or(set, mem), f_not(reset)));
}

TEST(TableI, Type1OnceFromNowOn) {
  // G(m_c -> phi_req) & G(X m_c <-> (X phi_c | m_c)); the safety binds from the first move: X(m -> a).
  expect_row("Once you have sensed s then do a from now on.",
             {f_and(remember(m(0), X(s)), X(f_implies(m(0), a))), {}, 1});
}

TEST(TableI, Type1AfterRepeatedly) {
  expect_row("After you have sensed s then visit r repeatedly.",
             {remember(m(0), X(s)), {f_implies(m(0), r)}, 1});
  expect_row("After you have sensed s then repeatedly visit r.",
             {remember(m(0), X(s)), {f_implies(m(0), r)}, 1});
}

TEST(TableI, Type2AtLeastOnce) {
  for (const char* text : {"Visit r.", "Go to r.", "Visit r at least once.", "Go to r at least once."})
    expect_row(text, {remember(m(0), X(r)), {m(0)}, 1});
  expect_row("Do a at least once.", {remember(m(0), X(a)), {m(0)}, 1});
}

TEST(TableI, Type3While) {
  // D(phi_c -> m_cr) & G(X m_cr <-> ((X phi_r & phi_c) | m_cr))
  expect_row("While you are sensing s then visit r.",
             {remember(m(0), f_and(X(r), s)), {f_implies(s, m(0))}, 1});
  expect_row("While you are sensing s, go to r at least once.",
             {remember(m(0), f_and(X(r), s)), {f_implies(s, m(0))}, 1});
  expect_row("While you are sensing s then do a.",
             {f_and(remember(m(0), f_and(X(a), s)), X(f_implies(s, m(0)))), {}, 1});
}

TEST(TableI, Type4Until) {
  // D(m_12 -> phi_req) & G(X m_12 <-> ((X phi_1 | m_12) & !X phi_2)): reset wins.
  expect_row("After you have sensed s then visit r until you are sensing t.",
             {remember_until(m(0), X(s), X(t)), {f_implies(m(0), r)}, 1});
  expect_row("Once you have sensed s then do a until you are sensing t.",
             {f_and(remember_until(m(0), X(s), X(t)), X(f_implies(m(0), a))), {}, 1});
}

TEST(TableI, Star1OnlyCondition) {
  // type 1 + G(!X m_c -> !X phi_req)
  expect_row("Only once you have sensed s then do a from now on.",
             {f_and({remember(m(0), X(s)), X(f_implies(m(0), a)), f_implies(f_not(X(m(0))), f_not(X(a)))}), {}, 1});
  expect_row("Only after you have sensed s then visit r repeatedly.",
             {f_and(remember(m(0), X(s)), f_implies(f_not(X(m(0))), f_not(X(r)))), {f_implies(m(0), r)}, 1});
}

TEST(TableI, Star2OnlyOnce) {
  // type 2 + G(m_r -> !X phi_r)
  expect_row("Eventually visit r only once.",
             {f_and(remember(m(0), X(r)), f_implies(m(0), f_not(X(r)))), {m(0)}, 1});
}

TEST(TableI, Star3ConditionOnlyOnce) {
  // type 3 + G(m_cr -> !X phi_r)
  expect_row("If you are sensing s then eventually visit r only once.",
             {f_and(remember(m(0), f_and(X(r), s)), f_implies(m(0), f_not(X(r)))), {f_implies(s, m(0))}, 1});
  expect_row("If you are sensing s then do a only once.",
             {f_and({remember(m(0), f_and(X(a), s)), f_implies(m(0), f_not(X(a))), X(f_implies(s, m(0)))}), {}, 1});
}

TEST(TableI, Star4EachTime) {
  // D(m_cr -> phi_req) & G(X m_cr <-> ((X phi_c | m_cr) & !X phi_req))
  expect_row("After each time you have sensed s, go to r.",
             {remember_until(m(0), X(s), X(r)), {f_implies(m(0), r)}, 1});
  expect_row("After each time you have sensed s, go to r at least once.",
             {remember_until(m(0), X(s), X(r)), {f_implies(m(0), r)}, 1});
}

TEST(TableI, Star5FirstTime) {
  // G(X m_c <-> (X phi_c | m_c)), G(X m_cr <-> ((X phi_r & X m_c) | m_cr)), D(m_c -> m_cr)
  expect_row("After the first time you have sensed s, go to r.",
             {f_and(remember(m(0), X(s)), remember(m(1), f_and(X(r), X(m(0))))), {f_implies(m(0), m(1))}, 2});
}

TEST(TableI, PhrasesJoinWithAndOr) {
  // Theta may be phrases joined by and/or; the perfect tense names the remembered event.
  expect_row("Once you have sensed s or you have activated a then do b from now on.",
             {f_and(remember(m(0), X(f_or(s, a))), X(f_implies(m(0), f_atom(3)))), {}, 1});
  expect_row("After you have sensed s and you are in q then visit r repeatedly.",
             {remember(m(0), X(f_and(s, f_atom(6)))), {f_implies(m(0), r)}, 1});
}

TEST(TableI, VisitAllGivesOneRequirementPerMember) {
  Translation tr = translate_text("Group g is r, q.\nVisit all g.", Grammar::Memory, false);
  EXPECT_EQ(tr.memories.size(), 2u);  // one "at least once" per member
  tr = translate_text("Group g is r, q.\nAfter you have sensed s then visit all g until you are sensing t.",
                      Grammar::Memory, false);
  ASSERT_EQ(tr.memories.size(), 1u);  // the memory is the condition's, shared by the goals
  int n = static_cast<int>(tr.vocabulary.propositions().size());
  EXPECT_TRUE(same_livenesses(list_of(tr, Part::SysLiveness), {f_implies(m(0), r), f_implies(m(0), f_atom(6))}, n));
}

TEST(Memories, SentencesNeedingTheSameMemoryShareIt) {
  Translation tr = translate_text("Visit r.\nOnly once you have visited r then do a from now on.\nGo to r.",
                                  Grammar::Memory, false);
  ASSERT_EQ(tr.memories.size(), 1u);
  EXPECT_EQ(tr.memories[0].name, "m_r");
  // defined once: one initial condition, one update
  EXPECT_EQ(list_of(tr, Part::SysInit).size(), 1u);
}

TEST(Memories, NamesArePaperStyleUniqueAndLegal) {
  Vocabulary v = testing::small_vocabulary();
  v.add("m_s", PropKind::Custom);  // a user's proposition already has the natural name
  Translation tr = translate_text("Once you have sensed s then do a from now on.\n"
                                  "After each time you have sensed s, go to r.",
                                  Grammar::Memory, false, v);
  ASSERT_EQ(tr.memories.size(), 2u);
  EXPECT_EQ(tr.memories[0].name, "m_s_2");
  EXPECT_EQ(tr.memories[1].name, "m_s_r");
}

TEST(StayThere, SensorTriggeredMemoriesStayWhenTheyTurnTrue) {
  // The paper: G((!m_order & X order) -> (X r <-> r)).
  Translation tr = translate_text("After each time you have sensed s, go to r.", Grammar::Memory, true);
  int n = static_cast<int>(tr.vocabulary.propositions().size());
  EXPECT_TRUE(equivalent(part_of(tr, Part::SysTrans),
                         f_and(remember_until(m(0), X(s), X(r)), f_implies(f_and(f_not(m(0)), X(s)), stay)), n));
  // type 4: the memory turns true only when not reset at once by the sensor
  tr = translate_text("After you have sensed s then visit r until you are sensing t.", Grammar::Memory, true);
  EXPECT_TRUE(equivalent(part_of(tr, Part::SysTrans),
                         f_and(remember_until(m(0), X(s), X(t)),
                               f_implies(f_and({f_not(m(0)), X(s), f_not(X(t))}), stay)),
                         n));
}

TEST(StayThere, NoStayOnAMemorySetByTheRobotsArrival) {
  for (const char* text : {"Visit r.", "Once you have visited r then do a from now on."}) {
    Translation tr = translate_text(text, Grammar::Memory, true);
    ASSERT_EQ(tr.memories.size(), 1u) << text;
    EXPECT_FALSE(tr.memories[0].stay) << text;
    for (const auto& f : list_of(tr, Part::SysTrans)) EXPECT_FALSE(testing::reads_var(f, 7)) << text;
  }
  // *5: the condition's memory (a sensor) stays, the requirement's (an arrival) does not
  Translation tr = translate_text("After the first time you have sensed s, go to r.", Grammar::Memory, true);
  ASSERT_EQ(tr.memories.size(), 2u);
  EXPECT_TRUE(tr.memories[0].stay);
  EXPECT_FALSE(tr.memories[1].stay);
}

TEST(StayThere, NoStayThereLeavesThemOut) {
  Translation tr = translate_text("After each time you have sensed s, go to r.", Grammar::Memory, false);
  for (const auto& f : list_of(tr, Part::SysTrans)) EXPECT_FALSE(testing::reads_var(f, 7));
}

}  // namespace
}  // namespace mnemo::english
