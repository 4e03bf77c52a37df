// Bad input never crashes or hangs the compiler: random word salads and mutations of real sentences
// either compile or give an InputError located inside the text.
#include <random>

#include "helpers.hpp"

namespace mnemo::english {
namespace {

const std::vector<std::string> kWords = {
    "if",    "then",   "you",   "are",    "were",   "have",  "sensed",     "sensing", "activating", "in",   "visit",
    "go",    "to",     "do",    "not",    "and",    "or",    "always",     "never",   "stay",       "there", "group",
    "is",    "set",    "on",    "reset",  "toggled", "once", "after",      "each",    "time",       "the",  "first",
    "only",  "until",  "while", "eventually", "at", "least", "repeatedly", "from",    "now",        "all",  "any",
    "start", "of",     "end",   "env",    "robot",  "starts", "with",      "false",   "true",       "s",    "t",
    "a",     "b",      "c",     "r",      "q",      "g",     "unless",     "(",       ")",          ",",    ".",
    "infinitely", "often", "did", "visited", "x", "&", "between"};

const std::vector<std::string> kSentences = {
    "Go to r.",
    "After the first time you have sensed s, go to q.",
    "Only once you have visited r then do a from now on.",
    "Group g is r, q",
    "After you have sensed s then visit all g until you are sensing t.",
    "After each time you have sensed t, go to r.",
    "if you are not activating a and b then do c",
    "c is set on (a and s) or t and reset on b",
    "do a if and only if you are sensing s and you were in q",
    "robot starts in r with false",
};

void check(const std::string& text, Grammar g) {
  try {
    testing::translate_text(text, g);
  } catch (const InputError& e) {
    const SourceLocation& w = e.diagnostic().where;
    ASSERT_GE(w.line, 1) << text;
    ASSERT_GE(w.column, 1) << text;
    ASSERT_LE(w.column, static_cast<int>(w.text.size()) + 1) << text;
    ASSERT_FALSE(render(e.diagnostic()).empty());
  }
  // anything else (another exception, a crash) fails the test
}

TEST(Robustness, RandomWordSaladsAreCompiledOrRejectedWithALocation) {
  std::mt19937 rng(56139);
  for (int k = 0; k < 3000; ++k) {
    std::string text = "group g is r, q\n";
    int n = 1 + static_cast<int>(rng() % 14);
    for (int i = 0; i < n; ++i) text += kWords[rng() % kWords.size()] + " ";
    SCOPED_TRACE(text);
    check(text, k % 2 ? Grammar::Memory : Grammar::Structured);
  }
}

TEST(Robustness, MutatedSentencesAreCompiledOrRejectedWithALocation) {
  std::mt19937 rng(20120);
  for (int k = 0; k < 3000; ++k) {
    std::string text;
    for (const auto& s : kSentences) {
      std::vector<std::string> words;
      std::string w;
      for (char ch : s + " ") {
        if (ch == ' ') {
          if (!w.empty()) words.push_back(w);
          w.clear();
        } else {
          w += ch;
        }
      }
      if (rng() % 3 == 0 && !words.empty()) {
        std::size_t i = rng() % words.size();
        switch (rng() % 3) {
          case 0: words.erase(words.begin() + static_cast<long>(i)); break;
          case 1: words.insert(words.begin() + static_cast<long>(i), kWords[rng() % kWords.size()]); break;
          default: std::swap(words[i], words[rng() % words.size()]); break;
        }
      }
      for (const auto& x : words) text += x + " ";
      text += "\n";
    }
    SCOPED_TRACE(text);
    check(text, Grammar::Memory);
  }
}

TEST(Robustness, DeepNestingIsAnErrorNotAStackOverflow) {
  std::string deep = "always " + std::string(100000, '(') + "a" + std::string(100000, ')');
  EXPECT_THROW(testing::translate_text(deep, Grammar::Structured), InputError);
  std::string nots = "always";
  for (int i = 0; i < 50000; ++i) nots += " not";
  EXPECT_THROW(testing::translate_text(nots + " a", Grammar::Structured), InputError);
  std::string chain = "always a";
  for (int i = 0; i < 50000; ++i) chain += " and a";
  EXPECT_THROW(testing::translate_text(chain, Grammar::Structured), InputError);
}

}  // namespace
}  // namespace mnemo::english
