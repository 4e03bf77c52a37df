#include "studio/api_error.hpp"

namespace mnemo::studio {

namespace {

const char* severity_name(Severity s) {
  switch (s) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    case Severity::Note: return "note";
  }
  return "error";
}

}  // namespace

nlohmann::json diagnostic_json(const Diagnostic& d) {
  return {{"severity", severity_name(d.severity)},
          {"file", d.where.file},
          {"line", d.where.line},
          {"column", d.where.column},
          {"length", d.where.length},
          {"message", d.message},
          {"notes", d.notes},
          {"rendered", render(d, "mnemo")}};
}

nlohmann::json ApiError::body() const {
  nlohmann::json out = error_json(what(), diagnostics_);
  out["error"].update(detail_);
  return out;
}

nlohmann::json error_json(const std::string& message, const std::vector<Diagnostic>& diagnostics) {
  nlohmann::json list = nlohmann::json::array();
  for (const Diagnostic& d : diagnostics) list.push_back(diagnostic_json(d));
  return {{"error", {{"message", message}, {"diagnostics", list}}}};
}

}  // namespace mnemo::studio
