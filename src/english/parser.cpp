#include "english/parser.hpp"

#include "english/parse_cursor.hpp"
#include "english/sentence_forms.hpp"

#include <cmath>
#include <cstdlib>
#include <set>

namespace mnemo::english {

namespace {

const std::set<std::string> kStopWords = {
    "you",  "the",  "it",     "robot",      "stay",       "reset",  "then", "if",   "unless",
    "until", "from", "only",  "at",         "repeatedly", "start",  "end",  "with", "in",
    "is",   "and",  "or",     "eventually", "after",      "once",   "each", "toggled"};

const std::set<std::string> kLocatives = {"between", "near", "within"};

class Parser final : public ParseCursor {
 public:
  Parser(const SentenceSource& s, Grammar g) : s_(s), g_(g) {}

  Sentence sentence(int index) {
    // Long chains of and/or become deep formulas; no task sentence comes near this.
    if (n() > 2000) fail_at(s_.where(), "the sentence is too long (" + std::to_string(n()) + " words)",
                             {"split it into several sentences"});
    Sentence out;
    out.index = index;
    out.source = s_;
    parse(out);
    if (pos_ < n()) fail(std::string("unexpected '") + tok(pos_).text + "' here", {"the sentence should end before it"});
    return out;
  }

 private:
  const SentenceSource& s_;
  Grammar g_;
  std::size_t pos_ = 0;
  int depth_ = 0;

  // Bad input must not exhaust the stack: nesting (parentheses, "not not ...") is bounded.
  struct Nest {
    Parser& p;
    explicit Nest(Parser& parser) : p(parser) {
      if (++p.depth_ > 200) p.fail("the sentence nests too deeply", {"at most 200 levels of parentheses and 'not'"});
    }
    ~Nest() { --p.depth_; }
    Nest(const Nest&) = delete;
    Nest& operator=(const Nest&) = delete;
  };

  std::size_t n() const { return s_.tokens.size(); }
  const Token& tok(std::size_t i) const { return s_.tokens[i]; }
  std::size_t position() const override { return pos_; }
  std::size_t size() const override { return n(); }
  const Token& token(std::size_t i) const override { return tok(i); }
  bool accept_comma() override { return is_kind(0, TokenKind::Comma) && (++pos_, true); }
  void advance() override { ++pos_; }
  ExprPtr place() override { return unary(); }
  ExprPtr condition() override { return cond(); }
  Requirement requirement() override { return req(); }
  bool is(std::size_t k, const char* w) const override {
    return pos_ + k < n() && tok(pos_ + k).kind == TokenKind::Word && tok(pos_ + k).word == w;
  }
  bool is_kind(std::size_t k, TokenKind kind) const { return pos_ + k < n() && tok(pos_ + k).kind == kind; }
  bool accept(const char* w) override {
    if (!is(0, w)) return false;
    ++pos_;
    return true;
  }
  bool accept_seq(std::initializer_list<const char*> ws) override {
    std::size_t k = 0;
    for (const char* w : ws)
      if (!is(k++, w)) return false;
    pos_ += ws.size();
    return true;
  }
  void expect(const char* w, const std::string& context) {
    if (!accept(w)) fail(std::string("expected '") + w + "' " + context);
  }

  std::vector<std::string> closest_forms() const {
    return english::closest_forms(n() > 0 ? tok(0).word : "", n() > 1 ? tok(1).word : "");
  }

  [[noreturn]] void fail_at(const SourceLocation& where, const std::string& msg, std::vector<std::string> notes = {}) {
    for (auto& f : closest_forms()) notes.push_back(std::move(f));
    throw InputError(where, msg, std::move(notes));
  }
  [[noreturn]] void fail(const std::string& msg, std::vector<std::string> notes = {}) override {
    fail_at(pos_ < n() ? s_.at(tok(pos_)) : s_.after_end(), msg, std::move(notes));
  }
  void need_memory(std::size_t at, const std::string& what) override {
    if (g_ == Grammar::Memory) return;
    throw InputError(s_.at(tok(at)), what + " belongs to the grammar with implicit memory",
                     {"this file is read with LTLMoP's structured grammar ('parser: structured' or no parser "
                      "option)",
                      "add 'parser: memory' under CompileOptions:, or pass --grammar memory"});
  }

  int col_of(std::size_t start) const { return start < n() ? tok(start).column : s_.end_column; }
  int len_from(std::size_t start) const {
    if (pos_ == 0 || start >= pos_) return 1;
    const Token& last = tok(pos_ - 1);
    return last.column + last.length - tok(start).column;
  }
  ExprPtr node(Expr::Kind kind, std::size_t start, ExprPtr a = nullptr, ExprPtr b = nullptr) const {
    auto e = std::make_shared<Expr>();
    e->kind = kind;
    e->a = std::move(a);
    e->b = std::move(b);
    e->column = col_of(start);
    e->length = len_from(start);
    return e;
  }

  // ---- expressions over propositions ----
  bool can_start_primary(std::size_t k) const {
    if (pos_ + k >= n()) return false;
    const Token& t = tok(pos_ + k);
    if (t.kind == TokenKind::LParen) return true;
    if (t.kind != TokenKind::Word) return false;
    if (t.word == "not" || t.word == "true" || t.word == "false" || t.word == "any" || t.word == "all") return true;
    if (t.word == "the" && pos_ + k + 1 < n() && tok(pos_ + k + 1).word == "region") return true;
    return kStopWords.count(t.word) == 0;
  }

  ExprPtr expr() {
    std::size_t start = pos_;
    ExprPtr e = and_expr();
    while (is(0, "or") && can_start_primary(1)) {
      ++pos_;
      e = node(Expr::Or, start, e, and_expr());
    }
    return e;
  }
  ExprPtr and_expr() {
    std::size_t start = pos_;
    ExprPtr e = unary();
    while (is(0, "and") && can_start_primary(1)) {
      ++pos_;
      e = node(Expr::And, start, e, unary());
    }
    return e;
  }
  ExprPtr unary() {
    Nest nest(*this);
    std::size_t start = pos_;
    if (accept("not")) return node(Expr::Not, start, unary());
    return primary();
  }
  ExprPtr primary() {
    Nest nest(*this);
    std::size_t start = pos_;
    if (pos_ >= n()) fail("expected a proposition here", {"the sentence ends too early"});
    const Token& t = tok(pos_);
    if (t.kind == TokenKind::LParen) {
      ++pos_;
      ExprPtr e = expr();
      if (!is_kind(0, TokenKind::RParen)) fail("expected ')' to close the '(' at column " + std::to_string(t.column));
      ++pos_;
      return e;
    }
    if (t.kind != TokenKind::Word) fail("expected a proposition, not '" + t.text + "'");
    // LTLMoP's "the region between tree and wall": the words name the region that follows.
    if (t.word == "the" && is(1, "region")) {
      pos_ += 2;
      if (pos_ >= n() || tok(pos_).kind != TokenKind::Word || kStopWords.count(tok(pos_).word) != 0)
        fail("expected a region after 'the region'",
             {"the region <name>  /  the region between <region> and <region>  /  the region near <region>"});
      return primary();
    }
    if (kLocatives.count(t.word) != 0) return locative();
    if (accept("true")) return node(Expr::True, start);
    if (accept("false")) return node(Expr::False, start);
    if (t.word == "any" || t.word == "all") {
      ++pos_;
      if (!is_kind(0, TokenKind::Word)) fail("expected a group name after '" + t.text + "'");
      auto e = std::make_shared<Expr>();
      e->kind = t.word == "any" ? Expr::Any : Expr::All;
      e->name = tok(pos_).text;
      e->column = tok(pos_).column;
      e->length = tok(pos_).length;
      ++pos_;
      return e;
    }
    if ((t.word == "start" || t.word == "end") && is(1, "of")) {
      pos_ += 2;
      ExprPtr body = primary();
      return node(t.word == "start" ? Expr::StartOf : Expr::EndOf, start, body);
    }
    if (kStopWords.count(t.word) != 0 && t.word != "start" && t.word != "end")
      fail("expected a proposition, not the word '" + t.text + "'");
    auto e = std::make_shared<Expr>();
    e->kind = Expr::Name;
    e->name = t.text;
    e->column = t.column;
    e->length = t.length;
    ++pos_;
    return e;
  }

  // ---- locatives: `near R`, `within D of R` / `within D from R`, `between A and B` ----
  // The `and` of `between A and B` belongs to the phrase, so it is read here, before the
  // connectives see it.
  std::string locative_region(const std::string& after) {
    if (pos_ >= n() || tok(pos_).kind != TokenKind::Word || kStopWords.count(tok(pos_).word) != 0 ||
        kLocatives.count(tok(pos_).word) != 0 || tok(pos_).word == "not" || tok(pos_).word == "any" ||
        tok(pos_).word == "all" || tok(pos_).word == "true" || tok(pos_).word == "false")
      fail("expected a region of the map after '" + after + "'",
           {"near <region>  /  within <distance> of <region>  /  between <region> and <region>"});
    return tok(pos_++).text;
  }

  ExprPtr locative() {
    std::size_t start = pos_;
    const Token& head = tok(pos_++);
    decompose::Locative loc;
    if (head.word == "near") {
      loc.kind = decompose::Locative::Kind::Near;
      loc.a = locative_region("near");
    } else if (head.word == "within") {
      loc.kind = decompose::Locative::Kind::Within;
      loc.distance = distance();
      if (!accept("of") && !accept("from"))
        fail("expected 'of <region>' after 'within " + tok(pos_ - 1).text + "'",
             {"within <distance> of <region>, e.g. 'within 40 of kitchen'"});
      loc.a = locative_region("within " + tok(pos_ - 2).text + " " + tok(pos_ - 1).text);
    } else {
      loc.kind = decompose::Locative::Kind::Between;
      loc.a = locative_region("between");
      if (!accept("and"))
        fail("expected 'and <region>' after 'between " + loc.a + "'",
             {"between <region> and <region>: the region between the two"});
      loc.b = locative_region("between " + loc.a + " and");
    }
    auto e = std::make_shared<Expr>();
    e->kind = Expr::Locative;
    e->column = col_of(start);
    e->length = len_from(start);
    loc.where = s_.span(e->column, e->length);
    e->name = loc.name();
    e->locative = std::move(loc);
    return e;
  }

  // A distance in map units: a non-negative decimal number ("40", "12.5").
  double distance() {
    const std::vector<std::string> notes = {"within <distance> of <region>: a distance in map units, e.g. 'within 40 of kitchen'"};
    if (pos_ >= n() || tok(pos_).kind != TokenKind::Word) fail("expected a distance after 'within'", notes);
    const Token& t = tok(pos_);
    if (!t.text.empty() && t.text[0] == '-') fail("the distance after 'within' cannot be negative", notes);
    bool digits = false, point = false, number = true;
    for (char c : t.text) {
      if (c >= '0' && c <= '9') digits = true;
      else if (c == '.' && !point) point = true;
      else number = false;
    }
    if (!number || !digits) fail("expected a distance after 'within', not '" + t.text + "'", notes);
    double d = std::strtod(t.text.c_str(), nullptr);
    if (!std::isfinite(d) || d > 1e12) fail("the distance '" + t.text + "' is too large", notes);
    ++pos_;
    return d;
  }

  // ---- conditions: clauses joined by and/or/not ----
  bool is_subject(std::size_t k) const {
    if (is(k, "you") || is(k, "it")) return true;
    if (is(k, "the") && is(k + 1, "robot")) return true;
    return is(k, "robot") && (is(k + 1, "is") || is(k + 1, "was") || is(k + 1, "sensed") ||
                              is(k + 1, "activated") || is(k + 1, "did") || is(k + 1, "has"));
  }
  bool can_start_clause(std::size_t k) const {
    return is_subject(k) || (is(k, "start") && is(k + 1, "of")) || (is(k, "end") && is(k + 1, "of")) ||
           can_start_primary(k);
  }
  ExprPtr cond() {
    std::size_t start = pos_;
    ExprPtr e = cond_and();
    while (is(0, "or") && can_start_clause(1)) {
      ++pos_;
      e = node(Expr::Or, start, e, cond_and());
    }
    return e;
  }
  ExprPtr cond_and() {
    std::size_t start = pos_;
    ExprPtr e = cond_unary();
    while (is(0, "and") && can_start_clause(1)) {
      ++pos_;
      e = node(Expr::And, start, e, cond_unary());
    }
    return e;
  }
  ExprPtr cond_unary() {
    Nest nest(*this);
    std::size_t start = pos_;
    if (accept("not")) {
      // `not seeker and Parking` is (not seeker) and Parking, as in LTLMoP's LTL: before a bare
      // proposition `not` binds to it alone, not to the formula that follows.
      const bool edge = (is(0, "start") || is(0, "end")) && is(1, "of");
      if (!is_subject(0) && !is_kind(0, TokenKind::LParen) && !is(0, "not") && !edge)
        return node(Expr::Not, start, unary());
      return node(Expr::Not, start, cond_unary());
    }
    if (is_kind(0, TokenKind::LParen)) {
      int open = tok(pos_).column;
      ++pos_;
      ExprPtr e = cond();
      if (!is_kind(0, TokenKind::RParen)) fail("expected ')' to close the '(' at column " + std::to_string(open));
      ++pos_;
      return e;
    }
    if (is_subject(0)) return tensed();
    if (pos_ >= n()) fail("expected a condition here", {"the sentence ends too early"});
    return expr();
  }
  ExprPtr tensed() {
    std::size_t start = pos_;
    if (!accept("you") && !accept("it") && !accept("robot")) {
      accept("the");
      accept("robot");
    }
    Tense tense = Tense::Present;
    bool negated = false;
    Verb verb = Verb::Sense;
    auto verb_of = [&](const char* context) {
      if (accept("sensing") || accept("sense") || accept("sensed")) verb = Verb::Sense;
      else if (accept("activating") || accept("activate") || accept("activated")) verb = Verb::Activate;
      else if (accept("in") || accept("visited") || accept("visit") || accept_seq({"been", "in"})) verb = Verb::In;
      else
        fail(std::string("expected 'sensing', 'activating' or 'in' ") + context,
             {"a condition reads like 'you are sensing s', 'you were in r', 'you activated a'"});
    };
    if (accept("are") || accept("is")) {
      negated = accept("not");
      verb_of("after 'are'");
    } else if (accept("were") || accept("was")) {
      tense = Tense::Past;
      negated = accept("not");
      verb_of("after 'were'");
    } else if (is(0, "sensed") || is(0, "activated")) {
      tense = Tense::Past;
      verb_of("");
    } else if (accept("did")) {
      tense = Tense::Past;
      expect("not", "after 'did'");
      negated = true;
      verb_of("after 'did not'");
    } else if (is(0, "have") || is(0, "has")) {
      need_memory(pos_, "the perfect tense ('you have sensed/activated/visited ...')");
      ++pos_;
      tense = Tense::Perfect;
      negated = accept("not");
      if (accept("sensed")) verb = Verb::Sense;
      else if (accept("activated")) verb = Verb::Activate;
      else if (accept("visited") || accept_seq({"been", "in"}) || accept_seq({"gone", "to"})) verb = Verb::In;
      else fail("expected 'sensed', 'activated' or 'visited' after 'have'");
    } else {
      fail("expected a verb ('are sensing', 'were in', 'activated', 'have visited', ...)");
    }
    ExprPtr body = expr();
    auto t = std::make_shared<Expr>();
    t->kind = Expr::Tensed;
    t->tense = tense;
    t->verb = verb;
    t->a = body;
    t->column = col_of(start);
    t->length = len_from(start);
    ExprPtr e = t;
    if (negated) e = node(Expr::Not, start, e);
    return e;
  }

  // ---- requirements ----
  Requirement req() {
    std::size_t start = pos_;
    Requirement r;
    auto safety = [&](bool negate) {
      r.kind = Requirement::Safety;
      std::size_t s = pos_;
      r.expr = expr();
      if (negate) r.expr = node(Expr::Not, s, r.expr);
    };
    if (pos_ >= n()) fail("expected a requirement here", {"the sentence ends too early"});
    // "do not a and b" and "always not a and b" are (not a) and b, as LTLMoP's regexes read them and
    // as the usual precedence says; "never" and "don't" negate the whole requirement.
    if (accept("do")) {
      safety(false);
    } else if (accept("don't") || accept("dont")) {
      safety(true);
    } else if (accept("activate") || accept("sense")) {
      safety(false);
    } else if (accept("always")) {
      if (!accept("do")) accept("sense");
      safety(false);
    } else if (accept("never")) {
      if (!accept_seq({"go", "to"})) accept("visit");  // "never go to r": G(!r')
      safety(true);
    } else if (accept("visit") || accept_seq({"go", "to"})) {
      r.kind = Requirement::Visit;
      r.expr = expr();
    } else if (accept_seq({"infinitely", "often"}) || accept("repeatedly")) {
      if (!accept("do") && !accept("sense") && !accept("visit")) accept_seq({"go", "to"});
      r.kind = Requirement::Repeatedly;
      r.expr = expr();
    } else if (accept("stay")) {
      accept("there");
      r.kind = Requirement::Stay;
    } else if (is(0, "eventually")) {
      need_memory(pos_, "'eventually'");
      ++pos_;
      r = req();
      r.eventually = true;
    } else {
      fail(std::string("expected a requirement, not '") + tok(pos_).text + "'",
           {"a requirement reads like 'visit r', 'go to r', 'do a', 'always not r', 'stay there'"});
    }
    if (r.kind == Requirement::Visit && is(0, "and") && is(1, "stay")) {
      pos_ += 2;
      accept("there");
      r.kind = Requirement::VisitAndStay;
    }
    if (is(0, "at") && is(1, "least") && is(2, "once")) {
      need_memory(pos_, "'at least once'");
      pos_ += 3;
      r.at_least_once = true;
    }
    r.column = col_of(start);
    r.length = len_from(start);
    return r;
  }

  void separator() {
    bool comma = false;
    if (is_kind(0, TokenKind::Comma)) {
      ++pos_;
      comma = true;
    }
    if (!accept("then") && !comma) fail("expected 'then' or ',' after the condition");
  }

  // Optional "from now on" / "repeatedly" after a type-1 requirement.
  bool persistent_suffix() { return accept_seq({"from", "now", "on"}) || accept("repeatedly"); }

  NameRef name_here(const std::string& what) {
    if (!is_kind(0, TokenKind::Word)) fail("expected " + what);
    NameRef r{tok(pos_).text, tok(pos_).column, tok(pos_).length};
    ++pos_;
    return r;
  }

  void parse(Sentence& out) {
    if (n() == 0) fail("empty sentence");
    if (accept("group")) {
      out.form = Form::Group;
      out.name = name_here("the group's name after 'group'");
      if (!accept("is") && !accept("are")) fail("expected 'is' after the group's name", {"group <name> is <a>, <b>, <c>"});
      do {
        accept("and");
        // A locative names a region as well as a name does (`group Spots is office, between tree and wall`).
        if (pos_ < n() && tok(pos_).kind == TokenKind::Word &&
            (kLocatives.count(tok(pos_).word) != 0 || (tok(pos_).word == "the" && is(1, "region")))) {
          ExprPtr e = primary();
          out.members.push_back({e->name, e->column, e->length});
          out.member_exprs.push_back(e->kind == Expr::Locative ? e : nullptr);
        } else {
          out.members.push_back(name_here("a member of the group"));
          out.member_exprs.push_back(nullptr);
        }
      } while ((is_kind(0, TokenKind::Comma) && (++pos_, true)) || is(0, "and"));
      return;
    }
    if (is(0, "env") || is(0, "environment")) {
      ++pos_;
      out.form = Form::EnvStarts;
      if (!accept("starts") && !accept("start")) fail("expected 'starts with' after 'env'");
      expect("with", "after 'env starts'");
      out.init_with = expr();
      return;
    }
    if (((is(0, "robot") || is(0, "you")) && (is(1, "starts") || is(1, "start"))) || is(0, "starts") ||
        is(0, "start")) {
      if (!is(0, "starts") && !is(0, "start")) ++pos_;
      ++pos_;
      out.form = Form::RobotStarts;
      if (accept("in")) out.init_region = expr();
      if (accept("with")) out.init_with = expr();
      if (!out.init_region && !out.init_with) fail("expected 'in <region>' or 'with <formula>' after 'starts'");
      return;
    }
    if (accept("if") || accept("whenever")) {  // "whenever": the catalogue's instantaneous reaction
      out.cond = cond();
      separator();
      out.req = req();
      out.form = Form::IfThen;
      if (is(0, "only") && is(1, "once")) {
        need_memory(pos_, "'only once'");
        pos_ += 2;
        out.form = Form::IfThenOnlyOnce;
      }
      return;
    }
    if (is(0, "once") || is(0, "after") || is(0, "only") || is(0, "while")) {
      std::size_t first = pos_;
      need_memory(first, "'" + tok(first).text + " ...'");
      if (accept("while")) {
        out.form = Form::While;
        out.cond = cond();
        separator();
        out.req = req();
        return;
      }
      if (accept("only")) {
        if (!accept("once") && !accept("after")) fail("expected 'once' or 'after' after 'only'");
        out.form = Form::OnlyOnce;
        out.cond = cond();
        separator();
        out.req = req();
        persistent_suffix();
        return;
      }
      bool after = accept("after");
      if (!after) accept("once");
      if (after && accept_seq({"each", "time"})) {
        out.form = Form::EachTime;
      } else if (after && accept_seq({"the", "first", "time"})) {
        out.form = Form::FirstTime;
      } else {
        out.form = Form::Once;
      }
      out.cond = cond();
      separator();
      out.req = req();
      if (out.form == Form::EachTime) parse_reaction_suffix(*this, out);
      if (out.form == Form::Once) {
        if (accept("until")) {
          out.form = Form::Until;
          out.cond2 = cond();
        } else {
          persistent_suffix();
        }
      }
      return;
    }
    if (is_kind(0, TokenKind::Word) && is(1, "is") && (is(2, "set") || is(2, "toggled"))) {
      out.name = name_here("a proposition");
      ++pos_;
      if (accept("set")) {
        out.form = Form::SetReset;
        expect("on", "after 'is set'");
        out.cond = cond();
        if (!accept_seq({"and", "reset", "on"}))
          fail("expected 'and reset on <condition>'", {"<proposition> is set on <condition> and reset on <condition>"});
        out.cond2 = cond();
      } else {
        ++pos_;
        out.form = Form::Toggle;
        if (!accept("on") && !accept("when")) fail("expected 'on' after 'is toggled'");
        out.cond = cond();
      }
      return;
    }
    if (parse_mission(*this, out)) return;
    out.req = req();
    out.form = Form::Plain;
    if (out.req.eventually && is(0, "only") && is(1, "once")) {
      pos_ += 2;
      out.form = Form::EventuallyOnlyOnce;
      return;
    }
    if (accept("unless")) {
      out.form = Form::Unless;
      out.cond = cond();
    } else if (accept_seq({"if", "and", "only", "if"})) {
      out.form = Form::Iff;
      out.cond = cond();
    }
  }
};

}  // namespace

Sentence parse_sentence(const SentenceSource& source, Grammar grammar, int index) {
  return Parser(source, grammar).sentence(index);
}

std::vector<Sentence> parse_sentences(const std::vector<SentenceSource>& sources, Grammar grammar) {
  std::vector<Sentence> out;
  out.reserve(sources.size());
  for (const auto& s : sources) out.push_back(parse_sentence(s, grammar, static_cast<int>(out.size())));
  return out;
}

}  // namespace mnemo::english
