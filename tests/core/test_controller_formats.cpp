// JSON in the shape of slugs' --jsonOutput, and Graphviz output.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "io/controller_json.hpp"
#include "io/dot.hpp"

using namespace mnemo;

namespace {

Controller two_states() {
  Controller c;
  c.variables = {"door", "r1", "r2"};
  c.num_inputs = 1;
  c.states = {{{true, false, true}, "0", {0, 1}}, {{false, true, false}, "(1,0)", {}}};
  c.initial = {0};
  return c;
}

}  // namespace

TEST(ControllerJson, HasSlugsShape) {
  nlohmann::json j = nlohmann::json::parse(write_controller_json(two_states()));
  EXPECT_EQ(j["version"], 0);
  EXPECT_EQ(j["slugs"], "0.0.1");
  EXPECT_EQ(j["variables"], nlohmann::json({"door", "r1", "r2"}));
  ASSERT_TRUE(j["nodes"].is_object());
  ASSERT_EQ(j["nodes"].size(), 2u);
  const auto& n0 = j["nodes"]["0"];
  EXPECT_EQ(n0["rank"], 0);  // a number, as slugs writes it
  EXPECT_EQ(n0["state"], nlohmann::json({1, 0, 1}));
  EXPECT_EQ(n0["trans"], nlohmann::json({0, 1}));
  EXPECT_EQ(j["nodes"]["1"]["rank"], "(1,0)");
  EXPECT_TRUE(j["nodes"]["1"]["trans"].is_array());
  EXPECT_TRUE(j["nodes"]["1"]["trans"].empty());
  EXPECT_EQ(j["inputs"], 1);
  EXPECT_EQ(j["initial"], nlohmann::json({0}));
}

TEST(ControllerJson, EmptyControllerIsValidJson) {
  nlohmann::json j = nlohmann::json::parse(write_controller_json(Controller{}));
  EXPECT_TRUE(j["nodes"].is_object());
  EXPECT_TRUE(j["nodes"].empty());
  EXPECT_FALSE(j.contains("initial"));
}

TEST(Dot, NamesTrueInputsAndOutputsAndMarksInitialStates) {
  Controller c = two_states();
  c.variables[2] = "a<b";
  std::string dot = write_dot(c);
  EXPECT_EQ(dot.rfind("digraph", 0), 0u);
  EXPECT_NE(dot.find("in: door"), std::string::npos) << dot;
  EXPECT_NE(dot.find("out: a&lt;b"), std::string::npos) << dot;
  EXPECT_NE(dot.find("rank (1,0)"), std::string::npos) << dot;
  EXPECT_NE(dot.find("s0 [label=<<b>0</b> (rank 0)"), std::string::npos) << dot;
  EXPECT_NE(dot.find("penwidth=3"), std::string::npos) << dot;
  EXPECT_NE(dot.find("s0 -> s1;"), std::string::npos) << dot;
  EXPECT_NE(dot.find("init0 -> s0;"), std::string::npos) << dot;
}
