#include "io/slugsin.hpp"

#include <cctype>
#include <charconv>
#include <map>
#include <optional>
#include <unordered_map>

#include "io/text_file.hpp"

namespace mnemo {

namespace {

enum class Section { None, Input, Output, Formula };

struct Token {
  std::string text;
  int column;  // 1-based
};

std::vector<Token> tokenize(const std::string& line) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i >= line.size()) break;
    std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    out.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
  }
  return out;
}

bool is_operator_token(const std::string& t) {
  return t == "!" || t == "&" || t == "|" || t == "^" || t == "$" || t == "?" || t == "0" || t == "1";
}

std::optional<int> parse_count(const std::string& t) {
  int value = 0;
  auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (ec != std::errc() || ptr != t.data() + t.size() || value < 0) return std::nullopt;
  return value;
}

class Parser {
 public:
  Parser(const std::string& file, Gr1Spec& spec) : file_(file), spec_(spec) {}

  void parse(const std::string& text) {
    int line_no = 0;
    std::size_t pos = 0;
    while (pos <= text.size()) {
      std::size_t end = text.find('\n', pos);
      if (end == std::string::npos) end = text.size();
      std::string line = text.substr(pos, end - pos);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      ++line_no;
      parse_line(line, line_no);
      if (end == text.size()) break;
      pos = end + 1;
    }
    if (!seen_input_ || !seen_output_) {
      throw InputError(SourceLocation::whole_file(file_),
                       std::string("missing section ") + (seen_input_ ? "[OUTPUT]" : "[INPUT]"),
                       {"a slugsin file declares its propositions in [INPUT] and [OUTPUT] (either may be empty)"});
    }
  }

 private:
  SourceLocation at(int line, int column, int length, const std::string& text) const {
    return SourceLocation{file_, line, column, std::max(1, length), text};
  }

  void parse_line(const std::string& line, int line_no) {
    std::string t = trim(line);
    if (t.empty() || t[0] == '#') return;
    if (t[0] == '[') {
      parse_header(t, line, line_no);
      return;
    }
    switch (section_) {
      case Section::None:
        throw InputError(at(line_no, 1 + static_cast<int>(line.find(t[0])), static_cast<int>(t.size()), line),
                         "text before the first section header",
                         {"expected a section header such as [INPUT]"});
      case Section::Input:
      case Section::Output: declare(t, line, line_no); return;
      case Section::Formula: {
        Formula f = parse_formula(line, line_no);
        spec_[part_].push_back(Requirement{f, at(line_no, 0, 1, line), -1});
        return;
      }
    }
  }

  void parse_header(const std::string& t, const std::string& line, int line_no) {
    static const std::map<std::string, Part> parts = {
        {"[ENV_INIT]", Part::EnvInit},         {"[SYS_INIT]", Part::SysInit},
        {"[ENV_TRANS]", Part::EnvTrans},       {"[SYS_TRANS]", Part::SysTrans},
        {"[ENV_LIVENESS]", Part::EnvLiveness}, {"[SYS_LIVENESS]", Part::SysLiveness}};
    int column = 1 + static_cast<int>(line.find('['));
    if (t == "[INPUT]") {
      section_ = Section::Input;
      seen_input_ = true;
    } else if (t == "[OUTPUT]") {
      section_ = Section::Output;
      seen_output_ = true;
    } else if (auto it = parts.find(t); it != parts.end()) {
      section_ = Section::Formula;
      part_ = it->second;
    } else {
      throw InputError(at(line_no, column, static_cast<int>(t.size()), line), "unknown section " + t,
                       {"expected one of [INPUT] [OUTPUT] [ENV_INIT] [SYS_INIT] [ENV_TRANS] [SYS_TRANS] "
                        "[ENV_LIVENESS] [SYS_LIVENESS]"});
    }
  }

  void declare(const std::string& name, const std::string& line, int line_no) {
    int column = 1 + static_cast<int>(line.find(name[0]));
    auto here = at(line_no, column, static_cast<int>(name.size()), line);
    for (char c : name)
      if (std::isspace(static_cast<unsigned char>(c)))
        throw InputError(here, "a proposition name may not contain spaces", {"declare one proposition a line"});
    if (is_operator_token(name) || name.back() == '\'')
      throw InputError(here, "'" + name + "' cannot be a proposition name",
                       {"names may not be an operator (! & | ^ $ ? 0 1) or end in a prime"});
    if (spec_.find(name)) throw InputError(here, "proposition '" + name + "' is declared twice");
    spec_.add_variable(name, section_ == Section::Input ? Owner::Env : Owner::Sys);
    index_[name] = -1;  // names change index when an input follows outputs; resolved lazily
  }

  int lookup(const std::string& name) {
    if (!indices_valid_) {
      index_.clear();
      for (int i = 0; i < spec_.num_vars(); ++i) index_[spec_.variables[static_cast<std::size_t>(i)].name] = i;
      indices_valid_ = true;
    }
    auto it = index_.find(name);
    return it == index_.end() ? -1 : it->second;
  }

  // Prefix formulas with an explicit stack: generated specifications nest thousands deep.
  Formula parse_formula(const std::string& line, int line_no) {
    indices_valid_ = indices_valid_ && section_ == Section::Formula;
    struct Frame {
      enum Kind { Not, Binary, Buffer } kind;
      Op op = Op::And;
      int needed = 0;
      std::vector<Formula> items;
    };
    std::vector<Frame> stack;
    std::vector<Token> tokens = tokenize(line);
    std::optional<Formula> result;
    std::size_t i = 0;
    auto fail = [&](const Token& tok, const std::string& msg, std::vector<std::string> notes = {}) {
      throw InputError(at(line_no, tok.column, static_cast<int>(tok.text.size()), line), msg, std::move(notes));
    };

    auto deliver = [&](Formula f) {
      while (true) {
        if (stack.empty()) {
          result = std::move(f);
          return;
        }
        Frame& top = stack.back();
        top.items.push_back(std::move(f));
        if (static_cast<int>(top.items.size()) < top.needed) return;
        switch (top.kind) {
          case Frame::Not: f = f_not(top.items[0]); break;
          case Frame::Binary:
            f = top.op == Op::And  ? f_and(top.items[0], top.items[1])
                : top.op == Op::Or ? f_or(top.items[0], top.items[1])
                                   : f_xor(top.items[0], top.items[1]);
            break;
          case Frame::Buffer: f = top.items.back(); break;
        }
        stack.pop_back();
      }
    };

    for (; i < tokens.size(); ++i) {
      const Token& tok = tokens[i];
      if (result) fail(tok, "stray token '" + tok.text + "' after a complete formula",
                       {"each line holds one formula in prefix notation"});
      const std::string& t = tok.text;
      if (t == "!") {
        stack.push_back({Frame::Not, Op::Not, 1, {}});
      } else if (t == "&" || t == "|" || t == "^") {
        stack.push_back({Frame::Binary, t == "&" ? Op::And : t == "|" ? Op::Or : Op::Xor, 2, {}});
      } else if (t == "$") {
        if (i + 1 >= tokens.size()) fail(tok, "'$' needs a count", {"expected '$ N f1 ... fN'"});
        auto n = parse_count(tokens[i + 1].text);
        if (!n || *n == 0) fail(tokens[i + 1], "'$' needs a positive count, not '" + tokens[i + 1].text + "'");
        ++i;
        stack.push_back({Frame::Buffer, Op::And, *n, {}});
      } else if (t == "?") {
        if (i + 1 >= tokens.size()) fail(tok, "'?' needs an index", {"expected '? i' inside '$ N ...'"});
        auto n = parse_count(tokens[i + 1].text);
        if (!n) fail(tokens[i + 1], "'?' needs an index, not '" + tokens[i + 1].text + "'");
        const Frame* buffer = nullptr;
        for (auto it = stack.rbegin(); it != stack.rend(); ++it)
          if (it->kind == Frame::Buffer) {
            buffer = &*it;
            break;
          }
        if (!buffer) fail(tok, "'? " + tokens[i + 1].text + "' outside of a '$' buffer");
        if (*n >= static_cast<int>(buffer->items.size()))
          fail(tokens[i + 1], "'? " + tokens[i + 1].text + "' refers to buffer element " +
                                  tokens[i + 1].text + ", but only " + std::to_string(buffer->items.size()) +
                                  " are defined so far");
        ++i;
        deliver(buffer->items[static_cast<std::size_t>(*n)]);
      } else if (t == "0" || t == "1") {
        deliver(f_const(t == "1"));
      } else {
        bool primed = t.back() == '\'';
        std::string name = primed ? t.substr(0, t.size() - 1) : t;
        int v = lookup(name);
        if (v < 0) {
          std::vector<std::string> notes;
          std::string near = closest_name(name, spec_.names());
          if (!near.empty()) notes.push_back("did you mean '" + near + "'?");
          else notes.push_back("propositions are declared in [INPUT] and [OUTPUT]");
          fail(tok, "unknown proposition '" + name + "'", notes);
        }
        const Variable& var = spec_.variables[static_cast<std::size_t>(v)];
        if (!part_allows(part_, var.owner, primed)) {
          fail(tok,
               std::string(primed ? "primed " : "") + (var.owner == Owner::Env ? "input" : "output") + " '" +
                   name + "' may not appear in [" + section_name(part_) + "]",
               {std::string("[") + section_name(part_) + "] may read " +
                (part_ == Part::EnvInit   ? "unprimed inputs only"
                 : part_ == Part::SysInit ? "unprimed inputs and outputs only"
                                          : "unprimed propositions and primed inputs only")});
        }
        deliver(f_atom(v, primed));
      }
    }
    if (!result) {
      int missing = 0;
      for (const Frame& f : stack) missing += f.needed - static_cast<int>(f.items.size());
      Token end{"", static_cast<int>(line.size()) + 1};
      fail(end, "formula ends too early: " + std::to_string(missing) + " more operand" +
                    (missing == 1 ? "" : "s") + " expected",
           {"formulas are in prefix notation: '& a b', '! a', '$ 2 a ? 0'"});
    }
    return *result;
  }

  std::string file_;
  Gr1Spec& spec_;
  Section section_ = Section::None;
  Part part_ = Part::EnvInit;
  bool seen_input_ = false, seen_output_ = false;
  std::unordered_map<std::string, int> index_;
  bool indices_valid_ = false;
};

}  // namespace

Gr1Spec parse_slugsin(const std::string& text, const std::string& file) {
  Gr1Spec spec;
  Parser(file, spec).parse(text);
  return spec;
}

Gr1Spec read_slugsin(const std::string& path) { return parse_slugsin(read_text_file(path), path); }

std::string write_slugsin(const Gr1Spec& spec) {
  std::vector<std::string> names = spec.names();
  std::string out = "[INPUT]\n";
  for (int v : spec.inputs()) out += names[static_cast<std::size_t>(v)] + "\n";
  out += "\n[OUTPUT]\n";
  for (int v : spec.outputs()) out += names[static_cast<std::size_t>(v)] + "\n";
  for (Part p : kAllParts) {
    if (spec[p].empty()) continue;
    out += std::string("\n[") + section_name(p) + "]\n";
    std::string last_origin;
    for (const Requirement& r : spec[p]) {
      if (!r.where.file.empty() && r.where.line > 0) {
        std::string origin = "# " + r.where.file + ":" + std::to_string(r.where.line) +
                             (r.where.text.empty() ? "" : ": " + trim(r.where.text));
        if (origin != last_origin) out += origin + "\n";
        last_origin = origin;
      }
      out += to_prefix(r.formula, names) + "\n";
    }
  }
  return out;
}

}  // namespace mnemo
