#include "english/fast_slow.hpp"

#include <unordered_map>

#include "formula/substitution.hpp"

namespace mnemo::english {

std::string action_completion_name(const std::string& action) { return action + "_ac"; }

std::string region_completion_name(const std::string& region_variable) {
  if (region_variable.rfind("bit", 0) == 0) return "s" + region_variable;  // LTLMoP's sbitK
  return region_variable + "_rc";
}

std::vector<std::string> region_variable_names(const ltlmop::RegionMap& pieces, ltlmop::RegionCoding coding,
                                               const std::vector<std::string>& taken) {
  Gr1Spec scratch;
  for (const auto& name : taken) scratch.add_variable(name, Owner::Sys);
  ltlmop::RegionEncoding probe(pieces, scratch, coding);
  std::vector<std::string> names;
  for (int v : probe.bit_vars()) names.push_back(scratch.variables[static_cast<std::size_t>(v)].name);
  return names;
}

FastSlowEncoding::FastSlowEncoding(const ltlmop::RegionEncoding& encoding, FastSlowVariables vars,
                                   SourceLocation option_where)
    : encoding_(encoding), vars_(std::move(vars)), where_(std::move(option_where)) {}

Formula FastSlowEncoding::done(const Formula& f) const {
  std::unordered_map<int, int> completion;
  for (std::size_t k = 0; k < vars_.region_done.size(); ++k) completion[encoding_.bit_vars()[k]] = vars_.region_done[k];
  AtomSubstitution read_done([&](int var, bool primed) {
    auto it = completion.find(var);
    return f_atom(it == completion.end() ? var : it->second, primed);
  });
  return read_done(f);
}

int FastSlowEncoding::completion_of(int action) const {
  for (auto [a, done] : vars_.action_done)
    if (a == action) return done;
  return -1;
}

Formula FastSlowEncoding::stay() const {
  std::vector<Formula> same;
  for (std::size_t k = 0; k < vars_.region_done.size(); ++k)
    same.push_back(f_iff(f_atom(encoding_.bit_vars()[k], true), f_atom(vars_.region_done[k], true)));
  return f_and(same);
}

void FastSlowEncoding::add_requirements(Gr1Spec& spec) const {
  const int k = static_cast<int>(encoding_.region_names().size());
  auto heading = [&](int i, bool primed) { return encoding_.in_region(i, primed); };
  auto in = [&](int i, bool primed) { return done(encoding_.in_region(i, primed)); };
  const SourceLocation map_file = SourceLocation::whole_file(encoding_.map_path());

  // Where the robot is: a valid code, changed only by the move it was sent on.
  spec[Part::EnvInit].push_back({done(encoding_.valid_code(false)), map_file, -1});
  std::vector<Formula> move_ends;
  for (int i = 0; i < k; ++i) {
    spec[Part::EnvTrans].push_back({f_implies(f_and(in(i, false), heading(i, false)), in(i, true)), encoding_.where(i), -1});
    for (int j : encoding_.neighbours(i))
      spec[Part::EnvTrans].push_back(
          {f_implies(f_and(in(i, false), heading(j, false)), f_or(in(i, true), in(j, true))), encoding_.where(i), -1});
    move_ends.push_back(f_and(heading(i, false), f_or(in(i, true), f_not(heading(i, true)))));
  }
  spec[Part::EnvTrans].push_back({done(encoding_.valid_code(true)), map_file, -1});
  spec[Part::EnvLiveness].push_back({f_or(move_ends), map_file, -1});

  // Each action's completion follows its command, and comes unless the command changes.
  for (auto [a, ac] : vars_.action_done) {
    const Formula on = f_atom(a), done_now = f_atom(ac), done_next = f_atom(ac, true);
    spec[Part::EnvTrans].push_back({f_implies(f_and(done_now, on), done_next), where_, -1});
    spec[Part::EnvTrans].push_back({f_implies(f_and(f_not(done_now), f_not(on)), f_not(done_next)), where_, -1});
    spec[Part::EnvLiveness].push_back(
        {f_or({f_and(on, done_next), f_and(f_not(on), f_not(done_next)), f_xor(on, f_atom(a, true))}), where_, -1});
  }

  // The robot heads from where it is, and only to a neighbour of where it is.
  std::vector<Formula> same;
  for (std::size_t b = 0; b < vars_.region_done.size(); ++b)
    same.push_back(f_iff(f_atom(encoding_.bit_vars()[b]), f_atom(vars_.region_done[b])));
  spec[Part::SysInit].push_back({f_and(same), map_file, -1});
  for (int i = 0; i < k; ++i) {
    std::vector<Formula> next{heading(i, true)};
    for (int j : encoding_.neighbours(i)) next.push_back(heading(j, true));
    spec[Part::SysTrans].push_back({f_implies(in(i, true), f_or(next)), encoding_.where(i), -1});
  }
  encoding_.add_valid_codes(spec);
}

}  // namespace mnemo::english
