#include "analysis/checks/finding_json.hpp"

namespace mnemo::analysis {

nlohmann::json finding_json(const Problem& problem, const Finding& finding) {
  using nlohmann::json;
  const Diagnostic& d = finding.diagnostic;
  json sentences = json::array();
  for (int s : finding.sentences) {
    if (s < 0 || s >= problem.num_sentences()) continue;
    const UserSentence& u = problem.sentences[static_cast<std::size_t>(s)];
    sentences.push_back({{"sentence", s}, {"file", u.where.file}, {"line", u.where.line},
                         {"column", u.where.column}, {"text", u.text}});
  }
  return {{"check", finding.check},
          {"severity", d.severity == Severity::Warning ? "warning" : d.severity == Severity::Note ? "note" : "error"},
          {"file", d.where.file},
          {"line", d.where.line},
          {"column", d.where.column},
          {"message", d.message},
          {"notes", d.notes},
          {"sentences", sentences}};
}

}  // namespace mnemo::analysis
