#include "studio/symbolic_child.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <stdexcept>

#include "studio/child_process.hpp"
#include "synth/result_codec.hpp"
#include "synth/symbolic_strategy.hpp"

namespace mnemo::studio {

using nlohmann::json;

namespace {

std::string bits(const std::vector<bool>& v) {
  std::string s;
  for (bool b : v) s += b ? '1' : '0';
  return s;
}

std::vector<bool> from_bits(const std::string& s) {
  std::vector<bool> v;
  for (char c : s) v.push_back(c == '1');
  return v;
}

// The next line from `fd` into `line`; false at end of file. Waits at most `timeout_ms` for more
// bytes (-1: for ever), then throws.
bool read_line(int fd, std::string& buffer, std::string& line, int timeout_ms) {
  for (;;) {
    if (std::size_t newline = buffer.find('\n'); newline != std::string::npos) {
      line = buffer.substr(0, newline);
      buffer.erase(0, newline + 1);
      return true;
    }
    pollfd p{fd, POLLIN, 0};
    int ready = ::poll(&p, 1, timeout_ms);
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) throw std::runtime_error("the symbolic controller's process did not answer in time");
    char chunk[1 << 16];
    ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    buffer.append(chunk, static_cast<std::size_t>(n));
  }
}

json state_json(const SymbolicStrategy& strategy, int s) {
  return {{"id", s}, {"v", bits(strategy.valuation(s))}, {"rank", strategy.rank(s)}};
}

json answer(SymbolicStrategy& strategy, const json& request) {
  const std::string op = request.at("op");
  if (op == "start") {
    std::vector<std::pair<int, bool>> fixed = request.at("fixed");
    std::vector<int> prefer_false = request.at("prefer_false");
    std::optional<int> s = strategy.start(fixed, prefer_false);
    return {{"state", s ? state_json(strategy, *s) : json(nullptr)}};
  }
  const int state = request.at("state");
  if (op == "moves") {
    json moves = json::array();
    for (int s : strategy.moves(state, from_bits(request.at("inputs")))) moves.push_back(state_json(strategy, s));
    return {{"moves", moves}};
  }
  if (op == "random") {
    std::mt19937_64 rng(request.at("seed").get<std::uint64_t>());
    std::optional<std::vector<bool>> inputs = strategy.random_inputs(state, rng);
    return {{"inputs", inputs ? json(bits(*inputs)) : json(nullptr)}};
  }
  if (op == "broken") {
    json broken = json::array();
    for (const BrokenAssumption& b : strategy.broken_assumptions(state, from_bits(request.at("inputs"))))
      broken.push_back({{"requirement", b.requirement}, {"file", b.where.file}, {"line", b.where.line},
                        {"column", b.where.column}, {"length", b.where.length}, {"text", b.where.text}});
    return {{"broken", broken}};
  }
  throw std::invalid_argument("unknown request '" + op + "'");
}

}  // namespace

void serve_symbolic(const SymbolicController& controller, int fd) {
  try {
    SymbolicStrategy strategy(controller);
    if (!send_fully(fd, json{{"variables", strategy.variables()}, {"num_inputs", strategy.num_inputs()}}.dump() + "\n")) return;
    std::string buffer, line;
    while (read_line(fd, buffer, line, -1))
      if (!send_fully(fd, answer(strategy, json::parse(line)).dump() + "\n")) break;
  } catch (const std::bad_alloc&) {
    send_fully(fd, json{{"error", "out of memory"}}.dump() + "\n");
  } catch (const std::exception& e) {
    send_fully(fd, json{{"error", e.what()}}.dump() + "\n");
  }
}

SymbolicChild::SymbolicChild(const SymbolicController& controller, std::size_t memory_bytes, double seconds)
    : seconds_(seconds) {
  SpawnedChild child = spawn_child("symbolic", memory_bytes);
  pid_ = child.pid;
  socket_ = child.socket;
  try {
    SynthesisResult input;
    input.realizable = true;
    input.symbolic = controller;
    if (!send_fully(socket_, frame(encode_result(input))))
      throw std::runtime_error("the symbolic controller's process ended before it started");
    std::string line;
    if (!read_line(socket_, buffer_, line, static_cast<int>(seconds_ * 1000)))
      throw std::runtime_error("the symbolic controller's process ended before it started");
    json hello = json::parse(line);
    if (hello.contains("error")) throw std::runtime_error("the symbolic controller could not be loaded: " + hello["error"].get<std::string>());
    variables_ = hello.at("variables").get<std::vector<std::string>>();
    num_inputs_ = hello.at("num_inputs");
  } catch (...) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
    ::close(socket_);
    throw;
  }
}

SymbolicChild::~SymbolicChild() {
  // Ours alone to reap (waitpid on its pid), so the signal cannot reach a recycled pid.
  ::kill(pid_, SIGKILL);
  ::waitpid(pid_, nullptr, 0);
  ::close(socket_);
}

json SymbolicChild::call(const json& request) const {
  if (!send_fully(socket_, request.dump() + "\n"))
    throw std::runtime_error("the symbolic controller's process has ended");
  std::string line;
  if (!read_line(socket_, buffer_, line, static_cast<int>(seconds_ * 1000)))
    throw std::runtime_error("the symbolic controller's process has ended");
  json reply = json::parse(line);
  if (reply.contains("error")) throw std::runtime_error("the symbolic controller failed: " + reply["error"].get<std::string>());
  return reply;
}

int SymbolicChild::learn(const json& state) const {
  const int id = state.at("id");
  states_.try_emplace(id, from_bits(state.at("v")), state.at("rank").get<std::string>());
  return id;
}

const std::vector<bool>& SymbolicChild::valuation(int state) const { return states_.at(state).first; }

std::string SymbolicChild::rank(int state) const { return states_.at(state).second; }

std::optional<int> SymbolicChild::start(const std::vector<std::pair<int, bool>>& fixed, const std::vector<int>& prefer_false) {
  json reply = call({{"op", "start"}, {"fixed", fixed}, {"prefer_false", prefer_false}});
  if (reply.at("state").is_null()) return std::nullopt;
  return learn(reply["state"]);
}

std::vector<int> SymbolicChild::moves(int state, const std::vector<bool>& inputs) {
  std::vector<bool> read(inputs.begin(), inputs.begin() + static_cast<std::ptrdiff_t>(std::min(inputs.size(), num_inputs_)));
  json reply = call({{"op", "moves"}, {"state", state}, {"inputs", bits(read)}});
  std::vector<int> out;
  for (const json& s : reply.at("moves")) out.push_back(learn(s));
  return out;
}

std::optional<std::vector<bool>> SymbolicChild::random_inputs(int state, std::mt19937_64& rng) {
  json reply = call({{"op", "random"}, {"state", state}, {"seed", rng()}});
  if (reply.at("inputs").is_null()) return std::nullopt;
  return from_bits(reply["inputs"]);
}

std::vector<BrokenAssumption> SymbolicChild::broken_assumptions(int state, const std::vector<bool>& inputs) const {
  std::vector<bool> read(inputs.begin(), inputs.begin() + static_cast<std::ptrdiff_t>(std::min(inputs.size(), num_inputs_)));
  json reply = call({{"op", "broken"}, {"state", state}, {"inputs", bits(read)}});
  std::vector<BrokenAssumption> out;
  for (const json& b : reply.at("broken"))
    out.push_back({b.at("requirement"), SourceLocation{b.at("file"), b.at("line"), b.at("column"), b.at("length"), b.at("text")}});
  return out;
}

}  // namespace mnemo::studio
