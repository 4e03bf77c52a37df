// The one typed JSON reader of mnemo's input files (the scenario, ROBOT.json): JSON with places, a
// small reader that remembers where each value and each object key stands, and typed fields over
// it, so that every error points at the line and column of what is wrong.
//
// The values are nlohmann::json; places are kept by JSON pointer ("/events/2/at"), of each value
// and of each member's key. Strict RFC 8259 JSON, nesting
// limited to 256 levels so that no input can exhaust the stack.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "diag/diagnostic.hpp"

namespace mnemo::sim {

// The JSON pointer of member `key` of the value at `pointer` (RFC 6901: '~' and '/' escaped), as
// LocatedJson keys its places.
std::string member_pointer(std::string pointer, const std::string& key);

class LocatedJson {
 public:
  // Throws InputError at the offending character on malformed JSON.
  LocatedJson(const std::string& text, const std::string& file);

  const nlohmann::json& value() const { return value_; }
  // The place of the value at `pointer`, or the whole file when unknown.
  SourceLocation at(const std::string& pointer) const;
  // The place of a member's key (of the value itself for an array element).
  SourceLocation key_at(const std::string& pointer) const;
  SourceLocation at_offset(std::size_t offset, int length) const;

 private:
  std::string text_, file_;
  nlohmann::json value_;
  struct Span {
    std::size_t offset;
    int length;
  };
  std::map<std::string, Span> values_, keys_;
  friend class JsonReader;
};

// Typed fields of a located JSON document, each failure at the value at fault.
//
// The scenario file and the robot file are both objects with a fixed set of keys, numbers in a
// range, booleans and names. One reader gives both the same messages: an unknown key is located at
// the key with "did you mean" and the keys expected; a value of the wrong type or out of range is
// located at the value and says what was expected.
class JsonFields {
 public:
  explicit JsonFields(const LocatedJson& doc) : doc_(doc) {}

  [[noreturn]] void fail(const std::string& ptr, const std::string& message, std::vector<std::string> notes = {}) const;

  // `v` (at `ptr`) as an object whose keys are all among `keys`.
  const nlohmann::json& object(const std::string& ptr, const nlohmann::json& v, const std::vector<std::string>& keys) const;
  // A number at least `min` (above it when `strictly_above`).
  double number(const std::string& ptr, const nlohmann::json& v, double min, bool strictly_above = false) const;
  double any_number(const std::string& ptr, const nlohmann::json& v) const;
  bool boolean(const std::string& ptr, const nlohmann::json& v) const;
  std::string string(const std::string& ptr, const nlohmann::json& v) const;  // non-empty
  // A string among `allowed`, else "unknown value" with "did you mean".
  std::string one_of(const std::string& ptr, const nlohmann::json& v, const std::vector<std::string>& allowed) const;

  SourceLocation at(const std::string& ptr) const { return doc_.at(ptr); }
  SourceLocation key_at(const std::string& ptr) const { return doc_.key_at(ptr); }

 private:
  const LocatedJson& doc_;
};

// Throws "unknown <what> '<name>'" at `where`, with "did you mean" and the names expected (after
// `extra` notes).
[[noreturn]] void unknown_name(const SourceLocation& where, const std::string& what, const std::string& name,
                               const std::vector<std::string>& known, std::vector<std::string> extra = {});

}  // namespace mnemo::sim
