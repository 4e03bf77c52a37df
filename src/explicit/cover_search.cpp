#include "explicit/cover_search.hpp"

namespace mnemo {

namespace {

struct Search {
  CoverQuery& q;

  PartialValuation& side(const CoverQuery::Free& f) { return f.primed ? q.next : q.current; }

  std::vector<bool> assignment() {
    std::vector<bool> r;
    for (const CoverQuery::Free& f : q.free) r.push_back(side(f)[static_cast<std::size_t>(f.var)] == Truth::True);
    return r;
  }

  // Free variables [k, end) are Unknown; `agreeing` are the candidates matching those before k.
  std::optional<std::vector<bool>> run(std::size_t k, const std::vector<const std::vector<bool>*>& agreeing) {
    // While some candidate agrees, the branch is covered down to its leaves whatever the formula
    // says; the formula only matters (and is only evaluated) off the candidates.
    if (k == q.free.size() && !agreeing.empty()) return std::nullopt;
    const Truth t = agreeing.empty() ? (*q.formula)(q.current, q.next) : Truth::Unknown;
    if (t == Truth::False) return std::nullopt;
    if (k == q.free.size()) return assignment();
    if (agreeing.empty() && t == Truth::True) {
      // Every completion is allowed and uncovered: complete with false.
      for (std::size_t i = k; i < q.free.size(); ++i) side(q.free[i])[static_cast<std::size_t>(q.free[i].var)] = Truth::False;
      std::vector<bool> r = assignment();
      for (std::size_t i = k; i < q.free.size(); ++i) side(q.free[i])[static_cast<std::size_t>(q.free[i].var)] = Truth::Unknown;
      return r;
    }
    const CoverQuery::Free& f = q.free[k];
    Truth& slot = side(f)[static_cast<std::size_t>(f.var)];
    for (bool value : {false, true}) {
      std::vector<const std::vector<bool>*> sub;
      for (const std::vector<bool>* c : agreeing)
        if ((*c)[static_cast<std::size_t>(f.var)] == value) sub.push_back(c);
      slot = value ? Truth::True : Truth::False;
      std::optional<std::vector<bool>> found = run(k + 1, sub);
      slot = Truth::Unknown;
      if (found) return found;
    }
    return std::nullopt;
  }
};

}  // namespace

std::optional<std::vector<bool>> find_uncovered(CoverQuery query) {
  for (const CoverQuery::Free& f : query.free)
    (f.primed ? query.next : query.current)[static_cast<std::size_t>(f.var)] = Truth::Unknown;
  Search s{query};
  return s.run(0, query.candidates);
}

}  // namespace mnemo
