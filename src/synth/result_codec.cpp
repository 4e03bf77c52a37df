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
    s.successors.resize(r.count(sizeof(std::int32_t)));
    for (int& t : s.successors) t = r.get<std::int32_t>();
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
  r.expect_end();
  return result;
}

}  // namespace mnemo
