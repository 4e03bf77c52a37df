// The sentence forms of both grammars, one line each, as the parser names them after a syntax error
// ("closest form: ..."). docs/grammar.md has every one of them word for word (tests/docs checks it
// against this table), so this is the grammar's index: each form's meaning is in meaning.cpp,
// table1.cpp and mission_patterns.cpp.
#pragma once

#include <string>
#include <vector>

namespace mnemo::english {

// The forms that come closest to a sentence beginning with `first` (then `second`), as notes:
// the forms of the nearest first word, else a few sentences as examples.
std::vector<std::string> closest_forms(const std::string& first, const std::string& second);

}  // namespace mnemo::english
