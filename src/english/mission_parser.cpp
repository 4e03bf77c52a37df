// The sentences of the mission patterns (Menghi et al., "Specification Patterns for Robotic
// Missions", TSE 2019) in the memory grammar: their syntax only; mission_patterns.cpp gives their
// meaning. The patterns are told apart from the older forms by their words ahead (`, then`,
// `in this order`, `at most 3 times`, a last `fairly`, ...), so that `visit r` and `visit a and b`
// keep their meaning; a sentence without those words is left to parser.cpp.
#include "english/parse_cursor.hpp"

namespace mnemo::english {

namespace {

constexpr int kMaxCount = 7;  // counts are binary counters of memory propositions: kept small

bool word_at(const ParseCursor& c, std::size_t i, const char* w) {
  return i < c.size() && c.token(i).kind == TokenKind::Word && c.token(i).word == w;
}

bool number_at(const ParseCursor& c, std::size_t i) {
  if (i >= c.size() || c.token(i).kind != TokenKind::Word || c.token(i).text.empty()) return false;
  for (char ch : c.token(i).text)
    if (ch < '0' || ch > '9') return false;
  return true;
}

// The words of a pattern of places somewhere ahead (no parsing, so no error is raised here).
bool places_pattern_ahead(const ParseCursor& c) {
  for (std::size_t i = c.position(); i < c.size(); ++i) {
    if (c.token(i).kind == TokenKind::Comma && word_at(c, i + 1, "then")) return true;
    if (word_at(c, i, "and") && word_at(c, i + 1, "then")) return true;
    if (word_at(c, i, "in") && (word_at(c, i + 1, "this") || word_at(c, i + 1, "strict")) && word_at(c, i + 2, "order"))
      return true;
    if (word_at(c, i, "at") && (word_at(c, i + 1, "most") || word_at(c, i + 1, "least")) && number_at(c, i + 2))
      return true;
    if (word_at(c, i, "exactly") && number_at(c, i + 1)) return true;
    if (word_at(c, i, "fairly") && i + 1 == c.size()) return true;
  }
  return false;
}

bool word_ahead(const ParseCursor& c, const char* w) {
  for (std::size_t i = c.position(); i < c.size(); ++i)
    if (word_at(c, i, w)) return true;
  return false;
}

// N of `N times` / `N steps`: 1 to kMaxCount.
int small_count(ParseCursor& c, const char* unit, const char* one, const std::string& zero_note) {
  const std::vector<std::string> notes = {std::string("a number from 1 to ") + std::to_string(kMaxCount) + " " + unit};
  if (!number_at(c, c.position())) c.fail(std::string("expected a number of ") + unit + " here", notes);
  const std::string& text = c.token(c.position()).text;
  int n = text.size() > 3 ? 1000 : std::stoi(text);
  if (n == 0) c.fail(std::string("'0 ") + unit + "' is not a count this pattern takes", {zero_note});
  if (n > kMaxCount)
    c.fail("at most " + std::to_string(kMaxCount) + " " + unit + " can be counted",
           {"the count is kept in memory propositions, a binary counter, and each one doubles the state space"});
  c.advance();
  if (!c.accept(unit) && !c.accept(one))
    c.fail(std::string("expected '") + unit + "' after the number", notes);
  return n;
}

// The rest of `A, B and C`, `A, B, and C`, `A and B` after the first place.
void more_places(ParseCursor& c, Sentence& out) {
  while (c.accept_comma()) {
    bool last = c.accept("and");
    out.places.push_back(c.place());
    if (last) return;
  }
  if (c.accept("and")) out.places.push_back(c.place());
}

bool comma_then(const ParseCursor& c) {
  return c.position() < c.size() && c.token(c.position()).kind == TokenKind::Comma && c.is(1, "then");
}

void visit_verb(ParseCursor& c) {
  if (!c.accept("visit")) c.accept_seq({"go", "to"});
}

void places_pattern(ParseCursor& c, Sentence& out) {
  out.places.push_back(c.place());
  // visit A, then B, then C  /  visit A and then B
  bool sequence = false;
  while (comma_then(c) || (c.is(0, "and") && c.is(1, "then"))) {
    c.advance();
    c.advance();
    visit_verb(c);
    out.places.push_back(c.place());
    sequence = true;
  }
  if (sequence) {
    out.form = Form::SequencedVisit;
    return;
  }
  more_places(c, out);
  if (c.accept_seq({"in", "this", "order"})) {
    out.form = Form::OrderedVisit;
    return;
  }
  if (c.accept_seq({"in", "strict", "order"})) {
    out.form = Form::StrictOrderedVisit;
    return;
  }
  if (c.accept("fairly")) {
    out.form = Form::FairVisit;
    return;
  }
  const std::vector<std::string> hints = {"visit <a>, <b> and <c> in this order|in strict order|fairly",
                                          "visit <region> at most|at least|exactly <N> times"};
  if (out.places.size() > 1) c.fail("expected 'in this order', 'in strict order' or 'fairly' after the places", hints);
  if (c.accept_seq({"at", "most"})) out.form = Form::AtMostVisits;
  else if (c.accept_seq({"at", "least"})) out.form = Form::AtLeastVisits;
  else if (c.accept("exactly")) out.form = Form::ExactlyVisits;
  else c.fail("expected 'at most', 'at least' or 'exactly' and a number of times", hints);
  out.count = small_count(c, "times", "time",
                          out.form == Form::AtLeastVisits
                              ? "every run visits a place at least 0 times: leave the sentence out"
                              : "to keep out of a place write 'never go to <region>' or 'always not <region>'");
}

}  // namespace

bool parse_mission(ParseCursor& c, Sentence& out) {
  std::size_t start = c.position();
  if (c.is(0, "patrol")) {
    c.need_memory(start, "'patrol ...'");
    c.advance();
    out.places.push_back(c.place());
    more_places(c, out);
    out.form = Form::Patrolling;
    if (c.accept_seq({"in", "sequence"})) out.form = Form::SequencedPatrolling;
    else if (c.accept_seq({"in", "this", "order"})) out.form = Form::OrderedPatrolling;
    else if (c.accept_seq({"in", "strict", "order"})) out.form = Form::StrictOrderedPatrolling;
    else if (c.accept("fairly")) out.form = Form::FairPatrolling;
    return true;
  }
  if (c.is(0, "stay") && c.is(1, "in")) {
    c.need_memory(start, "'stay in ... until ...'");
    c.advance();
    c.advance();
    out.places.push_back(c.place());
    if (!c.accept("until"))
      c.fail("expected 'until <condition>' after the place", {"stay in <region> until <condition>"});
    out.cond = c.condition();
    out.form = Form::Wait;
    return true;
  }
  if (c.is(0, "never") && word_ahead(c, "before")) {
    c.need_memory(start, "'never ... before ...'");
    out.req = c.requirement();
    if (!c.accept("before"))
      c.fail("expected 'before <condition>' after the requirement", {"never <formula> before <condition>"});
    out.cond = c.condition();
    out.form = Form::PastAvoidance;
    return true;
  }
  if ((c.is(0, "visit") || (c.is(0, "go") && c.is(1, "to"))) && places_pattern_ahead(c)) {
    c.need_memory(start, "a mission pattern ('visit A, then B', 'in this order', 'at most N times')");
    visit_verb(c);
    places_pattern(c, out);
    return true;
  }
  return false;
}

void parse_reaction_suffix(ParseCursor& c, Sentence& out) {
  if (c.accept("eventually")) out.form = Form::DelayedReaction;
  else if (c.accept("next")) {
    out.form = Form::PromptReaction;
    // `next, and only then`: the bound delay, R next exactly when C
    const bool comma = c.accept_comma();
    if (c.accept_seq({"and", "only", "then"})) out.form = Form::BoundDelay;
    else if (comma)
      c.fail("expected 'and only then' after 'next,'", {"after each time <condition>, <requirement> next, and only then"});
  }
  else if (c.accept("within") || c.accept("in")) {
    out.form = Form::BoundReaction;
    out.count = small_count(c, "steps", "step", "for a reaction in the same step write 'whenever <condition>, <requirement>'");
  }
}

}  // namespace mnemo::english
