// The compile endpoint against the command line as the oracle: the same located messages (file,
// line, column, and `rendered` byte for byte as `mnemo compile` prints it in FOLDER), and the
// compiled view of each sentence in --explain's words.
#include "studio_client.hpp"

namespace mnemo::testing {
namespace {

using Compile = StudioFixture;

TEST_F(Compile, TheRestaurantCompilesWithoutDiagnostics) {
  Reply r = call("POST", "/api/compile", json{{"path", "restaurant/restaurant.spec"}, {"text", spec_text()}});
  ASSERT_EQ(r.status, 200) << r.body;
  json j = r.j();
  EXPECT_TRUE(j["ok"]);
  EXPECT_TRUE(j["diagnostics"].empty());
  EXPECT_EQ(j["settings"]["compile_options"]["parser"], "memory");
  EXPECT_EQ(j["settings"]["region_file"], "restaurant.regions");
  EXPECT_EQ(j["names"]["sensors"], json({"truck", "customer", "order"}));
  EXPECT_EQ(j["map"]["regions"].size(), 7u);
  EXPECT_GE(j["map"]["boundary"].size(), 4u);
  // "After each time you have sensed order, go to kitchen" (line 40): its memory and its stay.
  const json* order = nullptr;
  for (const json& s : j["sentences"])
    if (s["line"] == 40) order = &s;
  ASSERT_NE(order, nullptr);
  EXPECT_EQ((*order)["text"], "After each time you have sensed order, go to kitchen");
  EXPECT_NE((*order)["form"].get<std::string>().find("Table I type *4"), std::string::npos);
  ASSERT_EQ((*order)["memory"].size(), 1u);
  EXPECT_EQ((*order)["memory"][0]["name"], "m_order_kitchen");
  EXPECT_NE((*order)["memory"][0]["remembers"].get<std::string>().find("stays there"), std::string::npos);
  ASSERT_EQ((*order)["stay_there"].size(), 1u);
  EXPECT_NE((*order)["stay_there"][0].get<std::string>().find("stay_there"), std::string::npos);
  // Every formula line of --explain for that sentence is in the view (the CLI as the oracle).
  std::string cli = shell("cd '" + folder_.tasks().string() + "' && '" MNEMO_BINARY "' compile restaurant/restaurant.spec --explain");
  for (const json& f : (*order)["formulas"])
    EXPECT_NE(cli.find(f["part"].get<std::string>() + ": " + f["ltl"].get<std::string>()), std::string::npos) << f;
  EXPECT_NE(cli.find(std::string("m_order_kitchen: ") + (*order)["memory"][0]["remembers"].get<std::string>()), std::string::npos);
}

TEST_F(Compile, WithoutStayThereNoSentenceHasAStay) {
  Reply r = call("POST", "/api/compile", json{{"path", "restaurant/restaurant.spec"}, {"text", spec_text()}, {"stay_there", false}});
  ASSERT_EQ(r.status, 200);
  const json answer = r.j();  // a named copy: the loop would otherwise walk a destroyed temporary
  for (const json& s : answer["sentences"]) EXPECT_TRUE(s["stay_there"].empty()) << s;
}

// A mutated task: the studio's diagnostic and the CLI's message on the same text must agree.
void expect_same_as_cli(StudioFixture& f, const fs::path& folder, const std::string& text) {
  spit(folder / "restaurant" / "mutated.spec", text);
  int status = 0;
  std::string cli = shell("cd '" + folder.string() + "' && '" MNEMO_BINARY "' compile restaurant/mutated.spec", &status);
  json j = f.call("POST", "/api/compile", json{{"path", "restaurant/mutated.spec"}, {"text", text}}).j();
  if (status == 0) {
    EXPECT_TRUE(j["ok"]) << j["diagnostics"];
    return;
  }
  ASSERT_EQ(status, 2) << cli;
  ASSERT_FALSE(j["ok"]) << cli;
  ASSERT_EQ(j["diagnostics"].size(), 1u);
  EXPECT_EQ(j["diagnostics"][0]["rendered"], cli);
}

TEST_F(Compile, AnUnknownRegionGivesTheCliMessageAtItsLineAndColumn) {
  std::string text = spec_text();
  std::string bad = text;
  bad.replace(bad.find("go to kitchen"), 13, "go to kichen");
  json j = call("POST", "/api/compile", json{{"path", "restaurant/restaurant.spec"}, {"text", bad}}).j();
  ASSERT_FALSE(j["ok"]);
  json d = j["diagnostics"][0];
  EXPECT_EQ(d["file"], "restaurant/restaurant.spec");
  EXPECT_EQ(d["line"], 40);
  EXPECT_EQ(d["column"], 46);
  EXPECT_EQ(d["length"], 6);
  EXPECT_EQ(d["severity"], "error");
  EXPECT_NE(d["message"].get<std::string>().find("'kichen'"), std::string::npos);
  EXPECT_EQ(d["notes"][0], "did you mean 'kitchen'?");
  // The page keeps its forms and map while the task is broken.
  EXPECT_EQ(j["map"]["regions"].size(), 7u);
  EXPECT_EQ(j["settings"]["sensors"].size(), 3u);
  expect_same_as_cli(*this, folder_.tasks(), bad);
}

TEST_F(Compile, RandomMutationsGiveTheCliMessages) {
  // One character of the Spec section changed, deleted or doubled at random: whatever the
  // compiler says, the studio says the same.
  const std::string text = spec_text();
  const std::size_t spec_at = text.find("Spec:");
  std::mt19937 random(16);
  const std::string alphabet = "abcdefghijklmnopqrstuvwxyz_ ,.";
  for (int round = 0; round < 12; ++round) {
    std::string mutated = text;
    std::size_t at = spec_at + 6 + random() % (text.size() - spec_at - 6);
    switch (random() % 3) {
      case 0: mutated[at] = alphabet[random() % alphabet.size()]; break;
      case 1: mutated.erase(at, 1); break;
      default: mutated.insert(at, 1, mutated[at]); break;
    }
    SCOPED_TRACE("round " + std::to_string(round));
    expect_same_as_cli(*this, folder_.tasks(), mutated);
  }
}

TEST_F(Compile, TheRegionsBeingEditedAreUsedInsteadOfTheFile) {
  std::string regions = slurp(folder_.tasks() / "restaurant" / "restaurant.regions");
  std::string renamed = regions;
  renamed.replace(renamed.find("\"kitchen\""), 9, "\"galley\"");
  json j = call("POST", "/api/compile", json{{"path", "restaurant/restaurant.spec"}, {"text", spec_text()}, {"regions_text", renamed}}).j();
  ASSERT_FALSE(j["ok"]);
  // The edited map's own Transitions section still names the kitchen: located in the map's text.
  EXPECT_NE(j["diagnostics"][0]["message"].get<std::string>().find("'kitchen'"), std::string::npos);
  EXPECT_EQ(j["diagnostics"][0]["file"], "restaurant/restaurant.regions");
  EXPECT_GT(j["diagnostics"][0]["line"].get<int>(), 0);
  // The same as the command line says once the edited map is saved.
  spit(folder_.tasks() / "restaurant" / "restaurant.regions", renamed);
  std::string cli = shell("cd '" + folder_.tasks().string() + "' && '" MNEMO_BINARY "' compile restaurant/restaurant.spec");
  EXPECT_EQ(j["diagnostics"][0]["rendered"], cli);
}

TEST_F(Compile, RegionsRoundTripThroughTheApi) {
  Reply got = call("GET", "/api/regions?path=restaurant/restaurant.regions");
  ASSERT_EQ(got.status, 200) << got.body;
  json map = got.j();
  json regions = json::array();
  regions.push_back({{"name", "boundary"}, {"color", "#c0c0c0"}, {"points", map["boundary"]}});
  for (json r : map["regions"]) regions.push_back(r);
  // A new region beside the entrance, sharing its right edge.
  regions.push_back({{"name", "porch"}, {"color", "#10a020"}, {"points", {{600, 280}, {700, 280}, {700, 400}, {600, 400}}}});
  regions[0]["points"] = {{0, 0}, {700, 0}, {700, 400}, {0, 400}};
  Reply put = call("PUT", "/api/regions", json{{"path", "restaurant/porch.regions"}, {"regions", regions}});
  ASSERT_EQ(put.status, 200) << put.body;
  json back = call("GET", "/api/regions?path=restaurant/porch.regions").j();
  ASSERT_EQ(back["regions"].size(), 8u);
  EXPECT_EQ(back["regions"][7]["name"], "porch");
  EXPECT_EQ(back["regions"][7]["color"], "#10a020");
  EXPECT_EQ(back["regions"][7]["points"], regions.back()["points"]);
  // A task over the new map may go to the new region.
  std::string text = spec_text();
  text.replace(text.find("restaurant.regions"), 18, "porch.regions");
  text += "\nVisit porch.\n";
  json j = call("POST", "/api/compile", json{{"path", "restaurant/restaurant.spec"}, {"text", text}}).j();
  EXPECT_TRUE(j["ok"]) << j["diagnostics"];
}

}  // namespace
}  // namespace mnemo::testing
