#include "sim/json_fields.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace mnemo::sim {

using nlohmann::json;

void unknown_name(const SourceLocation& where, const std::string& what, const std::string& name,
                  const std::vector<std::string>& known, std::vector<std::string> extra) {
  std::vector<std::string> notes = std::move(extra);
  const std::string near = closest_name(name, known);
  if (!near.empty()) notes.insert(notes.begin(), "did you mean '" + near + "'?");
  notes.push_back(known.empty() ? "there is no " + what + " here" : "expected one of: " + fmt::format("{}", fmt::join(known, ", ")));
  throw InputError(where, "unknown " + what + " '" + name + "'", notes);
}

void JsonFields::fail(const std::string& ptr, const std::string& message, std::vector<std::string> notes) const {
  throw InputError(doc_.at(ptr), message, std::move(notes));
}

const json& JsonFields::object(const std::string& ptr, const json& v, const std::vector<std::string>& keys) const {
  if (!v.is_object()) fail(ptr, "expected an object here");
  for (auto it = v.begin(); it != v.end(); ++it)
    if (std::find(keys.begin(), keys.end(), it.key()) == keys.end())
      unknown_name(doc_.key_at(member_pointer(ptr, it.key())), "key", it.key(), keys);
  return v;
}

double JsonFields::number(const std::string& ptr, const json& v, double min, bool strictly_above) const {
  if (!v.is_number()) fail(ptr, "expected a number");
  const double d = v.get<double>();
  if (d < min || (strictly_above && d <= min))
    fail(ptr, "value " + v.dump() + " out of range",
         {fmt::format("expected a number {} {:g}", strictly_above ? "above" : "at least", min)});
  return d;
}

double JsonFields::any_number(const std::string& ptr, const json& v) const {
  if (!v.is_number()) fail(ptr, "expected a number");
  return v.get<double>();
}

bool JsonFields::boolean(const std::string& ptr, const json& v) const {
  if (!v.is_boolean()) fail(ptr, "expected true or false");
  return v.get<bool>();
}

std::string JsonFields::string(const std::string& ptr, const json& v) const {
  if (!v.is_string() || v.get<std::string>().empty()) fail(ptr, "expected a non-empty string");
  return v.get<std::string>();
}

std::string JsonFields::one_of(const std::string& ptr, const json& v, const std::vector<std::string>& allowed) const {
  std::string s = string(ptr, v);
  if (std::find(allowed.begin(), allowed.end(), s) == allowed.end()) unknown_name(doc_.at(ptr), "value", s, allowed);
  return s;
}

}  // namespace mnemo::sim
