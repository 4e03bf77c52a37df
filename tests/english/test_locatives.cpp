// Locative phrases (`near r`, `within D of r`, `between a and b`, issue #6) in both grammars: they
// parse wherever a region may stand, the `and` of `between` belongs to the phrase, and each bad
// phrase is a located error saying what was expected. Their meaning over the map's pieces:
// test_pieces.cpp.
#include <gtest/gtest.h>

#include "helpers.hpp"

namespace mnemo::english {
namespace {

using decompose::Locative;

// ---- the phrases ----

Sentence parse_one(const std::string& text, Grammar grammar = Grammar::Structured) {
  auto sources = split_sentences(testing::lines_of(text), "task.spec");
  EXPECT_EQ(sources.size(), 1u);
  return parse_sentence(sources.at(0), grammar, 0);
}

const Expr& locative_of(const Expr& e) {
  EXPECT_EQ(e.kind, Expr::Locative);
  return e;
}

TEST(LocativePhrase, EveryFormParsesAsARegion) {
  Sentence s = parse_one("visit between r1 and r2");
  const Expr& b = locative_of(*s.req.expr);
  EXPECT_EQ(b.locative.kind, Locative::Kind::Between);
  EXPECT_EQ(b.locative.a, "r1");
  EXPECT_EQ(b.locative.b, "r2");
  EXPECT_EQ(b.locative.where.line, 1);
  EXPECT_EQ(b.locative.where.column, 7);
  EXPECT_EQ(b.locative.where.length, 17);  // "between r1 and r2"
  EXPECT_EQ(b.locative.where.file, "task.spec");
  EXPECT_EQ(b.name, b.locative.name());

  s = parse_one("always not within 40 of kitchen");
  ASSERT_EQ(s.req.expr->kind, Expr::Not);
  const Expr& w = locative_of(*s.req.expr->a);
  EXPECT_EQ(w.locative.kind, Locative::Kind::Within);
  EXPECT_EQ(w.locative.distance, 40);
  EXPECT_EQ(w.locative.a, "kitchen");
  EXPECT_EQ(w.locative.where.column, 12);
  EXPECT_EQ(w.locative.where.length, 20);

  s = parse_one("go to near door");
  EXPECT_EQ(locative_of(*s.req.expr).locative.kind, Locative::Kind::Near);
  EXPECT_EQ(s.req.expr->locative.distance, decompose::kNearDistance);

  // `from` as `of`, a fractional distance, and the same locative as `of`
  s = parse_one("visit within 12.5 from r3");
  EXPECT_EQ(locative_of(*s.req.expr).locative.distance, 12.5);
  EXPECT_TRUE(parse_one("visit within 40 from kitchen").req.expr->locative ==
              parse_one("visit within 40 of kitchen").req.expr->locative);

  // LTLMoP's "the region ..."
  s = parse_one("visit the region between tree and wall");
  EXPECT_EQ(locative_of(*s.req.expr).locative.a, "tree");
  EXPECT_EQ(s.req.expr->locative.b, "wall");
  EXPECT_EQ(s.req.expr->locative.where.column, 18);
}

TEST(LocativePhrase, TheAndOfBetweenBelongsToThePhrase) {
  // ... but an `and` after the phrase is a conjunction again
  Sentence s = parse_one("always not between r1 and r2 and a");
  ASSERT_EQ(s.req.expr->kind, Expr::And);
  EXPECT_EQ(s.req.expr->a->kind, Expr::Not);
  EXPECT_EQ(s.req.expr->a->a->locative.b, "r2");
  EXPECT_EQ(s.req.expr->b->name, "a");

  s = parse_one("do a if and only if you were in (between r1 and r2 or between r3 and r4)");
  EXPECT_EQ(s.form, Form::Iff);
  ASSERT_EQ(s.cond->kind, Expr::Tensed);
  const Expr& body = *s.cond->a;
  ASSERT_EQ(body.kind, Expr::Or);
  EXPECT_EQ(locative_of(*body.a).locative.a, "r1");
  EXPECT_EQ(locative_of(*body.b).locative.a, "r3");
  EXPECT_EQ(body.b->locative.b, "r4");

  s = parse_one("if you are in a and near b then do c");
  ASSERT_EQ(s.cond->a->kind, Expr::And);
  EXPECT_EQ(locative_of(*s.cond->a->b).locative.a, "b");

  // the memory grammar shares the proposition parser
  s = parse_one("after each time you have visited between r1 and r2, do a", Grammar::Memory);
  EXPECT_EQ(s.form, Form::EachTime);
  EXPECT_EQ(locative_of(*s.cond->a).locative.kind, Locative::Kind::Between);
}

struct BadPhrase {
  std::string text;
  int column;
  std::string message;
};

TEST(LocativePhrase, BadPhrasesAreLocatedAndSayWhatWasExpected) {
  for (const BadPhrase& b : std::vector<BadPhrase>{
           {"visit between r1", 17, "expected 'and <region>' after 'between r1'"},
           {"visit between r1 and", 21, "expected a region of the map after 'between r1 and'"},
           {"visit between and r2", 15, "expected a region of the map after 'between'"},
           {"visit within of r1", 14, "expected a distance after 'within', not 'of'"},
           {"visit within -3 of r1", 14, "cannot be negative"},
           {"visit within 40 r1", 17, "expected 'of <region>' after 'within 40'"},
           {"visit within 40 of", 19, "expected a region of the map after 'within 40 of'"},
           {"always not near", 16, "expected a region of the map after 'near'"},
           {"visit near (r1)", 12, "expected a region of the map after 'near'"},
           {"visit the region", 17, "expected a region after 'the region'"},
       }) {
    SCOPED_TRACE(b.text);
    try {
      parse_one(b.text);
      ADD_FAILURE() << "parsed";
    } catch (const InputError& e) {
      EXPECT_NE(e.diagnostic().message.find(b.message), std::string::npos) << e.diagnostic().message;
      EXPECT_EQ(e.diagnostic().where.line, 1);
      EXPECT_EQ(e.diagnostic().where.column, b.column);
      EXPECT_EQ(e.diagnostic().where.text, b.text);
      EXPECT_FALSE(e.diagnostic().notes.empty());
    }
  }
}

}  // namespace
}  // namespace mnemo::english
