// A symbolic controller for a live run, kept in a child process of its own.
//
// BuDDy has one node table per process, and the studio serves several runs at once: a symbolic
// controller (synth/symbolic_strategy.hpp) cannot live in the server. A live run whose explicit
// controller would be too large (or that asks for a symbolic one) starts a child that loads the
// SymbolicController and answers the Strategy calls over a socket pair, one JSON line each way. The
// answers that name a state carry its valuation and goal, so valuation() and rank() never wait on
// the child, and the moves are the symbolic controller's own (canonical: the explicit controller's,
// where it has one).
//
// The child is `mnemo studio-child symbolic` (studio/child_process.hpp: spawned, not forked); it
// ends with the server and when its run is destroyed, and has the studio's memory limit (RLIMIT_AS,
// not under AddressSanitizer). A child that dies, or that takes longer than `seconds` to answer,
// makes the call throw std::runtime_error.
#pragma once

#include <sys/types.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "automaton/strategy.hpp"
#include "automaton/symbolic_controller.hpp"

namespace mnemo::studio {

class SymbolicChild : public Strategy {
 public:
  // Starts the child and waits for it to load `controller` (std::runtime_error when it cannot).
  SymbolicChild(const SymbolicController& controller, std::size_t memory_bytes, double seconds = 30);
  ~SymbolicChild() override;
  SymbolicChild(const SymbolicChild&) = delete;
  SymbolicChild& operator=(const SymbolicChild&) = delete;

  const std::vector<std::string>& variables() const override { return variables_; }
  std::size_t num_inputs() const override { return num_inputs_; }
  const std::vector<bool>& valuation(int state) const override;
  std::string rank(int state) const override;
  std::optional<int> start(const std::vector<std::pair<int, bool>>& fixed, const std::vector<int>& prefer_false) override;
  std::vector<int> moves(int state, const std::vector<bool>& inputs) override;
  std::optional<std::vector<bool>> random_inputs(int state, std::mt19937_64& rng) override;
  std::vector<BrokenAssumption> broken_assumptions(int state, const std::vector<bool>& inputs) const override;
  const char* kind() const override { return "symbolic"; }

  pid_t pid() const { return pid_; }  // for tests that end the child

 private:
  nlohmann::json call(const nlohmann::json& request) const;
  int learn(const nlohmann::json& state) const;  // {"id", "v", "rank"}: remembers it, returns the id

  pid_t pid_ = -1;
  int socket_ = -1;  // ours of the socket pair: requests out, answers in
  double seconds_;
  std::vector<std::string> variables_;
  std::size_t num_inputs_ = 0;
  mutable std::string buffer_;  // bytes read past the last answer's newline
  mutable std::map<int, std::pair<std::vector<bool>, std::string>> states_;
};

// The child's side: loads the controller, then answers one line per request on `fd` until the
// server closes its end.
void serve_symbolic(const SymbolicController& controller, int fd);

}  // namespace mnemo::studio
