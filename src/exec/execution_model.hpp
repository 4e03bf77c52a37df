// What the executor needs to know about a controller's columns, beyond the controller itself.
//
// A controller is only a table of valuations; to run it the executor must know which columns are
// sensors (read from the robot), actions (sent to the robot), customs and memory propositions
// (internal), and which columns are the region bits and what region each code means (LTLMoP's
// bit encoding, ltlmop/region_encoding.hpp: region i has code i on bit0.. with bit0 the most
// significant; without it, `use_region_bit_encoding: False`, region i is the i-th region
// proposition, exactly one of them true). The compiler knows all of this; default_execution_model() guesses it from the
// column names for controllers from elsewhere.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "automaton/controller.hpp"
#include "ltlmop/region_map.hpp"

namespace mnemo {

// A fast-slow controller (english/fast_slow.hpp): its commands take time, and their completions
// are inputs, sensed by the run (exec/completion.hpp) rather than read from the robot's sensors.
struct FastSlowModel {
  bool enabled = false;
  std::vector<std::string> region_done;  // where the robot is: beside region_bits (or region_props), same places
  std::vector<std::pair<std::string, std::string>> action_done;  // (action, its completion)
  // How long each action takes to complete, in run seconds (unlisted: done at the next tick): the
  // world's, not the controller's; set from the scenario or the robot file.
  std::map<std::string, double> action_seconds;
  // Completions the robot reports itself (a real robot that knows when it is done): read from its
  // sensor handler like any sensor.
  std::vector<std::string> reported;

  // Whether `name` is one of the completions (a region reached, an action done): the run senses
  // those itself, so neither a robot file nor the studio's buttons must provide them.
  bool is_completion(const std::string& name) const;
};

struct ExecutionModel {
  std::vector<std::string> sensors;      // controller inputs, read from the SensorHandler
  std::vector<std::string> actions;      // outputs sent to the ActuatorHandler
  std::vector<std::string> customs;      // internal outputs
  std::vector<std::string> memory;       // memory propositions (internal outputs, start false)
  std::vector<std::string> region_bits;  // bit0 first (the most significant)
  // Without bits: code i's proposition at i (exactly one holds); empty when on bits.
  std::vector<std::string> region_props;
  std::vector<int> region_of_code;       // code -> index into RegionMap::regions (-1: no region)
  // Values the start state must have (LTLMoP's initial actuator values); unlisted ones are free.
  std::map<std::string, bool> initial_actions;
  std::vector<std::string> region_names;  // by RegionMap index, for messages
  FastSlowModel fast_slow;
  // A started move is kept when new readings still allow a move with the same outputs (the
  // executor's re-choice during motion, exec/executor.hpp); false: LTLMoP's rule, always choose again.
  bool keep_started_moves = true;
};

// The proposition regions of a map (not the boundary, not obstacles), in file order: region code i
// is the i-th of them.
std::vector<int> proposition_regions(const ltlmop::RegionMap& map);

// A model read from column names: inputs are sensors, `bit0, bit1, ...` the region bits over the
// map's proposition regions (without bit0: outputs named as every proposition region are the
// region propositions, as LTLMoP writes them without bits), `memory` and `actions` as given (names absent from the controller are
// an error), every other output a custom. Throws std::invalid_argument naming a missing column.
ExecutionModel default_execution_model(const Controller& controller, const ltlmop::RegionMap& map,
                                       const std::vector<std::string>& actions,
                                       const std::vector<std::string>& memory);

// The model resolved against one controller's columns (inputs first, then outputs), for fast
// lookups each tick.
struct ResolvedModel {
  std::vector<int> sensors, actions, customs, memory, region_bits, region_props;  // column indices
  std::vector<int> region_of_code;
  std::vector<std::pair<int, bool>> initial_actions;  // column, value
  std::vector<std::string> region_names;
  bool fast_slow = false;
  std::vector<int> region_done;  // fast-slow: the completion columns beside region_bits / region_props
  bool keep_started_moves = true;

  // Throws std::invalid_argument when a named column is missing or an input is not a sensor.
  ResolvedModel(const ExecutionModel& model, const std::vector<std::string>& columns, std::size_t num_inputs);
  ResolvedModel(const ExecutionModel& model, const Controller& controller)
      : ResolvedModel(model, controller.variables, controller.num_inputs) {}
  // The RegionMap index a valuation's region bits encode, or -1 (no bits, or an unused code; one
  // proposition per region: unless exactly one holds).
  int region(const std::vector<bool>& valuation) const;
  // Fast-slow: the RegionMap index the completion columns of `readings` encode (where the robot is), or -1.
  int sensed_region(const std::vector<bool>& readings) const;
  // The region bits' (or propositions') values (column, value) of a state in `region`; nullopt
  // when no code stands for it. Empty when the model has no bits and its one region (or none) is `region`.
  std::optional<std::vector<std::pair<int, bool>>> region_code(int wanted) const;
  std::string region_name(int region) const;  // "#3" when the model has no names

 private:
  int decode(const std::vector<bool>& values, const std::vector<int>& columns) const;
};

}  // namespace mnemo
