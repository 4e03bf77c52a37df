#include "analysis/sentence_game.hpp"

namespace mnemo::analysis {

SentenceGame::SentenceGame(const Problem& problem)
    : problem_(problem), manager_(problem.spec.num_vars()), game_(std::make_unique<SymbolicGame>(problem.spec)) {
  SymbolicGame::EncodeMemo memo;
  for (std::size_t k = 0; k < kAllParts.size(); ++k)
    for (const Requirement& r : problem.spec.parts[k]) requirements_[k].push_back(SymbolicGame::encode(r.formula, memo));
  select_all();
}

SentenceGame::~SentenceGame() {
  requirements_ = {};
  game_.reset();
}

void SentenceGame::select_all() { select(std::vector<bool>(problem_.sentences.size(), true)); }

void SentenceGame::select(const std::vector<bool>& keep) {
  auto kept = [&](Part p, std::size_t q) {
    int origin = problem_.spec[p][q].origin;
    return origin < 0 || keep[static_cast<std::size_t>(origin)];
  };
  auto conjoin = [&](Part p) {
    bdd c = bddtrue;
    const auto& bdds = requirements_[static_cast<std::size_t>(p)];
    for (std::size_t q = 0; q < bdds.size(); ++q)
      if (kept(p, q)) c &= bdds[q];
    return c;
  };
  auto goals = [&](Part p, std::vector<bdd>& out, std::vector<int>& which) {
    out.clear();
    which.clear();
    const auto& bdds = requirements_[static_cast<std::size_t>(p)];
    for (std::size_t q = 0; q < bdds.size(); ++q)
      if (kept(p, q)) {
        out.push_back(bdds[q]);
        which.push_back(static_cast<int>(q));
      }
    if (out.empty()) {
      out.push_back(bddtrue);
      which.push_back(-1);
    }
  };
  SymbolicGame& g = *game_;
  g.env_init = conjoin(Part::EnvInit);
  g.sys_init = conjoin(Part::SysInit);
  g.env_trans = conjoin(Part::EnvTrans);
  g.sys_trans = conjoin(Part::SysTrans);
  goals(Part::EnvLiveness, g.env_liveness, env_goals_);
  goals(Part::SysLiveness, g.sys_liveness, sys_goals_);
}

}  // namespace mnemo::analysis
