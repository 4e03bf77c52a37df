// Typed fields of a located JSON document (sim/located_json.hpp), each failure at the value at fault.
//
// The scenario file and the robot file are both objects with a fixed set of keys, numbers in a
// range, booleans and names. One reader gives both the same messages: an unknown key is located at
// the key with "did you mean" and the keys expected; a value of the wrong type or out of range is
// located at the value and says what was expected.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "diag/diagnostic.hpp"
#include "sim/located_json.hpp"

namespace mnemo::sim {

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
