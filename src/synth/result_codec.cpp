#include "synth/result_codec.hpp"

#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace mnemo {

namespace {

// Fixed-width native-endian fields: the bytes never leave the machine (parent and child are the
// same program), so there is nothing to gain from a portable layout.
class Writer {
 public:
  template <typename T>
  void put(T value) {
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    out_.append(raw, sizeof(T));
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    out_ += s;
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  template <typename T>
  T get() {
    need(sizeof(T));
    T value;
    std::memcpy(&value, in_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  std::string get_string() {
    std::size_t n = count(1);
    std::string s(in_.substr(at_, n));
    at_ += n;
    return s;
  }
  // A length field, checked against what is left so that a corrupt one cannot ask for gigabytes
  // (min_bytes_each 0: the caller bounds it).
  std::size_t count(std::size_t min_bytes_each) {
    auto n = get<std::uint64_t>();
    if (min_bytes_each > 0 && n > (in_.size() - at_) / min_bytes_each)
      throw std::runtime_error("synthesis result: truncated");
    return static_cast<std::size_t>(n);
  }
  void expect_end() const {
    if (at_ != in_.size()) throw std::runtime_error("synthesis result: trailing bytes");
  }

 private:
  void need(std::size_t n) const {
    if (in_.size() - at_ < n) throw std::runtime_error("synthesis result: truncated");
  }
  std::string_view in_;
  std::size_t at_ = 0;
};

void put_controller(Writer& w, const Controller& c) {
  w.put<std::uint64_t>(c.variables.size());
  for (const std::string& v : c.variables) w.put_string(v);
  w.put<std::uint64_t>(c.num_inputs);
  w.put<std::uint64_t>(c.initial.size());
  for (int i : c.initial) w.put<std::int32_t>(i);
  w.put<std::uint64_t>(c.states.size());
  for (const ControllerState& s : c.states) {
    w.put<std::uint64_t>(s.valuation.size());
    for (std::size_t k = 0; k < s.valuation.size(); k += 8) {
      std::uint8_t byte = 0;
      for (std::size_t b = 0; b < 8 && k + b < s.valuation.size(); ++b)
        if (s.valuation[k + b]) byte = static_cast<std::uint8_t>(byte | (1u << b));
      w.put(byte);
    }
    w.put_string(s.rank);
    w.put<std::int32_t>(s.waits_for);
    w.put<std::uint64_t>(s.successors.size());
    for (int t : s.successors) w.put<std::int32_t>(t);
  }
}

Controller get_controller(Reader& r) {
  Controller c;
  c.variables.resize(r.count(sizeof(std::uint64_t)));
  for (std::string& v : c.variables) v = r.get_string();
  c.num_inputs = static_cast<std::size_t>(r.get<std::uint64_t>());
  c.initial.resize(r.count(sizeof(std::int32_t)));
  for (int& i : c.initial) i = r.get<std::int32_t>();
  // A state takes at least its three length fields.
  c.states.resize(r.count(3 * sizeof(std::uint64_t)));
  for (ControllerState& s : c.states) {
    std::size_t bits = r.count(0);
    if (bits > c.variables.size()) throw std::runtime_error("synthesis result: valuation wider than the variables");
    s.valuation.resize(bits);
    for (std::size_t k = 0; k < bits; k += 8) {
      auto byte = r.get<std::uint8_t>();
      for (std::size_t b = 0; b < 8 && k + b < bits; ++b) s.valuation[k + b] = (byte >> b) & 1u;
    }
    s.rank = r.get_string();
    s.waits_for = r.get<std::int32_t>();
    s.successors.resize(r.count(sizeof(std::int32_t)));
    for (int& t : s.successors) t = r.get<std::int32_t>();
  }
  return c;
}

void put_ids(Writer& w, const std::vector<std::uint32_t>& ids) {
  w.put<std::uint64_t>(ids.size());
  for (std::uint32_t id : ids) w.put(id);
}

std::vector<std::uint32_t> get_ids(Reader& r) {
  std::vector<std::uint32_t> ids(r.count(sizeof(std::uint32_t)));
  for (std::uint32_t& id : ids) id = r.get<std::uint32_t>();
  return ids;
}

void put_symbolic(Writer& w, const SymbolicController& c) {
  w.put<std::uint64_t>(c.variables.size());
  for (const std::string& v : c.variables) w.put_string(v);
  w.put<std::uint64_t>(c.num_inputs);
  w.put<std::uint8_t>(c.robotics ? 1 : 0);
  w.put<std::uint8_t>(c.eager ? 1 : 0);
  w.put<std::uint64_t>(c.order.size());
  for (int p : c.order) w.put<std::int32_t>(p);
  w.put<std::uint64_t>(c.nodes.size());
  for (const SymbolicNode& n : c.nodes) {
    w.put<std::int32_t>(n.var);
    w.put(n.low);
    w.put(n.high);
  }
  w.put(c.z);
  w.put(c.env_init);
  w.put(c.sys_init);
  for (const auto* ids : {&c.env_trans, &c.sys_trans, &c.env_liveness, &c.sys_liveness}) put_ids(w, *ids);
  w.put<std::uint64_t>(c.goals.size());
  for (const SymbolicGoal& g : c.goals) {
    put_ids(w, g.y);
    w.put<std::uint64_t>(g.x.size());
    for (const auto& layer : g.x) put_ids(w, layer);
    w.put<std::uint64_t>(g.forced.size());
    for (char f : g.forced) w.put<std::uint8_t>(static_cast<std::uint8_t>(f));
    put_ids(w, g.moves_down);
    put_ids(w, g.goal_moves);
  }
  w.put<std::uint64_t>(c.assumptions.size());
  for (const SymbolicAssumption& a : c.assumptions) {
    w.put(a.root);
    w.put_string(a.file);
    w.put<std::int32_t>(a.line);
    w.put<std::int32_t>(a.column);
    w.put_string(a.text);
  }
}

SymbolicController get_symbolic(Reader& r) {
  SymbolicController c;
  c.variables.resize(r.count(sizeof(std::uint64_t)));
  for (std::string& v : c.variables) v = r.get_string();
  c.num_inputs = static_cast<std::size_t>(r.get<std::uint64_t>());
  c.robotics = r.get<std::uint8_t>() == 1;
  c.eager = r.get<std::uint8_t>() == 1;
  c.order.resize(r.count(sizeof(std::int32_t)));
  for (int& p : c.order) p = r.get<std::int32_t>();
  c.nodes.resize(r.count(3 * sizeof(std::uint32_t)));
  for (SymbolicNode& n : c.nodes) {
    n.var = r.get<std::int32_t>();
    n.low = r.get<std::uint32_t>();
    n.high = r.get<std::uint32_t>();
  }
  c.z = r.get<std::uint32_t>();
  c.env_init = r.get<std::uint32_t>();
  c.sys_init = r.get<std::uint32_t>();
  for (auto* ids : {&c.env_trans, &c.sys_trans, &c.env_liveness, &c.sys_liveness}) *ids = get_ids(r);
  c.goals.resize(r.count(3 * sizeof(std::uint64_t)));
  for (SymbolicGoal& g : c.goals) {
    g.y = get_ids(r);
    g.x.resize(r.count(sizeof(std::uint64_t)));
    for (auto& layer : g.x) layer = get_ids(r);
    g.forced.resize(r.count(sizeof(std::uint8_t)));
    for (char& f : g.forced) f = static_cast<char>(r.get<std::uint8_t>());
    g.moves_down = get_ids(r);
    g.goal_moves = get_ids(r);
  }
  c.assumptions.resize(r.count(sizeof(std::uint32_t) + 2 * sizeof(std::uint64_t) + 2 * sizeof(std::int32_t)));
  for (SymbolicAssumption& a : c.assumptions) {
    a.root = r.get<std::uint32_t>();
    a.file = r.get_string();
    a.line = r.get<std::int32_t>();
    a.column = r.get<std::int32_t>();
    a.text = r.get_string();
  }
  return c;
}

}  // namespace

std::string encode_result(const SynthesisResult& result) {
  Writer w;
  w.put<std::uint8_t>(result.realizable ? 1 : 0);
  w.put<std::uint64_t>(result.stats.size());
  for (const SynthesisStat& s : result.stats) {
    w.put_string(s.name);
    w.put(s.value);
  }
  w.put<std::uint8_t>(result.controller ? 1 : 0);
  if (result.controller) put_controller(w, *result.controller);
  w.put<std::uint8_t>(result.symbolic ? 1 : 0);
  if (result.symbolic) put_symbolic(w, *result.symbolic);
  return w.take();
}

SynthesisResult decode_result(std::string_view bytes) {
  Reader r(bytes);
  SynthesisResult result;
  auto flag = [&r] {
    auto b = r.get<std::uint8_t>();
    if (b > 1) throw std::runtime_error("synthesis result: not a flag");
    return b == 1;
  };
  result.realizable = flag();
  result.stats.resize(r.count(sizeof(std::uint64_t) + sizeof(double)));
  for (SynthesisStat& s : result.stats) {
    s.name = r.get_string();
    s.value = r.get<double>();
  }
  if (flag()) result.controller = get_controller(r);
  if (flag()) result.symbolic = get_symbolic(r);
  r.expect_end();
  return result;
}

}  // namespace mnemo
