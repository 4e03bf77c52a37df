#include "analysis/checks/unused_proposition.hpp"

#include "analysis/checks/support.hpp"

namespace mnemo::analysis {

namespace {

std::vector<bool> mentioned(const Problem& problem) {
  std::vector<bool> used(static_cast<std::size_t>(problem.spec.num_vars()), false);
  for (const auto& part : problem.spec.parts)
    for (const Requirement& r : part)
      if (r.origin >= 0) for_each_atom(r.formula, [&](int var, bool) { used[static_cast<std::size_t>(var)] = true; });
  return used;
}

// What the one that is left out means for the controller, and what to do.
std::vector<std::string> notes_for(const std::string& kind, const std::string& name) {
  if (kind == "sensor" || kind == "input")
    return {"no sentence reads " + name + ", so the robot ignores it: nothing it senses changes what it does",
            kind == "sensor" ? "use it in a sentence, or disable it ('" + name + ", 0') if the task does not need it"
                             : "use it in a requirement, or remove it from [INPUT]"};
  if (kind == "action" || kind == "output")
    return {"no sentence requires or forbids " + name + ", so the controller may switch it on and off as it pleases",
            kind == "action" ? "say when the robot should do it, or disable it ('" + name + ", 0')"
                             : "use it in a requirement, or remove it from [OUTPUT]"};
  return {"no sentence mentions " + name + ", so the controller may set it as it pleases",
          "use it in a sentence, or remove it from Customs:"};
}

}  // namespace

std::vector<int> unused_propositions(const Problem& problem) {
  const std::vector<bool> used = mentioned(problem);
  std::vector<int> out;
  for (const auto& d : problem.declarations)
    if (!used[static_cast<std::size_t>(d.var)]) out.push_back(d.var);
  return out;
}

std::vector<Finding> check_unused_proposition(const Problem& problem) {
  const std::vector<bool> used = mentioned(problem);
  std::vector<Finding> out;
  for (const auto& d : problem.declarations) {
    if (used[static_cast<std::size_t>(d.var)]) continue;
    const std::string& name = problem.spec.variables[static_cast<std::size_t>(d.var)].name;
    const bool read = d.kind == "sensor" || d.kind == "input";
    const bool done = d.kind == "action" || d.kind == "output";
    std::string message = d.kind + " '" + name + "' is " +
                          (read ? "never read by any sentence"
                                : done ? "never required or forbidden by any sentence" : "never used by any sentence");
    out.push_back(warning(kUnusedProposition, d.where, std::move(message), notes_for(d.kind, name)));
  }
  return out;
}

}  // namespace mnemo::analysis
