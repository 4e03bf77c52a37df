// The studio's errors as its API answers them: an HTTP status and
// {"error": {"message", "diagnostics": [Diagnostic...]}} (docs/studio-api.md).
//
// Bad input found by the library arrives as InputError and becomes 400 with its one located
// diagnostic, rendered exactly as the command line prints it (diag/diagnostic.hpp's render).
#pragma once

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>
#include <vector>

#include "diag/diagnostic.hpp"

namespace mnemo::studio {

class ApiError : public std::runtime_error {
 public:
  // `detail`: more fields of the error object (a robot's run: what the user must confirm).
  ApiError(int status, std::string message, std::vector<Diagnostic> diagnostics = {}, nlohmann::json detail = nlohmann::json::object())
      : std::runtime_error(std::move(message)), status_(status), diagnostics_(std::move(diagnostics)), detail_(std::move(detail)) {}
  int status() const { return status_; }
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
  // The error body: error_json's, with the detail.
  nlohmann::json body() const;

 private:
  int status_;
  std::vector<Diagnostic> diagnostics_;
  nlohmann::json detail_;
};

// {"severity", "file", "line", "column", "length", "message", "notes", "rendered"}.
nlohmann::json diagnostic_json(const Diagnostic& d);
// The error body of every failed request.
nlohmann::json error_json(const std::string& message, const std::vector<Diagnostic>& diagnostics = {});

// What the exception being handled answers (call it in a catch block): ApiError its status and
// body, InputError 400 with its located diagnostic, anything else 500 "internal error: ...".
struct ErrorAnswer {
  int status = 500;
  nlohmann::json body;
};
ErrorAnswer current_error_answer();

}  // namespace mnemo::studio
