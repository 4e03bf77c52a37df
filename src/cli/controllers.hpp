// The controllers the commands run, behind the one Strategy interface (automaton/strategy.hpp):
// read from a file (an explicit .aut, or a symbolic controller's file, told apart by its first
// line), or synthesized for a specification, symbolically when asked or when the explicit
// controller would be over --max-controller-size. `simulate`, `run` and `execute` share these.
//
// A symbolic controller owns BuDDy's one node table (synth/bdd_manager.hpp): a process holds at
// most one, and runs no synthesis while it lives.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "automaton/controller.hpp"
#include "automaton/strategy.hpp"
#include "gr1/spec.hpp"
#include "synth/run_synthesis.hpp"

namespace mnemo::cli {

struct RunnableController {
  std::unique_ptr<Controller> table;  // an explicit controller's table, which `strategy` reads
  std::unique_ptr<Strategy> strategy;
  std::string note;  // why it is symbolic when not asked to be ("" otherwise), for standard error
};

// Reads a controller file: symbolic, mnemo's JSON or .aut. An .aut does not say which columns are
// inputs (nor does slugs' JSON): the specification does (`spec`; without one the file is refused,
// naming it). Throws InputError for bad files.
RunnableController read_controller(const std::string& path, const Gr1Spec* spec);

using RunnableOptions = RunSynthesisOptions;

// A controller for `spec`; strategy is null when the specification is unrealizable. An explicit
// controller over the size bound gives way to a symbolic one (the fixpoint solved again), and
// `note` says so.
RunnableController runnable_controller(const Gr1Spec& spec, const RunnableOptions& options);

}  // namespace mnemo::cli
