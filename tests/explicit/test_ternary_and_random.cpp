// Three-valued evaluation against brute force over completions, and the random specification
// generator: it obeys slugs' rules and gives a useful mix of verdicts.
#include <gtest/gtest.h>

#include "explicit/explicit.hpp"
#include "explicit/ternary.hpp"

using namespace mnemo;

TEST(Ternary, DecidedOnlyWhenEveryCompletionAgrees) {
  std::mt19937_64 rng(7);
  const RandomSpecShape shape{2, 2, 3, 4};
  int decided = 0, checked = 0;
  for (int round = 0; round < 100; ++round) {
    Gr1Spec spec = random_spec(rng, shape);
    const int n = spec.num_vars();
    for (const Requirement& r : spec[Part::SysTrans]) {
      TernaryFormula t(r.formula);
      // Each of the 2n slots (current, next) is false, true or unknown: 3^(2n) partial valuations.
      int slots = 2 * n, total = 1;
      for (int i = 0; i < slots; ++i) total *= 3;
      for (int code = 0; code < total; code += 11) {
        PartialValuation cur(static_cast<std::size_t>(n)), nxt(static_cast<std::size_t>(n));
        std::vector<int> unknown;
        for (int i = 0, c = code; i < slots; ++i, c /= 3) {
          Truth v = static_cast<Truth>(c % 3);
          (i < n ? cur : nxt)[static_cast<std::size_t>(i % n)] = v;
          if (v == Truth::Unknown) unknown.push_back(i);
        }
        bool seen[2] = {false, false};
        for (int m = 0; m < (1 << unknown.size()); ++m) {
          std::vector<bool> c(static_cast<std::size_t>(n)), x(static_cast<std::size_t>(n));
          for (int i = 0; i < slots; ++i) {
            Truth v = (i < n ? cur : nxt)[static_cast<std::size_t>(i % n)];
            (i < n ? c : x)[static_cast<std::size_t>(i % n)] = v == Truth::True;
          }
          for (std::size_t u = 0; u < unknown.size(); ++u)
            if ((m >> u) & 1) (unknown[u] < n ? c : x)[static_cast<std::size_t>(unknown[u] % n)] = true;
          seen[evaluate(r.formula, c, x) ? 1 : 0] = true;
        }
        Truth got = t(cur, nxt);
        ++checked;
        if (got != Truth::Unknown) {
          ++decided;
          EXPECT_TRUE(seen[got == Truth::True ? 1 : 0] && !seen[got == Truth::True ? 0 : 1])
              << to_infix(r.formula, spec.names()) << " code " << code;
        }
        if (unknown.empty()) {
          EXPECT_NE(got, Truth::Unknown);
        }
      }
    }
  }
  EXPECT_GT(decided, checked / 4);
}

TEST(Ternary, FixingThePresentStateKeepsTheValueOnEveryPair) {
  std::mt19937_64 rng(8);
  for (int round = 0; round < 200; ++round) {
    Gr1Spec spec = random_spec(rng, {2, 2, 3, 4});
    const Formula f = spec.conjunction(Part::SysTrans);
    for (unsigned v = 0; v < 16; ++v) {
      std::vector<bool> cur(4);
      for (int k = 0; k < 4; ++k) cur[static_cast<std::size_t>(k)] = ((v >> k) & 1) != 0;
      const Formula residual = fix_current(f, cur);
      EXPECT_FALSE(has_unprimed(residual));
      for (unsigned w = 0; w < 16; ++w) {
        std::vector<bool> nxt(4);
        for (int k = 0; k < 4; ++k) nxt[static_cast<std::size_t>(k)] = ((w >> k) & 1) != 0;
        // The residual reads no present state: any valuation stands in for it.
        EXPECT_EQ(evaluate(residual, std::vector<bool>(4, false), nxt), evaluate(f, cur, nxt));
      }
    }
  }
}

TEST(RandomSpec, ObeysSlugsRulesAndNamesItsVariables) {
  std::mt19937_64 rng(11);
  for (int round = 0; round < 200; ++round) {
    Gr1Spec spec = random_spec(rng, {3, 2, 3, 3});
    ASSERT_EQ(spec.num_vars(), 5);
    EXPECT_EQ(spec.variables[0].name, "x0");
    EXPECT_EQ(spec.variables[4].name, "y1");
    EXPECT_NO_THROW(check_parts(spec));
  }
}

TEST(RandomSpec, GivesBothVerdicts) {
  std::mt19937_64 rng(12345);
  int realizable[2] = {0, 0}, differ = 0;
  const int rounds = 400;
  for (int round = 0; round < rounds; ++round) {
    Gr1Spec spec = random_spec(rng, {2, 3, 3, 3});
    bool s = explicit_realizable(spec, InitSemantics::Standard);
    bool r = explicit_realizable(spec, InitSemantics::Robotics);
    realizable[0] += s;
    realizable[1] += r;
    differ += s != r;
  }
  for (int k : {0, 1}) {
    EXPECT_GE(realizable[k], rounds * 3 / 10);
    EXPECT_LE(realizable[k], rounds * 7 / 10);
  }
  EXPECT_GT(differ, 0);
  std::printf("realizable: standard %d / %d, robotics %d / %d, verdicts differ %d\n", realizable[0], rounds,
              realizable[1], rounds, differ);
}
