// Random GR(1) specifications for differential testing: inputs x0.., outputs y0.., and for every part
// a random number of random formulas over exactly the propositions slugs lets that part read
// (gr1/spec.hpp part_allows). The mix of operators and list lengths is tuned so that roughly half of
// the specifications are realizable (see tests/explicit/test_random_spec.cpp).
#include <utility>

#include "explicit/explicit.hpp"

namespace mnemo {

namespace {

struct Generator {
  std::mt19937_64& rng;
  std::vector<std::pair<int, bool>> atoms;  // (variable, primed) the part may read

  int below(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); }

  Formula leaf() {
    if (atoms.empty() || below(12) == 0) return f_const(below(2) == 1);
    auto [var, primed] = atoms[static_cast<std::size_t>(below(static_cast<int>(atoms.size())))];
    Formula a = f_atom(var, primed);
    return below(2) ? f_not(a) : a;
  }

  Formula formula(int depth) {
    if (depth <= 0 || below(3) == 0) return leaf();
    switch (below(6)) {
      case 0: return f_not(formula(depth - 1));
      case 1:
      case 2: return f_or(formula(depth - 1), formula(depth - 1));
      case 3: return f_and(formula(depth - 1), formula(depth - 1));
      case 4: return f_implies(formula(depth - 1), formula(depth - 1));
      default: return below(2) ? f_iff(formula(depth - 1), formula(depth - 1)) : f_xor(formula(depth - 1), formula(depth - 1));
    }
  }
};

}  // namespace

Gr1Spec random_spec(std::mt19937_64& rng, const RandomSpecShape& shape) {
  Gr1Spec spec;
  auto name = [](char prefix, int i) {
    std::string r(1, prefix);
    r += std::to_string(i);
    return r;
  };
  for (int i = 0; i < shape.inputs; ++i) spec.add_variable(name('x', i), Owner::Env);
  for (int i = 0; i < shape.outputs; ++i) spec.add_variable(name('y', i), Owner::Sys);
  int line = 0;
  for (Part p : kAllParts) {
    Generator g{rng, {}};
    for (int v = 0; v < spec.num_vars(); ++v)
      for (bool primed : {false, true})
        if (part_allows(p, spec.variables[static_cast<std::size_t>(v)].owner, primed)) g.atoms.push_back({v, primed});
    // Initial conditions are short: long ones mostly make the specification vacuous.
    const int most = (p == Part::EnvInit || p == Part::SysInit) ? std::min(shape.max_requirements, 1)
                                                                 : shape.max_requirements;
    const int count = g.below(most + 1);
    for (int k = 0; k < count; ++k) {
      Requirement r;
      r.formula = g.formula(shape.max_depth);
      r.where = SourceLocation{"random", ++line, 0, 1, {}};
      spec[p].push_back(std::move(r));
    }
  }
  return spec;
}

RandomSpecShape differential_shape(std::mt19937_64& rng) {
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  RandomSpecShape s;
  s.inputs = pick(0, 3);
  s.outputs = pick(1, 8 - s.inputs > 5 ? 5 : 8 - s.inputs);
  s.max_requirements = pick(2, 4);
  s.max_depth = pick(1, 4);
  return s;
}

}  // namespace mnemo
