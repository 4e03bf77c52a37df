#include "english/memory.hpp"

#include <stdexcept>

namespace mnemo::english {

namespace {

bool reads(const Formula& f, const Vocabulary& v, PropKind kind) {
  bool found = false;
  for_each_atom(f, [&](int var, bool) { found = found || v[var].kind == kind; });
  return found;
}

}  // namespace

const MemoryProposition& MemoryRegistry::get(Vocabulary& vocabulary, const std::string& stem, const Formula& set,
                                             const Formula& reset, const std::string& remembers, int sentence,
                                             bool& created) {
  auto names = vocabulary.names();
  std::string key = to_prefix(set, names) + " / " + to_prefix(reset, names);
  for (std::size_t i = 0; i < keys_.size(); ++i)
    if (keys_[i] == key) {
      created = false;
      return memories_[i];
    }
  created = true;
  MemoryProposition m;
  m.var = vocabulary.add_memory(stem);
  m.name = vocabulary[m.var].name;
  m.remembers = remembers;
  m.set = set;
  m.reset = reset;
  m.sentence = sentence;
  m.stay = reads(set, vocabulary, PropKind::Sensor) && !reads(set, vocabulary, PropKind::Region);
  keys_.push_back(std::move(key));
  memories_.push_back(std::move(m));
  return memories_.back();
}

int MemoryRegistry::reserve(Vocabulary& vocabulary, const std::string& name, const std::string& remembers,
                            int sentence) {
  MemoryProposition m;
  m.var = vocabulary.add_memory(name);
  m.name = vocabulary[m.var].name;
  m.remembers = remembers;
  m.sentence = sentence;
  keys_.push_back("reserved " + m.name);  // a key no setting has: never shared
  memories_.push_back(std::move(m));
  return memories_.back().var;
}

const MemoryProposition& MemoryRegistry::define(int var, const Formula& set, const Formula& reset,
                                                const Vocabulary& vocabulary, const Formula& stay_when) {
  for (auto& m : memories_)
    if (m.var == var) {
      m.set = set;
      m.reset = reset;
      m.stay_when = stay_when;
      m.stay = stay_when ? stay_when->op != Op::False
                         : reads(set, vocabulary, PropKind::Sensor) && !reads(set, vocabulary, PropKind::Region);
      return m;
    }
  throw std::logic_error("define: no reserved memory " + std::to_string(var));
}

std::vector<MemoryRequirement> MemoryRegistry::definition(const MemoryProposition& m, const Vocabulary& vocabulary,
                                                          bool stay_there) {
  Formula now = f_atom(m.var), next = f_atom(m.var, true);
  std::vector<MemoryRequirement> out;
  out.push_back({Part::SysInit, f_not(now)});
  Formula kept = f_or(m.set, now);
  if (m.reset->op != Op::False) kept = f_and(kept, f_not(m.reset));
  // reset = !set: the memory is a function of the step, (set | m) & set = set (counters' bits)
  if (m.reset->op == Op::Not && m.reset->lhs == m.set) kept = m.set;
  out.push_back({Part::SysTrans, f_iff(next, kept)});
  if (stay_there && m.stay) {
    // When the memory turns true: the paper's (!m & X phi_set), and not reset at once by a sensor
    // (type 4's reset by X phi_2). A reset by the robot's own arrival stays out of the trigger, as in
    // the paper's formula for type *4, so that the stay never depends on where the robot goes.
    Formula turns_true = f_and(f_not(now), m.set);
    if (m.reset->op != Op::False && !reads(m.reset, vocabulary, PropKind::Region))
      turns_true = f_and(turns_true, f_not(m.reset));
    if (m.stay_when) turns_true = m.stay_when;
    out.push_back({Part::SysTrans, f_implies(turns_true, f_atom(vocabulary.stay()))});
  }
  return out;
}

}  // namespace mnemo::english
