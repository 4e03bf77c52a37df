// JSON with places: a small reader that remembers where each value and each object key stands, so
// that errors in a scenario file point at the line and column of what is wrong.
//
// The values are nlohmann::json; places are kept by JSON pointer ("/events/2/at"), of each value
// and of each member's key. Strict RFC 8259 JSON, nesting
// limited to 256 levels so that no input can exhaust the stack.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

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

}  // namespace mnemo::sim
