#include "analysis/core.hpp"

#include <algorithm>
#include <map>

#include "analysis/classify.hpp"

namespace mnemo::analysis {

namespace {

class Minimizer {
 public:
  Minimizer(SentenceGame& game, bool environment_side) : game_(game), environment_side_(environment_side) {}

  bool broken(const std::vector<int>& subset) {
    std::vector<bool> keep(game_.problem().sentences.size(), false);
    for (int s : subset) keep[static_cast<std::size_t>(s)] = true;
    auto found = memo_.find(keep);
    if (found != memo_.end()) return found->second;
    ++checks;
    game_.select(keep);
    bool result = environment_side_ ? environment_side_broken(game_) : system_side_broken(game_);
    memo_.emplace(std::move(keep), result);
    return result;
  }

  // ddmin: split into n chunks; keep a chunk that is broken alone, else drop a chunk whose
  // complement is still broken, else split finer; ends when no single sentence can go.
  std::vector<int> ddmin(std::vector<int> current) {
    if (broken({})) return {};
    std::size_t n = 2;
    while (current.size() >= 2) {
      std::vector<std::vector<int>> chunks = split(current, n);
      bool reduced = false;
      for (const auto& chunk : chunks)
        if (chunk.size() < current.size() && broken(chunk)) {
          current = chunk;
          n = 2;
          reduced = true;
          break;
        }
      if (!reduced)
        for (std::size_t k = 0; k < chunks.size() && !reduced; ++k) {
          std::vector<int> rest;
          for (std::size_t m = 0; m < chunks.size(); ++m)
            if (m != k) rest.insert(rest.end(), chunks[m].begin(), chunks[m].end());
          if (broken(rest)) {
            current = rest;
            n = std::max<std::size_t>(n - 1, 2);
            reduced = true;
          }
        }
      if (!reduced) {
        if (n >= current.size()) break;
        n = std::min(current.size(), 2 * n);
      }
    }
    return current;
  }

  long checks = 0;

 private:
  static std::vector<std::vector<int>> split(const std::vector<int>& items, std::size_t n) {
    std::vector<std::vector<int>> chunks;
    std::size_t start = 0;
    for (std::size_t k = 0; k < n; ++k) {
      std::size_t end = start + (items.size() - start) / (n - k);
      if (end > start) chunks.emplace_back(items.begin() + static_cast<long>(start), items.begin() + static_cast<long>(end));
      start = end;
    }
    return chunks;
  }

  SentenceGame& game_;
  bool environment_side_;
  std::map<std::vector<bool>, bool> memo_;
};

}  // namespace

Core find_core(SentenceGame& game, bool environment_side) {
  const Problem& p = game.problem();
  std::vector<bool> has_requirement(p.sentences.size(), false);
  for (const auto& part : p.spec.parts)
    for (const auto& r : part)
      if (r.origin >= 0) has_requirement[static_cast<std::size_t>(r.origin)] = true;
  std::vector<int> candidates;
  for (int s = 0; s < p.num_sentences(); ++s)
    if (has_requirement[static_cast<std::size_t>(s)]) candidates.push_back(s);
  Minimizer m(game, environment_side);
  Core core;
  core.sentences = m.ddmin(candidates);
  std::sort(core.sentences.begin(), core.sentences.end());
  core.checks = m.checks;
  game.select_all();
  return core;
}

}  // namespace mnemo::analysis
