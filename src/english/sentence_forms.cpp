#include "english/sentence_forms.hpp"

#include "diag/diagnostic.hpp"

namespace mnemo::english {

namespace {

// The sentence forms, keyed by their first word, for "which forms come closest".
struct FormHint {
  const char* first;
  const char* text;
  bool memory;  // grammar 2 only
};
const FormHint kForms[] = {
    {"if", "if <condition> then <requirement>", false},
    {"visit", "visit <region>  /  visit all <group>", false},
    {"go", "go to <region> [and stay there]", false},
    {"do", "do <action>  /  do not <action>", false},
    {"always", "always <formula>", false},
    {"never", "never <formula>", false},
    {"infinitely", "infinitely often <formula>", false},
    {"repeatedly", "repeatedly visit <region>", false},
    {"stay", "stay there", false},
    {"group", "group <name> is <a>, <b>, <c>", false},
    {"env", "env starts with false|true|<formula>", false},
    {"robot", "robot starts in <region> [with false|true|<formula>]", false},
    {"is", "<proposition> is set on <condition> and reset on <condition>", false},
    {"toggled", "<proposition> is toggled on <condition>", false},
    {"unless", "<requirement> unless <condition>", false},
    {"once", "once <condition> then <requirement> from now on", true},
    {"after", "after <condition> then <requirement> repeatedly|until <condition>", true},
    {"each", "after each time <condition>, <requirement>", true},
    {"first", "after the first time <condition>, <requirement>", true},
    {"only", "only once|only after <condition> then <requirement>", true},
    {"while", "while <condition> then <requirement> [at least once]", true},
    {"eventually", "eventually <requirement> only once", true},
    {"whenever", "whenever <condition>, <requirement>", false},
    {"visit", "visit <a>, then <b>, then <c>", true},
    {"visit", "visit <a>, <b> and <c> in this order|in strict order|fairly", true},
    {"visit", "visit <region> at most|at least|exactly <N> times", true},
    {"patrol", "patrol <region>", true},
    {"patrol", "patrol <a>, <b> and <c> [in sequence|in this order|in strict order|fairly]", true},
    {"never", "never <formula> before <condition>", true},
    {"stay", "stay in <region> until <condition>", true},
    {"each", "after each time <condition>, <requirement> eventually|next|within <N> steps", true},
    {"each", "after each time <condition>, <requirement> next, and only then", true},
};

}  // namespace

std::vector<std::string> closest_forms(const std::string& first, const std::string& second) {
  std::vector<std::string> firsts;
  for (const auto& f : kForms) firsts.push_back(f.first);
  std::vector<std::string> notes;
  std::string near = first.empty() ? "" : closest_name(first, firsts);
  if (near.empty() && (second == "is" || second == "are")) near = "is";
  for (const auto& f : kForms)
    if (near == f.first || (first == "after" && (std::string(f.first) == "each" || std::string(f.first) == "first")))
      notes.push_back(std::string("closest form: ") + f.text + (f.memory ? "  (parser: memory)" : ""));
  if (notes.empty())
    for (const char* f : {"if", "visit", "do", "always"})
      for (const auto& h : kForms)
        if (std::string(h.first) == f) notes.push_back(std::string("a sentence can be: ") + h.text);
  return notes;
}

}  // namespace mnemo::english
