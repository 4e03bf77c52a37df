#include "io/symbolic_file.hpp"

#include <charconv>
#include <cstdio>
#include <string_view>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "diag/diagnostic.hpp"
#include "io/text_file.hpp"

namespace mnemo {

namespace {

constexpr std::string_view kMagic = "mnemo-symbolic-controller 1";

// FNV-1a, 64 bits: not against tampering, against truncation and damaged bytes, which a structural
// check could miss (a flipped digit in a node still names an earlier node).
std::uint64_t checksum(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

nlohmann::ordered_json header_of(const SymbolicController& c) {
  nlohmann::ordered_json goals = nlohmann::ordered_json::array();
  for (const SymbolicGoal& g : c.goals) {
    nlohmann::ordered_json goal = {{"y", g.y}, {"x", g.x}};
    if (!g.forced.empty()) goal["forced"] = std::vector<int>(g.forced.begin(), g.forced.end());
    if (!g.moves_down.empty()) {
      goal["moves_down"] = g.moves_down;
      goal["goal_moves"] = g.goal_moves;
    }
    goals.push_back(goal);
  }
  nlohmann::ordered_json assumptions = nlohmann::ordered_json::array();
  for (const SymbolicAssumption& a : c.assumptions)
    assumptions.push_back({{"root", a.root}, {"file", a.file}, {"line", a.line}, {"column", a.column}, {"text", a.text}});
  return {{"variables", c.variables},
          {"inputs", c.num_inputs},
          {"semantics", c.robotics ? "robotics" : "standard"},
          {"strategy", c.eager ? "eager" : "standard"},
          {"order", c.order},
          {"nodes", c.nodes.size()},
          {"z", c.z},
          {"env_init", c.env_init},
          {"sys_init", c.sys_init},
          {"env_trans", c.env_trans},
          {"sys_trans", c.sys_trans},
          {"env_liveness", c.env_liveness},
          {"sys_liveness", c.sys_liveness},
          {"goals", goals},
          {"assumptions", assumptions}};
}

class Parser {
 public:
  Parser(const std::string& text, const std::string& path) : text_(text), path_(path) {}

  SymbolicController parse() {
    split_lines();
    if (lines_.empty() || lines_[0] != kMagic)
      fail(1, 1, "not a symbolic controller file", {fmt::format("expected the first line '{}'", kMagic)});
    check_end();
    if (lines_.size() < 3) fail(2, 1, "the header line is missing");
    nlohmann::json h;
    try {
      h = nlohmann::json::parse(lines_[1]);
    } catch (const nlohmann::json::parse_error& e) {
      fail(2, static_cast<int>(e.byte), "the header is not JSON", {e.what()});
    }
    SymbolicController c;
    try {
      read_header(h, c);
    } catch (const nlohmann::json::exception& e) {
      fail(2, 1, "the header is malformed", {e.what()});
    }
    read_nodes(c);
    check_roots(c);
    return c;
  }

 private:
  [[noreturn]] void fail(std::size_t line, int column, const std::string& message, std::vector<std::string> notes = {}) {
    SourceLocation at{path_, static_cast<int>(line), column, 1, {}};
    if (line >= 1 && line <= lines_.size() && lines_[line - 1].size() < 200) at.text = std::string(lines_[line - 1]);
    throw InputError(at, message, std::move(notes));
  }

  void split_lines() {
    std::string_view rest = text_;
    while (!rest.empty()) {
      std::size_t end = rest.find('\n');
      if (end == std::string_view::npos) {
        lines_.push_back(rest);  // no final newline: the end line's check says the file is cut
        offsets_.push_back(static_cast<std::size_t>(rest.data() - text_.data()));
        break;
      }
      lines_.push_back(rest.substr(0, end));
      offsets_.push_back(static_cast<std::size_t>(rest.data() - text_.data()));
      rest.remove_prefix(end + 1);
    }
  }

  // The last line is `end <checksum>` of every byte before it, newline included.
  void check_end() {
    const std::size_t last = lines_.size();
    std::string_view end = lines_.back();
    bool newline_at_end = !text_.empty() && text_.back() == '\n';
    if (!newline_at_end || end.substr(0, 4) != "end " || end.size() != 20)
      fail(last, 1, "the file is truncated: its last line is not 'end <checksum>'");
    std::uint64_t stored = 0;
    auto [p, ec] = std::from_chars(end.data() + 4, end.data() + end.size(), stored, 16);
    if (ec != std::errc{} || p != end.data() + end.size()) fail(last, 5, "the end line's checksum is not 16 hex digits");
    if (stored != checksum(std::string_view(text_).substr(0, offsets_[last - 1])))
      fail(last, 5, "the file is damaged: its checksum does not match its contents");
  }

  static std::vector<std::uint32_t> ids(const nlohmann::json& j) { return j.get<std::vector<std::uint32_t>>(); }

  void read_header(const nlohmann::json& h, SymbolicController& c) {
    c.variables = h.at("variables").get<std::vector<std::string>>();
    c.num_inputs = h.at("inputs").get<std::size_t>();
    const std::string semantics = h.at("semantics").get<std::string>();
    if (semantics != "robotics" && semantics != "standard")
      fail(2, 1, "unknown semantics '" + semantics + "'", {"expected 'standard' or 'robotics'"});
    c.robotics = semantics == "robotics";
    // Files written before the eager strategy have no "strategy": theirs is the standard one.
    const std::string strategy = h.value("strategy", std::string("standard"));
    if (strategy != "eager" && strategy != "standard")
      fail(2, 1, "unknown strategy '" + strategy + "'", {"expected 'eager' or 'standard'"});
    c.eager = strategy == "eager";
    c.order = h.at("order").get<std::vector<int>>();
    declared_nodes_ = h.at("nodes").get<std::size_t>();
    c.z = h.at("z").get<std::uint32_t>();
    c.env_init = h.at("env_init").get<std::uint32_t>();
    c.sys_init = h.at("sys_init").get<std::uint32_t>();
    c.env_trans = ids(h.at("env_trans"));
    c.sys_trans = ids(h.at("sys_trans"));
    c.env_liveness = ids(h.at("env_liveness"));
    c.sys_liveness = ids(h.at("sys_liveness"));
    for (const auto& g : h.at("goals")) {
      SymbolicGoal goal;
      goal.y = ids(g.at("y"));
      goal.x = g.at("x").get<std::vector<std::vector<std::uint32_t>>>();
      if (g.contains("forced"))
        for (int f : g.at("forced").get<std::vector<int>>()) goal.forced.push_back(f != 0 ? 1 : 0);
      if (g.contains("moves_down")) {
        goal.moves_down = ids(g.at("moves_down"));
        goal.goal_moves = ids(g.at("goal_moves"));
      }
      c.goals.push_back(std::move(goal));
    }
    for (const auto& a : h.at("assumptions"))
      c.assumptions.push_back({a.at("root").get<std::uint32_t>(), a.at("file").get<std::string>(),
                               a.at("line").get<int>(), a.at("column").get<int>(), a.at("text").get<std::string>()});
    // The shapes a run relies on.
    const std::size_t n = c.variables.size();
    if (c.num_inputs > n) fail(2, 1, "the header has more inputs than variables");
    std::vector<char> seen(n, 0);
    bool permutation = c.order.size() == n;
    for (int p : c.order) {
      if (p < 0 || static_cast<std::size_t>(p) >= n || seen[static_cast<std::size_t>(p)]) permutation = false;
      else seen[static_cast<std::size_t>(p)] = 1;
    }
    if (!permutation) fail(2, 1, "the header's order is not a permutation of the variables");
    if (c.env_liveness.empty() || c.sys_liveness.empty()) fail(2, 1, "the header has an empty liveness list");
    if (c.goals.size() != c.sys_liveness.size()) fail(2, 1, "the header has not one goal strategy per system liveness");
    for (const SymbolicGoal& g : c.goals) {
      if (g.y.empty() || g.x.size() != g.y.size() - 1)
        fail(2, 1, "a goal strategy's layers do not fit (x needs one layer fewer than y, y at least one)");
      if (!g.forced.empty() && g.forced.size() != g.x.size()) fail(2, 1, "a goal strategy's 'forced' has not one entry per layer");
      if (!g.moves_down.empty() && (g.moves_down.size() != g.x.size() || g.goal_moves.size() != g.x.size()))
        fail(2, 1, "a goal strategy's 'moves_down' or 'goal_moves' has not one entry per layer");
      for (const auto& layer : g.x)
        if (layer.size() != c.env_liveness.size()) fail(2, 1, "a goal strategy's layer has not one set per environment liveness");
    }
  }

  void read_nodes(SymbolicController& c) {
    if (lines_.size() != declared_nodes_ + 3)
      fail(lines_.size(), 1,
           fmt::format("the header declares {} nodes but the file has {} node lines", declared_nodes_,
                       lines_.size() < 3 ? 0 : lines_.size() - 3));
    const int num_bdd_vars = 2 * static_cast<int>(c.variables.size());
    c.nodes.reserve(declared_nodes_);
    for (std::size_t k = 0; k < declared_nodes_; ++k) {
      const std::size_t line = k + 3;
      std::string_view s = lines_[line - 1];
      const char* p = s.data();
      const char* end = s.data() + s.size();
      long long values[3];
      for (int f = 0; f < 3; ++f) {
        if (f > 0) {
          if (p == end || *p != ' ') fail(line, static_cast<int>(p - s.data()) + 1, "expected 'var low high'");
          ++p;
        }
        auto [q, ec] = std::from_chars(p, end, values[f]);
        if (ec != std::errc{}) fail(line, static_cast<int>(p - s.data()) + 1, "expected a number");
        p = q;
      }
      if (p != end) fail(line, static_cast<int>(p - s.data()) + 1, "expected the end of the line after 'var low high'");
      if (values[0] < 0 || values[0] >= num_bdd_vars)
        fail(line, 1, fmt::format("variable {} out of range (0 to {})", values[0], num_bdd_vars - 1));
      const auto own = static_cast<long long>(k + 2);
      for (int f = 1; f < 3; ++f)
        if (values[f] < 0 || values[f] >= own) fail(line, 1, fmt::format("a child {} is not an earlier node (below {})", values[f], own));
      c.nodes.push_back({static_cast<int>(values[0]), static_cast<std::uint32_t>(values[1]), static_cast<std::uint32_t>(values[2])});
    }
  }

  void check_roots(const SymbolicController& c) {
    const std::size_t limit = c.nodes.size() + 2;
    auto check = [&](std::uint32_t id) {
      if (id >= limit) fail(2, 1, fmt::format("the header names node {}, past the table's {} nodes", id, limit));
    };
    for (std::uint32_t id : {c.z, c.env_init, c.sys_init}) check(id);
    for (const auto* list : {&c.env_trans, &c.sys_trans, &c.env_liveness, &c.sys_liveness})
      for (std::uint32_t id : *list) check(id);
    for (const SymbolicGoal& g : c.goals) {
      for (std::uint32_t id : g.y) check(id);
      for (std::uint32_t id : g.moves_down) check(id);
      for (std::uint32_t id : g.goal_moves) check(id);
      for (const auto& layer : g.x)
        for (std::uint32_t id : layer) check(id);
    }
    for (const SymbolicAssumption& a : c.assumptions) check(a.root);
  }

  std::string_view text_;
  const std::string& path_;
  std::vector<std::string_view> lines_;
  std::vector<std::size_t> offsets_;
  std::size_t declared_nodes_ = 0;
};

}  // namespace

std::string write_symbolic_file(const SymbolicController& c) {
  std::string out;
  out.reserve(64 + c.nodes.size() * 16);
  out += kMagic;
  out += '\n';
  out += header_of(c).dump();
  out += '\n';
  char buf[64];
  for (const SymbolicNode& n : c.nodes) {
    int len = std::snprintf(buf, sizeof buf, "%d %u %u\n", n.var, n.low, n.high);
    out.append(buf, static_cast<std::size_t>(len));
  }
  out += fmt::format("end {:016x}\n", checksum(out));
  return out;
}

SymbolicController parse_symbolic_file(const std::string& text, const std::string& path) {
  return Parser(text, path).parse();
}

SymbolicController read_symbolic_file(const std::string& path) { return parse_symbolic_file(read_text_file(path), path); }

bool looks_symbolic(const std::string& text) { return std::string_view(text).substr(0, kMagic.size()) == kMagic; }

}  // namespace mnemo
