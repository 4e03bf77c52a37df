#include "studio/api_error.hpp"

#include <exception>
#include <new>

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

ErrorAnswer current_error_answer() {
  try {
    throw;
  } catch (const ApiError& e) {
    return {e.status(), e.body()};
  } catch (const InputError& e) {
    return {400, error_json(e.diagnostic().message, {e.diagnostic()})};
  } catch (const std::bad_alloc&) {
    return {500, error_json("internal error: out of memory")};
  } catch (const std::exception& e) {
    return {500, error_json(std::string("internal error: ") + e.what())};
  } catch (...) {
    return {500, error_json("internal error")};
  }
}

}  // namespace mnemo::studio
