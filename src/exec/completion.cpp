#include "exec/completion.hpp"

#include <algorithm>

namespace mnemo {

CompletionSensors::CompletionSensors(SensorHandler& inner, const PoseHandler& pose, const ExecutionModel& model)
    : inner_(inner), pose_(pose), on_bits_(model.region_props.empty()), region_of_code_(model.region_of_code) {
  for (const auto& [action, completion] : model.fast_slow.action_done) {
    const auto& reported = model.fast_slow.reported;
    if (std::find(reported.begin(), reported.end(), completion) != reported.end()) continue;
    Action a;
    a.completion = completion;
    if (auto it = model.fast_slow.action_seconds.find(action); it != model.fast_slow.action_seconds.end()) a.seconds = it->second;
    if (auto it = model.initial_actions.find(action); it != model.initial_actions.end()) a.command = a.done = it->second;
    actions_[action] = a;
    action_of_[completion] = action;
  }
  for (std::size_t k = 0; k < model.fast_slow.region_done.size(); ++k) region_col_[model.fast_slow.region_done[k]] = k;
}

void CompletionSensors::commanded(const std::string& action, bool value) {
  auto it = actions_.find(action);
  if (it == actions_.end() || it->second.command == value) return;
  it->second.command = value;
  it->second.since = time_;
}

bool CompletionSensors::read(const std::string& sensor) {
  if (auto it = action_of_.find(sensor); it != action_of_.end()) {
    Action& a = actions_.at(it->second);
    if (a.done != a.command && time_ - a.since >= a.seconds - 1e-9) a.done = a.command;
    return a.done;
  }
  auto col = region_col_.find(sensor);
  if (col == region_col_.end()) return inner_.read(sensor);
  if (const int r = pose_.region(); r >= 0) last_region_ = r;
  int code = -1;
  for (std::size_t c = 0; c < region_of_code_.size(); ++c)
    if (region_of_code_[c] == last_region_) code = static_cast<int>(c);
  if (code < 0) return false;
  if (!on_bits_) return static_cast<int>(col->second) == code;
  const std::size_t bits = region_col_.size();  // bit0 is the most significant, as in LTLMoP
  return (code >> (bits - 1 - col->second)) & 1;
}

}  // namespace mnemo
