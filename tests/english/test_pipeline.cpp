// The whole compiler on files: the restaurant in both grammars, the LTLMoP corpus, and each error a
// user will make (located, with what was expected).
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <tuple>

#include "english/compile.hpp"
#include "english/explain.hpp"
#include "task_files.hpp"

namespace mnemo::english {
namespace {

using testing::restaurant_dir;
using testing::TaskDir;
using testing::error_of;
using testing::has_note;

std::vector<std::string> memory_names(const CompiledTask& t) {
  std::vector<std::string> out;
  for (const auto& m : t.memories) out.push_back(m.name);
  return out;
}

TEST(Restaurant, CompilesWithThePapersMemories) {
  CompiledTask t = compile_task(restaurant_dir() + "/restaurant.spec");
  EXPECT_EQ(t.grammar, Grammar::Memory);
  // The paper's m_check_in, m_truck, m_dock, m_customer_order, m_order_kitchen (named after the full
  // region names), and the requirement memory of type *5 (Table I gives it; Listing 2's list omits it).
  EXPECT_EQ(memory_names(t), (std::vector<std::string>{"m_check_in_desk", "m_truck", "m_truck_loading_dock",
                                                       "m_loading_dock", "m_customer_order", "m_order_kitchen"}));
  // Columns: sensors, then actions, customs and memory propositions, then the region bits.
  std::vector<std::string> names = t.spec.names();
  std::vector<std::string> want = {"truck", "customer", "order", "wear_tux", "m_check_in_desk", "m_truck",
                                   "m_truck_loading_dock", "m_loading_dock", "m_customer_order", "m_order_kitchen",
                                   "bit0", "bit1", "bit2"};
  EXPECT_EQ(names, want);
  // Sensor-triggered memories stay there; those set by arrivals do not.
  for (const auto& m : t.memories)
    EXPECT_EQ(m.stay, m.name == "m_truck" || m.name == "m_customer_order" || m.name == "m_order_kitchen") << m.name;
  // Every requirement of a sentence points back at it.
  for (const auto& s : t.sentences)
    for (const auto& r : s.requirements) {
      const mnemo::Requirement& req = t.spec[r.part][r.index];
      EXPECT_EQ(req.origin, s.index);
      EXPECT_EQ(req.where.line, s.where.line);
    }
}

TEST(Restaurant, ExplainNamesEveryMemoryInEnglish) {
  CompiledTask t = compile_task(restaurant_dir() + "/restaurant.spec");
  std::string text = explain(t);
  EXPECT_NE(text.find("m_order_kitchen: remembers that you have sensed order (forgotten on reaching kitchen)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("system liveness: GF (m_order_kitchen -> kitchen)"), std::string::npos);
  int line = 0;
  for (const auto& s : t.sentences)
    if (s.text == "After each time you have sensed order, go to kitchen") line = s.where.line;
  ASSERT_GT(line, 0);
  EXPECT_NE(text.find("restaurant.spec:" + std::to_string(line) + ":1: After each time you have sensed order, go to kitchen"),
            std::string::npos);
}

TEST(Restaurant, ExplicitListing3Compiles) {
  CompiledTask t = compile_task(restaurant_dir() + "/restaurant_explicit.spec");
  EXPECT_EQ(t.grammar, Grammar::Structured);
  EXPECT_TRUE(t.memories.empty());
}

// Words separated by blanks, as the paper counts them.
int words_of(const std::vector<std::string>& sentences) {
  int n = 0;
  for (const auto& s : sentences) {
    std::istringstream in(s);
    for (std::string w; in >> w;) ++n;
  }
  return n;
}

// The sentences of a compiled task, as written (without the full stop), in order.
std::vector<std::string> texts_of(const CompiledTask& t) {
  std::vector<std::string> out;
  for (const auto& s : t.sentences) out.push_back(s.text);
  return out;
}

// The paper (Sec. IV) says "139 words vs. 56" for Listing 3 against Listing 2. Those figures are
// the listings' words as printed: the listings are the robot's task and nothing else, with no
// initial condition and no assumption on the environment. Our files add two sentences no listing
// has, the start of Example 1 ("Robot starts in entrance", Fig. 4) and the assumption that no order
// is sensed in the kitchen (restaurant.spec argues it). So the count leaves out initial conditions
// and sentences all of whose requirements are the environment's: this test checks, from the
// listings' own text, that those are exactly the two added sentences and that what remains is the
// listing, so the rule is the paper's and not fitted to the figure.
TEST(Restaurant, WordCountsAreThePapers) {
  const std::vector<std::string> listing2 = {
      "Go to check_in_desk",
      "After the first time you have sensed truck, go to loading_dock",
      "Only once you have visited loading_dock then do wear_tux from now on",
      "Group dining_rooms is room1, room2, room3",
      "After you have sensed customer then visit all dining_rooms until you are sensing order",
      "After each time you have sensed order, go to kitchen"};
  // Listing 3 as printed, but for its line 10, which says memo_dock where the customer's memory is
  // meant (the dock's memory sends the robot to the dock); the file writes memo_customer, one word
  // for one.
  const std::vector<std::string> listing3 = {
      "Do memo_check_in if and only if you are in check_in_desk or you were activating memo_check_in",
      "Repeatedly visit memo_check_in",
      "Do memo_truck if and only if you are sensing truck or you were activating memo_truck",
      "Do memo_dock if and only if you are in loading_dock or you were activating memo_dock",
      "If you are activating memo_truck then visit memo_dock",
      "If you are activating memo_dock then do wear_tux",
      "If you are not activating memo_dock then do not wear_tux",
      "Do memo_customer if and only if (you are sensing customer or you were activating memo_customer) and you are "
      "not sensing order",
      "Group dining_rooms is room1, room2, room3",
      "If you are activating memo_customer then visit all dining_rooms",
      "Do memo_order if and only if (you are sensing order or you were activating memo_order) and you are not in "
      "kitchen",
      "If you are activating memo_order then visit kitchen"};
  ASSERT_EQ(words_of(listing2), 56);
  ASSERT_EQ(words_of(listing3), 139);

  const std::string assumption = "If you were in kitchen then do not order";
  for (const auto& [file, listing, start] :
       std::vector<std::tuple<std::string, std::vector<std::string>, std::string>>{
           {"restaurant.spec", listing2, "Robot starts in entrance"},
           {"restaurant_explicit.spec", listing3, "Robot starts in entrance with false"}}) {
    SCOPED_TRACE(file);
    CompiledTask t = compile_task(restaurant_dir() + "/" + file);
    // The file is the listing with the start before it and the assumption after it ...
    std::vector<std::string> expected = listing;
    expected.insert(expected.begin(), start);
    expected.push_back(assumption);
    ASSERT_EQ(texts_of(t), expected);
    // ... which are an initial condition and a sentence of the environment's alone ...
    EXPECT_EQ(t.sentences.front().form, Form::RobotStarts);
    ASSERT_EQ(t.sentences.back().requirements.size(), 1u);
    EXPECT_EQ(t.sentences.back().requirements[0].part, Part::EnvTrans);
    // ... and the count is the listing's.
    EXPECT_EQ(count_task_words(t), words_of(listing));
  }
}

TEST(Restaurant, NoStayThereLeavesTheStaysOut) {
  CompiledTask with = compile_task(restaurant_dir() + "/restaurant.spec");
  CompiledTask without = compile_task(restaurant_dir() + "/restaurant.spec", {std::nullopt, false});
  EXPECT_EQ(with.spec[Part::SysTrans].size(), without.spec[Part::SysTrans].size() + 3);
}

TEST(Grammar, CommandLineOverridesTheFile) {
  TaskDir d;
  std::string spec = d.write("g.spec", {"Visit kitchen."}, "structured");
  EXPECT_TRUE(compile_task(spec).memories.empty());  // LTLMoP: visit = infinitely often
  EXPECT_EQ(compile_task(spec, {Grammar::Memory, true}).memories.size(), 1u);  // at least once
  std::string none = d.write("n.spec", {"Visit kitchen."}, "");
  EXPECT_EQ(compile_task(none).grammar, Grammar::Structured);  // LTLMoP's default
}

// ---- corpus ----

std::string corpus(const std::string& rel) { return std::string(MNEMO_SHARED_DIR) + "/corpus/ltlmop/" + rel; }

TEST(Corpus, EverySpecCompilesOrSaysWhyNot) {
  if (!std::filesystem::exists(corpus(""))) GTEST_SKIP() << "no LTLMoP corpus at " << corpus("");
  for (const char* rel : {"DeliverMeals/meals.spec", "firefighting/firefighting.spec", "lineFollower/linefollower.spec",
                          "robotWaiter/robotWaiter.spec", "unsynth/unsynth_simple.spec", "grocery/grocery.spec"}) {
    SCOPED_TRACE(rel);
    CompiledTask t = compile_task(corpus(rel));
    EXPECT_FALSE(t.sentences.empty());
    EXPECT_EQ(t.grammar, Grammar::Structured);
  }
  // hideandseek hides "between Tree and Wall", two obstacles of its map (issue #31); older copies of
  // the corpus lack it.
  if (std::filesystem::exists(corpus("hideandseek/hideandseek.spec"))) {
    CompiledTask t = compile_task(corpus("hideandseek/hideandseek.spec"));
    EXPECT_GE(t.decomposition.find("between$Tree$and$Wall$"), 0);
  }
  // CleanRooms names its map iRobotCreate.regions, which older copies of the corpus lack: with it
  // the task compiles; without it the error names the file at the line that names it.
  if (std::filesystem::exists(corpus("CleanRooms/iRobotCreate.regions"))) {
    CompiledTask t = compile_task(corpus("CleanRooms/iRobotCreatewithpickup.spec"));
    EXPECT_EQ(t.sentences.size(), 15u);
    return;
  }
  try {
    compile_task(corpus("CleanRooms/iRobotCreatewithpickup.spec"));
    ADD_FAILURE() << "CleanRooms compiled";
  } catch (const InputError& e) {
    EXPECT_NE(e.diagnostic().message.find("iRobotCreate.regions"), std::string::npos);
    EXPECT_EQ(e.diagnostic().where.line, 31);
  }
}

TEST(Corpus, FreeSpaceBecomesThePiecesOfOthersAsLtlmopDecomposes) {
  if (!std::filesystem::exists(corpus(""))) GTEST_SKIP() << "no LTLMoP corpus at " << corpus("");
  // meals.regions: kitchen, r1, r2 in open space (LTLMoP's RegionMapping: others = p5, ..., p16,
  // convex pieces; ours are not made convex): the named regions keep their codes 0 .. 2.
  CompiledTask meals = compile_task(corpus("DeliverMeals/meals.spec"));
  ASSERT_GE(meals.regions.size(), 4u);
  EXPECT_EQ(std::vector<std::string>(meals.regions.begin(), meals.regions.begin() + 3),
            (std::vector<std::string>{"kitchen", "r2", "r1"}));
  int others = meals.decomposition.find("others");
  ASSERT_GE(others, 0);
  EXPECT_EQ(meals.decomposition.names[static_cast<std::size_t>(others)].pieces.size(), meals.regions.size() - 3);
  // floorplan.regions is covered by its rooms and walls (RegionMapping: others = nothing)
  EXPECT_EQ(compile_task(corpus("firefighting/firefighting.spec")).regions.size(), 6u);
  // the restaurant says decompose: False
  EXPECT_EQ(compile_task(restaurant_dir() + "/restaurant.spec").regions.size(), 7u);
}

// ---- errors a user will make ----

TEST(Errors, UnknownRegionSaysWhichWhereAndTheClosestName) {
  TaskDir d;
  Diagnostic e = error_of(d.write("e.spec", {"Go to check_in_desk.", "Visit kichen."}));
  EXPECT_EQ(e.where.line, TaskDir::spec_line() + 1);
  EXPECT_EQ(e.where.column, 7);
  EXPECT_EQ(e.where.length, 6);
  EXPECT_EQ(e.where.text, "Visit kichen.");
  EXPECT_NE(e.message.find("'kichen'"), std::string::npos);
  EXPECT_TRUE(has_note(e, "did you mean 'kitchen'?"));
  // and a proposition in a condition, several sentences on one line
  e = error_of(d.write("e2.spec", {"Go to kitchen. If you are sensing trcuk then do wear_tux."}));
  EXPECT_EQ(e.where.column, 35);
  EXPECT_TRUE(has_note(e, "did you mean 'truck'?"));
}

TEST(Errors, DisabledPropositionIsNamedAsSuch) {
  TaskDir d;
  Diagnostic e = error_of(d.write("e.spec", {"Always smile."}));
  EXPECT_NE(e.message.find("disabled"), std::string::npos);
}

TEST(Errors, SentenceOutsideTheGrammarSaysWhichFormsComeClosest) {
  TaskDir d;
  Diagnostic e = error_of(d.write("e.spec", {"Please fetch the coffee."}));
  EXPECT_EQ(e.where.line, TaskDir::spec_line());
  EXPECT_EQ(e.where.column, 1);
  EXPECT_TRUE(has_note(e, "a sentence can be: if <condition> then <requirement>"));
  e = error_of(d.write("e2.spec", {"Visti kitchen."}));
  EXPECT_TRUE(has_note(e, "closest form: visit <region>"));
  e = error_of(d.write("e3.spec", {"If you are sensing order go to kitchen."}));
  EXPECT_NE(e.message.find("expected 'then'"), std::string::npos);
  EXPECT_EQ(e.where.column, 26);
}

TEST(Errors, SensorWhereOnlyRobotPropositionsMayStand) {
  TaskDir d;
  for (const std::string& sentence : {std::string("truck is set on customer and reset on order."),
                                      std::string("If you are activating truck then do wear_tux."),
                                      std::string("Robot starts with truck.")}) {
    SCOPED_TRACE(sentence);
    Diagnostic e = error_of(d.write("e.spec", {sentence}));
    EXPECT_NE(e.message.find("sensor 'truck' where only robot propositions may stand"), std::string::npos) << e.message;
    EXPECT_EQ(e.where.line, TaskDir::spec_line());
    EXPECT_EQ(e.where.text.substr(static_cast<std::size_t>(e.where.column - 1), 5), "truck");
  }
  Diagnostic e = error_of(d.write("e.spec", {"Env starts with wear_tux."}));
  EXPECT_NE(e.message.find("robot proposition 'wear_tux' where only sensors may stand"), std::string::npos);
}

TEST(Errors, GroupUsedBeforeItIsDefined) {
  TaskDir d;
  Diagnostic e = error_of(d.write("e.spec", {"Visit all rooms.", "Group rooms is room1, room2."}));
  EXPECT_NE(e.message.find("group 'rooms' is used before it is defined"), std::string::npos);
  EXPECT_EQ(e.where.line, TaskDir::spec_line());
  EXPECT_EQ(e.where.column, 11);
  EXPECT_TRUE(has_note(e, "line " + std::to_string(TaskDir::spec_line() + 1)));
}

TEST(Errors, MissingRegionFileIsLocatedAtItsHeader) {
  TaskDir d;
  Diagnostic e = error_of(d.write("e.spec", {"Visit kitchen."}, "memory", "nowhere.regions"));
  EXPECT_NE(e.message.find("'nowhere.regions' does not exist"), std::string::npos);
  EXPECT_EQ(e.where.line, 16);
  EXPECT_EQ(e.where.text, "nowhere.regions");
}

TEST(Errors, MemoryFormsInAStructuredFileSayWhichOptionEnablesThem) {
  TaskDir d;
  Diagnostic e = error_of(d.write("e.spec", {"After each time you have sensed order, go to kitchen."}, "structured"));
  EXPECT_EQ(e.where.column, 1);
  EXPECT_TRUE(has_note(e, "parser: memory"));
}

TEST(Errors, PastTenseInAMemoryConditionIsRejected) {
  TaskDir d;
  Diagnostic e = error_of(d.write("e.spec", {"Once you were in kitchen then do wear_tux from now on."}));
  EXPECT_NE(e.message.find("past tense"), std::string::npos);
  EXPECT_EQ(e.where.column, 6);
}

TEST(Errors, UnexpectedCharacterAndUnbalancedParentheses) {
  TaskDir d;
  Diagnostic e = error_of(d.write("e.spec", {"Always (wear_tux & busy)."}));
  EXPECT_EQ(e.where.column, 18);
  e = error_of(d.write("e2.spec", {"Always (wear_tux and busy."}));
  EXPECT_NE(e.message.find("')'"), std::string::npos);
}

}  // namespace
}  // namespace mnemo::english
