// Controllers as JSON, in the shape of slugs' `--jsonOutput`, so tools written for slugs read them:
//
//   {"version": 0, "slugs": "0.0.1", "variables": ["door", "r1", "r2"], "inputs": 1, "initial": [0],
//    "nodes": {"0": {"rank": 0, "state": [0, 1, 0], "trans": [1, 2]}, ...}}
//
// "rank" is a number where the rank is one (slugs' goal index) and a string otherwise (JTLV's
// "(i,j)"); one node a line. mnemo adds two members slugs does not write: "inputs", how many of the first variables
// are inputs, and "initial", the initial states (omitted when not known).
#pragma once

#include <string>

#include "automaton/controller.hpp"

namespace mnemo {

std::string write_controller_json(const Controller& controller);
// Reads that shape back (mnemo's own JSON: `inputs` and `initial` as written; slugs' files lack
// them). Throws InputError located in `file` (line and column of a JSON syntax error; the node's
// key for a node that does not fit).
Controller parse_controller_json(const std::string& text, const std::string& file);

}  // namespace mnemo
