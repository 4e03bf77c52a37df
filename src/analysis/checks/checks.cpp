#include "analysis/checks/checks.hpp"

#include <algorithm>

namespace mnemo::analysis {

const std::vector<CheckInfo>& all_checks() {
  // One line per check, added by the file that implements it.
  static const std::vector<CheckInfo> checks = {
  };
  return checks;
}

std::vector<Finding> run_checks(const Problem& problem) {
  std::vector<Finding> all;
  for (const CheckInfo& c : all_checks()) {
    std::vector<Finding> found = c.run(problem);
    std::stable_sort(found.begin(), found.end(), [](const Finding& a, const Finding& b) {
      return a.diagnostic.where.line < b.diagnostic.where.line;
    });
    all.insert(all.end(), found.begin(), found.end());
  }
  return all;
}

}  // namespace mnemo::analysis
