// Synthesis in child processes: realizable and unrealizable answers (the core as `mnemo explain`
// gives it), cancelling, the deadline, the server answering while a synthesis runs, and the
// symbolic controller a run gets when the explicit one is over the bound.
#include <fmt/format.h>
#include <signal.h>

#include "english/compile.hpp"
#include "studio/child_job.hpp"
#include "studio/child_process.hpp"
#include "studio/synthesis_job.hpp"
#include "studio_client.hpp"

namespace mnemo::testing {
namespace {

using Jobs = StudioFixture;

// A task whose synthesis takes seconds (about 3 s in a Release build, far more under the
// sanitizers): a 6x6 grid, six sensors, each order remembered until its region is reached.
std::string slow_task(StudioFixture& f) {
  // (fmt::format rather than operator+: GCC 12 warns falsely of overlapping memcpy in "r" + ...)
  json regions = json::array();
  regions.push_back({{"name", "boundary"}, {"points", {{0, 0}, {600, 0}, {600, 600}, {0, 600}}}});
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      regions.push_back({{"name", fmt::format("r{}_{}", i, j)},
                         {"points", {{i * 100, j * 100}, {i * 100 + 100, j * 100}, {i * 100 + 100, j * 100 + 100}, {i * 100, j * 100 + 100}}}});
  EXPECT_EQ(f.call("PUT", "/api/regions", json{{"path", "grid/grid.regions"}, {"regions", regions}}).status, 200);
  std::string sensors, sentences;
  for (int k = 0; k < 6; ++k) {
    sensors += fmt::format("s{}, 1\n", k);
    sentences += fmt::format("After each time you have sensed s{}, go to r{}_{}.\nInfinitely often not s{}.\n", k, k * 7 % 6, k * 3 % 6, k);
  }
  return fmt::format("======== SETTINGS ========\n\nCompileOptions:\nparser: memory\ndecompose: False\n\nRegionFile:\ngrid.regions\n\n"
                     "Sensors:\n{}\n======== SPECIFICATION ========\n\nSpec:\nRobot starts in r0_0.\nGo to r5_5.\n{}",
                     sensors, sentences);
}

TEST_F(Jobs, TheRestaurantIsRealizable) {
  Reply r = call("POST", "/api/synthesize", json{{"path", "restaurant/restaurant.spec"}, {"text", spec_text()}});
  ASSERT_EQ(r.status, 200) << r.body;
  json job = wait_job(r.j()["job"]);
  ASSERT_EQ(job["state"], "done") << job;
  EXPECT_TRUE(job["result"]["realizable"]);
  EXPECT_GT(job["result"]["states"].get<int>(), 0);
  EXPECT_GT(job["result"]["transitions"].get<int>(), 0);
  EXPECT_TRUE(job["result"]["core"].empty());
}

TEST_F(Jobs, AnUnrealizableTaskGivesTheCauseCoreAndPlayOfMnemoExplain) {
  std::string text = spec_text();
  text += "\nAlways not kitchen.\n";
  spit(folder_.tasks() / "restaurant" / "never_kitchen.spec", text);
  Reply r = call("POST", "/api/synthesize", json{{"path", "restaurant/never_kitchen.spec"}, {"text", text}});
  ASSERT_EQ(r.status, 200) << r.body;
  json job = wait_job(r.j()["job"]);
  ASSERT_EQ(job["state"], "done") << job;
  json result = job["result"];
  EXPECT_FALSE(result["realizable"]);
  json cli = json::parse(shell("cd '" + folder_.tasks().string() + "' && '" MNEMO_BINARY "' explain restaurant/never_kitchen.spec --json 2>/dev/null"));
  EXPECT_EQ(result["cause"], cli["cause_words"]);
  ASSERT_EQ(result["core"].size(), cli["core"].size());
  for (std::size_t i = 0; i < cli["core"].size(); ++i) {
    EXPECT_EQ(result["core"][i]["line"], cli["core"][i]["line"]);
    EXPECT_EQ(result["core"][i]["text"], cli["core"][i]["text"]);
  }
  EXPECT_EQ(result["play"], cli["play"]);
  std::vector<int> lines;
  for (const json& c : result["core"]) lines.push_back(c["line"]);
  EXPECT_EQ(lines, (std::vector<int>{40, 50}));  // the order's sentence and the new one
  // The repairs are those of `mnemo explain --fix`, each with the whole repaired text.
  json fix = json::parse(shell("cd '" + folder_.tasks().string() + "' && '" MNEMO_BINARY "' explain restaurant/never_kitchen.spec --fix --json 2>/dev/null"));
  EXPECT_EQ(result["repair"]["assumptions_cannot_help"], fix["repair"]["assumptions_cannot_help"]);
  ASSERT_EQ(result["repair"]["repairs"].size(), fix["repair"]["repairs"].size()) << result["repair"];
  ASSERT_FALSE(fix["repair"]["repairs"].empty()) << fix["repair"];
  for (std::size_t i = 0; i < fix["repair"]["repairs"].size(); ++i) {
    const json& page = result["repair"]["repairs"][i];
    const json& command = fix["repair"]["repairs"][i];
    EXPECT_EQ(page["kind"], command["kind"]);
    EXPECT_EQ(page["checked"], command["checked"]);
    ASSERT_EQ(page["sentences"].size(), command["sentences"].size());
    for (std::size_t k = 0; k < page["sentences"].size(); ++k) {
      EXPECT_EQ(page["sentences"][k]["line"], command["sentences"][k]["line"]);
      EXPECT_EQ(page["sentences"][k]["text"], command["sentences"][k]["text"]);
      EXPECT_NE(page["text"].get<std::string>().find(command["sentences"][k]["text"].get<std::string>()), std::string::npos);
    }
  }
}

TEST_F(Jobs, ASecondRequestIsAnsweredWhileASynthesisRunsAndCancelKillsIt) {
  std::string text = slow_task(*this);
  Reply r = call("POST", "/api/synthesize", json{{"path", "grid/grid.spec"}, {"text", text}});
  ASSERT_EQ(r.status, 200) << r.body;
  std::string id = r.j()["job"];
  // Another tab: it lists, compiles and synthesizes another task meanwhile.
  EXPECT_EQ(call("GET", "/api/files").status, 200);
  EXPECT_TRUE(call("POST", "/api/compile", json{{"path", "restaurant/restaurant.spec"}, {"text", spec_text()}}).j()["ok"]);
  EXPECT_EQ(call("GET", "/api/jobs/" + id).j()["state"], "running");
  Reply other = call("POST", "/api/synthesize", json{{"path", "restaurant/restaurant.spec"}, {"text", spec_text()}});
  EXPECT_EQ(wait_job(other.j()["job"])["result"]["realizable"], true);
  EXPECT_EQ(call("GET", "/api/jobs/" + id).j()["state"], "running");
  Reply cancelled = call("DELETE", "/api/jobs/" + id);
  ASSERT_EQ(cancelled.status, 200);
  EXPECT_EQ(cancelled.j()["state"], "cancelled");
  EXPECT_EQ(wait_job(id, 10)["state"], "cancelled");
}

TEST(ChildJob, AnswersFailsOnErrorsAndIsStoppedAtItsDeadline) {
  studio::set_child_binary(MNEMO_BINARY);
  studio::ChildJob ok("echo", std::string("answer\0bytes", 12), {});
  ASSERT_TRUE(ok.wait(30));
  EXPECT_EQ(ok.state(), studio::ChildJob::State::Done);
  EXPECT_EQ(ok.answer(), std::string("answer\0bytes", 12));

  studio::ChildJob unknown("nonsense", "", {});
  ASSERT_TRUE(unknown.wait(30));
  EXPECT_EQ(unknown.state(), studio::ChildJob::State::Failed);
  EXPECT_EQ(unknown.failure(), "a studio child of an unknown kind 'nonsense'");

  studio::ChildJob bad("synthesize", "{}", {});  // an exception in the child
  ASSERT_TRUE(bad.wait(30));
  EXPECT_EQ(bad.state(), studio::ChildJob::State::Failed);
  EXPECT_FALSE(bad.failure().empty());

  studio::ChildLimits short_limit;
  short_limit.seconds = 0.3;
  studio::ChildJob slow("hold", "", short_limit);
  ASSERT_TRUE(slow.wait(30));
  EXPECT_EQ(slow.state(), studio::ChildJob::State::Failed);
  EXPECT_NE(slow.failure().find("longer than"), std::string::npos);

  studio::ChildJob killed("hold", "", {});
  EXPECT_FALSE(killed.wait(0.2));
  ASSERT_EQ(::kill(killed.pid(), SIGKILL), 0);
  ASSERT_TRUE(killed.wait(30));
  EXPECT_EQ(killed.state(), studio::ChildJob::State::Failed);
  EXPECT_NE(killed.failure().find("ended without an answer"), std::string::npos);
}

TEST(ChildJob, CancelKillsTheChild) {
  studio::set_child_binary(MNEMO_BINARY);
  studio::ChildJob job("hold", "", {});
  EXPECT_FALSE(job.wait(0.1));
  job.cancel();
  ASSERT_TRUE(job.wait(30));
  EXPECT_EQ(job.state(), studio::ChildJob::State::Cancelled);
}

// Over the bound, the child answers with the symbolic controller and says why; under it, the
// explicit one. Both decide the task the same.
TEST(SynthesisWork, OverTheBoundTheControllerIsSymbolic) {
  english::CompiledTask task = english::compile_task(std::string(MNEMO_SOURCE_DIR) + "/examples/restaurant/restaurant.spec");
  studio::SynthesisAnswer small = studio::read_synthesis_answer(studio::synthesis_work(task, true, false, 100)());
  EXPECT_TRUE(small.result["realizable"]);
  EXPECT_EQ(small.result["controller"], "symbolic");
  EXPECT_NE(small.result["note"].get<std::string>().find("over 100 states and transitions"), std::string::npos);
  EXPECT_TRUE(small.symbolic && !small.controller);
  studio::SynthesisAnswer usual = studio::read_synthesis_answer(studio::synthesis_work(task, true)());
  EXPECT_EQ(usual.result["controller"], "explicit");
  EXPECT_EQ(usual.result["note"], "");
  EXPECT_TRUE(usual.controller && !usual.symbolic);
  EXPECT_GT(usual.result["states"].get<int>(), 100);
}

}  // namespace
}  // namespace mnemo::testing
