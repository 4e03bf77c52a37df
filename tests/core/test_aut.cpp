// The .aut format: what mnemo writes reads back identically, files of slugs, JTLV and LTLMoP read,
// and malformed text gets a located message.
#include <gtest/gtest.h>

#include <random>

#include "diag/diagnostic.hpp"
#include "io/aut.hpp"

using namespace mnemo;

namespace {

Controller random_controller(std::mt19937_64& rng) {
  Controller c;
  int vars = static_cast<int>(rng() % 6);
  for (int v = 0; v < vars; ++v) {
    std::string name = "p";  // built step by step: GCC 12 misreads chained + as overlapping copies
    name += std::to_string(v);
    if (v % 2) name += "_x.y";
    c.variables.push_back(name);
  }
  int states = static_cast<int>(rng() % 8);
  for (int s = 0; s < states; ++s) {
    ControllerState st;
    for (int v = 0; v < vars; ++v) st.valuation.push_back(rng() % 2 == 1);
    if (rng() % 3 == 0) {
      st.rank = "(";
      st.rank += std::to_string(rng() % 4);
      st.rank += ",";
      st.rank += std::to_string(rng() % 4);
      st.rank += ")";
    } else {
      st.rank = std::to_string(rng() % 5);
    }
    int succ = static_cast<int>(rng() % 4);
    for (int k = 0; k < succ; ++k) st.successors.push_back(static_cast<int>(rng() % static_cast<unsigned>(states)));
    c.states.push_back(st);
  }
  return c;
}

Diagnostic error_of(const std::string& text) {
  try {
    parse_aut(text, "c.aut");
  } catch (const InputError& e) {
    return e.diagnostic();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return {};
}

}  // namespace

TEST(Aut, WriteThenReadIsTheSameController) {
  std::mt19937_64 rng(7);
  for (int round = 0; round < 300; ++round) {
    Controller c = random_controller(rng);
    std::string text = write_aut(c);
    Controller back = parse_aut(text, "r.aut");
    ASSERT_EQ(back.states.size(), c.states.size()) << text;
    if (!c.states.empty()) {
      EXPECT_EQ(back.variables, c.variables) << text;
    }
    for (std::size_t s = 0; s < c.states.size(); ++s) {
      EXPECT_EQ(back.states[s].valuation, c.states[s].valuation) << text;
      EXPECT_EQ(back.states[s].rank, c.states[s].rank) << text;
      EXPECT_EQ(back.states[s].successors, c.states[s].successors) << text;
    }
    EXPECT_EQ(write_aut(back), text);
  }
}

TEST(Aut, WritesTheSharedFormat) {
  Controller c;
  c.variables = {"door", "r1"};
  c.states = {{{true, false}, "0", {0, 1}}, {{false, true}, "1", {}}};
  EXPECT_EQ(write_aut(c),
            "State 0 with rank 0 -> <door:1, r1:0>\n\tWith successors : 0, 1\n"
            "State 1 with rank 1 -> <door:0, r1:1>\n\tWith no successors.\n");
}

TEST(Aut, ReadsSlugsOutput) {
  // slugs writes a dead end as an empty successor list.
  Controller c = parse_aut(
      "State 0 with rank 0 -> <a:0, b:1, c:0>\n\tWith successors : 1, 0\n"
      "State 1 with rank 1 -> <a:1, b:1, c:1>\n\tWith successors : \n",
      "slugs.aut");
  ASSERT_EQ(c.states.size(), 2u);
  EXPECT_EQ(c.variables, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(c.states[0].valuation, (std::vector<bool>{false, true, false}));
  EXPECT_EQ(c.states[0].successors, (std::vector<int>{1, 0}));
  EXPECT_TRUE(c.states[1].successors.empty());
  EXPECT_EQ(c.states[1].rank, "1");
  EXPECT_EQ(c.num_inputs, 0u);
  EXPECT_TRUE(c.initial.empty());
}

TEST(Aut, ReadsLtlmopAndJtlvOutput) {
  // JTLV counterstrategies: ranks (i,j), blank lines, "With no successors.", CRLF line ends.
  Controller c = parse_aut(
      "State 0 with rank (0,1) -> <person:0, s.bit0:1, pick_up:0>\r\n"
      "\tWith successors : 2, 1\r\n\r\n"
      "State 1 with rank (1,0) -> <person:1, s.bit0:0, pick_up:1>\r\n"
      "\tWith no successors.\r\n\r\n"
      "State 2 with rank 0 -> <person:0, s.bit0:0, pick_up:0>\r\n"
      "  With successors : 2\r\n",
      "ltlmop.aut");
  ASSERT_EQ(c.states.size(), 3u);
  EXPECT_EQ(c.variables[1], "s.bit0");
  EXPECT_EQ(c.states[0].rank, "(0,1)");
  EXPECT_EQ(c.states[0].successors, (std::vector<int>{2, 1}));
  EXPECT_TRUE(c.states[1].successors.empty());
  EXPECT_EQ(c.states[2].successors, (std::vector<int>{2}));
}

TEST(Aut, RenumbersStatesWithGaps) {
  Controller c = parse_aut(
      "State 7 with rank 0 -> <a:1>\n\tWith successors : 3\nState 3 with rank 0 -> <a:0>\n\tWith successors : 7, 3\n",
      "gaps.aut");
  ASSERT_EQ(c.states.size(), 2u);
  EXPECT_EQ(c.states[0].valuation, (std::vector<bool>{false}));  // old 3
  EXPECT_EQ(c.states[0].successors, (std::vector<int>{1, 0}));
  EXPECT_EQ(c.states[1].successors, (std::vector<int>{0}));
}

TEST(Aut, EmptyFileIsTheEmptyController) {
  EXPECT_TRUE(parse_aut("", "e.aut").states.empty());
  EXPECT_TRUE(parse_aut("\n  \n", "e.aut").states.empty());
}

TEST(Aut, MalformedTextIsLocated) {
  const std::string s0 = "State 0 with rank 0 -> <a:0, b:1>\n";
  const std::string w0 = "\tWith successors : 0\n";

  auto d = error_of(s0);
  EXPECT_NE(d.message.find("ends before the successors of state 0"), std::string::npos) << d.message;
  EXPECT_EQ(d.where.line, 1);

  d = error_of(s0 + w0 + "State 1 with rank 0 -> <a:0, b:2>\n\tWith successors : 0\n");
  EXPECT_EQ(d.where.line, 3);
  EXPECT_EQ(d.where.column, 32);
  EXPECT_NE(d.message.find("expected the value 0 or 1"), std::string::npos) << d.message;

  d = error_of(s0 + w0 + "State 1 with rank 0 -> <a:0, c:1>\n\tWith successors : 0\n");
  EXPECT_EQ(d.where.line, 3);
  EXPECT_EQ(d.where.column, 30);
  EXPECT_NE(d.message.find("variable 'c'"), std::string::npos) << d.message;

  d = error_of(s0 + w0 + "State 1 with rank 0 -> <a:0>\n\tWith successors : 0\n");
  EXPECT_NE(d.message.find("expected variable 'b'"), std::string::npos) << d.message;

  d = error_of(s0 + "\tWith successors : 0, 5\n");
  EXPECT_EQ(d.where.line, 2);
  EXPECT_EQ(d.where.column, 23);
  EXPECT_NE(d.message.find("successor 5 is not a state"), std::string::npos) << d.message;

  d = error_of(s0 + w0 + s0 + w0);
  EXPECT_EQ(d.where.line, 3);
  EXPECT_NE(d.message.find("defined twice"), std::string::npos) << d.message;

  d = error_of(s0 + s0);
  EXPECT_EQ(d.where.line, 2);
  EXPECT_NE(d.message.find("expected the successors of state 0"), std::string::npos) << d.message;

  d = error_of(w0);
  EXPECT_NE(d.message.find("without a state"), std::string::npos) << d.message;

  d = error_of("Stat 0 with rank 0 -> <a:0>\n");
  EXPECT_EQ(d.where.column, 1);
  EXPECT_NE(d.message.find("expected 'State'"), std::string::npos) << d.message;

  d = error_of("State x with rank 0 -> <a:0>\n");
  EXPECT_EQ(d.where.column, 7);
  EXPECT_NE(d.message.find("expected a state number"), std::string::npos) << d.message;

  d = error_of("State 0 with rank 0 <a:0>\n");
  EXPECT_NE(d.message.find("'->'"), std::string::npos) << d.message;

  d = error_of("State 0 with rank 0 -> <a:0> junk\n\tWith successors : 0\n");
  EXPECT_EQ(d.where.column, 30);
  EXPECT_NE(d.message.find("stray text 'junk'"), std::string::npos) << d.message;

  d = error_of(s0 + "\tWith successors : 0 0\n");
  EXPECT_NE(d.message.find("expected ','"), std::string::npos) << d.message;

  d = error_of(s0 + "\tWith successors : 99999999999999\n");
  EXPECT_NE(d.message.find("too large"), std::string::npos) << d.message;
}

TEST(Aut, ArbitraryBytesNeverCrash) {
  // Mutations of a valid file: every outcome is a controller or an InputError, nothing else.
  const std::string good =
      "State 0 with rank 0 -> <a:0, b:1>\n\tWith successors : 1, 0\nState 1 with rank (1,2) -> <a:1, b:1>\n"
      "\tWith no successors.\n";
  std::mt19937_64 rng(3);
  const std::string alphabet = "State0123 ,:<>-\n\twithrank()";
  for (int round = 0; round < 2000; ++round) {
    std::string t = good;
    int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      std::size_t at = rng() % (t.size() + 1);
      switch (rng() % 3) {
        case 0: if (at < t.size()) t.erase(at, 1); break;
        case 1: t.insert(t.begin() + static_cast<long>(at), alphabet[rng() % alphabet.size()]); break;
        default: t = t.substr(0, at);
      }
    }
    try {
      Controller c = parse_aut(t, "m.aut");
      for (const ControllerState& s : c.states)
        for (int succ : s.successors) ASSERT_LT(static_cast<std::size_t>(succ), c.states.size());
    } catch (const InputError& e) {
      EXPECT_GE(e.diagnostic().where.line, 1) << t;
    }
  }
}
