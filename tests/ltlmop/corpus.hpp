// The LTLMoP example corpus in /work/shared, for tests that read real files.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace mnemo::ltlmop::test {

inline std::filesystem::path corpus_dir() { return std::filesystem::path(MNEMO_SHARED_DIR) / "corpus" / "ltlmop"; }

// Every file of the corpus with the given extension (".spec", ".regions"), sorted.
inline std::vector<std::string> corpus_files(const std::string& extension) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!std::filesystem::is_directory(corpus_dir(), ec)) return out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(corpus_dir()))
    if (e.is_regular_file() && e.path().extension() == extension) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace mnemo::ltlmop::test
