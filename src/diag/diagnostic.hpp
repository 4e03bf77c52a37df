// Diagnostics: the one path every user-facing error takes.
//
// A Diagnostic names a place in a source file (file:line:column, 1-based), says what is wrong and,
// where it helps, what was expected; render() prints it in Clang's style:
//
//   spec.spec:12:9: error: unknown region 'kichen'
//       visit kichen
//             ^~~~~~
//   note: did you mean 'kitchen'?
//
// Code that finds bad input throws InputError; the command line catches it, renders it and exits
// with ExitCode::BadInput. Nothing below the command line prints errors itself.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace mnemo {

// Documented exit codes of the `mnemo` command (see README).
enum class ExitCode : int {
  Ok = 0,            // success; for synthesis: realizable
  Unrealizable = 1,  // the specification is unrealizable (or `verify` found a violation)
  BadInput = 2,      // malformed file, unknown name, bad usage
  Internal = 3,      // a bug in mnemo: please report it
  ControllerTooLarge = 4,  // realizable, but the explicit controller is over the size bound
};

struct SourceLocation {
  std::string file;     // as the user named it; empty when there is no file
  int line = 0;         // 1-based; 0 = the whole file
  int column = 0;       // 1-based; 0 = the whole line
  int length = 1;       // characters to underline from column
  std::string text;     // the source line itself, for the caret display (may be empty)

  static SourceLocation whole_file(std::string file) { return {std::move(file), 0, 0, 1, {}}; }
};

enum class Severity { Error, Warning, Note };

struct Diagnostic {
  Severity severity = Severity::Error;
  SourceLocation where;
  std::string message;
  std::vector<std::string> notes;  // "did you mean ...", "expected one of ..."
};

// "file:line:column: error: message", then the line with a caret, then the notes. A diagnostic of
// no file is "tool: error: message" when a tool is named (Clang's "clang: error: no input files").
std::string render(const Diagnostic& d, std::string_view tool = {});

// Bad input from the user: carries the diagnostic to the command line.
class InputError : public std::runtime_error {
 public:
  explicit InputError(Diagnostic d);
  InputError(SourceLocation where, std::string message, std::vector<std::string> notes = {});
  const Diagnostic& diagnostic() const { return diag_; }

 private:
  Diagnostic diag_;
};

// The known name closest to `name` (edit distance), or "" when none is close enough to suggest.
std::string closest_name(const std::string& name, const std::vector<std::string>& known);

}  // namespace mnemo
