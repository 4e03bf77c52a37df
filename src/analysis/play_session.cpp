#include "analysis/play_session.hpp"

#include <algorithm>
#include <istream>
#include <ostream>

#include "diag/diagnostic.hpp"

namespace mnemo::analysis {

std::vector<std::string> move_words(const std::string& line) {
  std::vector<std::string> out;
  std::string word;
  for (char c : line + " ") {
    if (c == ' ' || c == '\t' || c == ',' || c == '\r') {
      if (!word.empty() && word != "-") out.push_back(word);
      word.clear();
    } else {
      word += c;
    }
  }
  return out;
}

std::string join_words(const std::vector<std::string>& items, const std::string& none) {
  if (items.empty()) return none;
  std::string out;
  for (std::size_t k = 0; k < items.size(); ++k) out += (k == 0 ? "" : k + 1 == items.size() ? " and " : ", ") + items[k];
  return out;
}

std::string unknown_name(const std::string& kind, const std::string& name, const std::vector<std::string>& known) {
  std::string out = "unknown " + kind + " '" + name + "'";
  const std::string near = closest_name(name, known);
  if (!near.empty()) out += " (did you mean '" + near + "'?)";
  return out;
}

PlayWords::PlayWords(const Problem& problem) : p_(problem) {
  for (int k : p_.spec.outputs())
    if (std::find(p_.region_bits.begin(), p_.region_bits.end(), k) == p_.region_bits.end() && !is_memory(k))
      actions_.push_back(k);
}

bool PlayWords::is_memory(int var) const {
  return std::any_of(p_.memories.begin(), p_.memories.end(), [&](const Problem::Memory& m) { return m.var == var; });
}

std::vector<std::string> PlayWords::sensors_on(const std::vector<bool>& v) const {
  std::vector<std::string> out;
  for (int k : p_.spec.inputs())
    if (v[static_cast<std::size_t>(k)]) out.push_back(p_.spec.variables[static_cast<std::size_t>(k)].name);
  return out;
}

std::vector<std::string> PlayWords::actions_on(const std::vector<bool>& v) const {
  std::vector<std::string> out;
  for (int k : actions_)
    if (v[static_cast<std::size_t>(k)]) out.push_back(p_.spec.variables[static_cast<std::size_t>(k)].name);
  return out;
}

std::vector<std::string> PlayWords::memories_on(const std::vector<bool>& v) const {
  std::vector<std::string> out;
  for (const auto& m : p_.memories)
    if (v[static_cast<std::size_t>(m.var)])
      out.push_back(p_.spec.variables[static_cast<std::size_t>(m.var)].name + " (" + m.remembers + ")");
  return out;
}

std::string PlayWords::region(const std::vector<bool>& v) const {
  if (!has_regions()) return "";
  const std::string r = p_.region_of(v);
  return r.empty() ? "no region" : r;
}

std::string PlayWords::robot(const std::vector<bool>& v) const {
  std::string out = has_regions() ? "the robot is in " + region(v) + "; actions on: " : "outputs on: ";
  out += join_words(actions_on(v));
  if (!p_.memories.empty()) out += "; memory on: " + join_words(memories_on(v));
  return out;
}

std::string PlayWords::sentence(const Requirement& r, bool located) const {
  std::string text = r.where.text;
  if (r.origin >= 0 && r.origin < p_.num_sentences()) text = p_.sentences[static_cast<std::size_t>(r.origin)].text;
  if (text.empty()) text = to_infix(r.formula, p_.spec.names());
  const SourceLocation& w = r.origin >= 0 && r.origin < p_.num_sentences() ? p_.sentences[static_cast<std::size_t>(r.origin)].where : r.where;
  if (w.line <= 0) return text;
  if (located && !w.file.empty()) return w.file + ":" + std::to_string(w.line) + ": " + text;
  return "line " + std::to_string(w.line) + ": " + text;
}

PlayOutcome play_session(Game& game, std::istream& in, std::ostream& out, const SessionOptions& options) {
  bool going = game.begin(out);
  std::string line;
  while (going) {
    if (game.outcome().valuations.size() > options.max_steps) {  // the start and max_steps moves
      game.stop(out);
      break;
    }
    out << game.prompt() << std::flush;
    if (!std::getline(in, line)) {
      out << "\n(end of input)\n" << std::flush;
      break;
    }
    if (options.echo) out << line << '\n';
    const std::vector<std::string> words = move_words(line);
    if (words.size() == 1 && words[0] == "quit") {
      game.quit();
      break;
    }
    if (words.size() == 1 && words[0] == "help") {
      game.help(out);
      continue;
    }
    going = game.move(words, out);
    out << std::flush;
  }
  out << std::flush;
  return game.outcome();
}

}  // namespace mnemo::analysis
