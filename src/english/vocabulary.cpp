#include "english/vocabulary.hpp"

#include <cctype>

namespace mnemo::english {

int Vocabulary::add(const std::string& name, PropKind kind) {
  int var = static_cast<int>(props_.size());
  props_.push_back({name, kind});
  index_.emplace(name, var);
  if (kind == PropKind::Stay) stay_ = var;
  return var;
}

int Vocabulary::add_memory(const std::string& stem) {
  // Legal in slugsin, JTLV's .smv and LTLMoP's .aut alike: letters, digits and underscores.
  std::string base;
  for (char c : stem) base += (std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_') ? c : '_';
  std::string name = base;
  for (int k = 2; index_.count(name) != 0 || groups.count(name) != 0; ++k) name = base + "_" + std::to_string(k);
  return add(name, PropKind::Memory);
}

std::vector<std::string> Vocabulary::names() const {
  std::vector<std::string> out;
  out.reserve(props_.size());
  for (const auto& p : props_) out.push_back(p.name);
  return out;
}

int Vocabulary::find(const std::string& name) const {
  auto it = index_.find(name);
  return it == index_.end() ? -1 : it->second;
}

}  // namespace mnemo::english
