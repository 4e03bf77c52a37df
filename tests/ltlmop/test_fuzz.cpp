// Bad input never crashes or hangs the readers: random mutations of real files either read or
// throw InputError (anything else fails the test; ASan and UBSan watch the rest).
#include <random>

#include <gtest/gtest.h>

#include "corpus.hpp"
#include "io/text_file.hpp"
#include "ltlmop/jtlv.hpp"
#include "ltlmop/region_encoding.hpp"
#include "ltlmop/region_map.hpp"
#include "ltlmop/spec_file.hpp"

namespace mnemo::ltlmop {
namespace {

std::string mutate(const std::string& text, std::mt19937& rng) {
  static const std::string alphabet = "\t\n :,=#[]{}\"0123456789-.eabprx!&|()<>";
  std::string out = text;
  int edits = 1 + static_cast<int>(rng() % 4);
  for (int i = 0; i < edits && !out.empty(); ++i) {
    std::size_t at = rng() % out.size();
    switch (rng() % 3) {
      case 0: out.erase(at, 1 + rng() % 8); break;
      case 1: out.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
      default: out[at] = alphabet[rng() % alphabet.size()]; break;
    }
  }
  return out;
}

template <class Read>
void fuzz(const std::vector<std::string>& inputs, int rounds, Read read) {
  std::mt19937 rng(2012);
  for (const auto& input : inputs) {
    for (int r = 0; r < rounds; ++r) {
      std::string text = mutate(input, rng);
      try {
        read(text);
      } catch (const InputError&) {
      }
    }
  }
}

std::vector<std::string> contents(const std::string& extension) {
  std::vector<std::string> out;
  for (const auto& f : test::corpus_files(extension)) out.push_back(read_text_file(f));
  return out;
}

TEST(Fuzz, SpecFiles) {
  auto inputs = contents(".spec");
  if (inputs.empty()) GTEST_SKIP() << "no LTLMoP corpus";
  fuzz(inputs, 150, [](const std::string& t) { parse_spec_file(t, "f.spec"); });
}

TEST(Fuzz, RegionFilesAndTheirEncoding) {
  auto inputs = contents(".regions");
  inputs.push_back(read_text_file(std::string(MNEMO_SOURCE_DIR) + "/examples/restaurant/restaurant.regions"));
  fuzz(inputs, 80, [](const std::string& t) {
    RegionMap m = parse_region_map(t, "f.regions");
    Gr1Spec spec;
    RegionEncoding enc(m, spec);
    enc.add_topology(spec);
  });
}

TEST(Fuzz, JtlvFiles) {
  Gr1Spec s;
  s.add_variable("person", Owner::Env);
  s.add_variable("bit0", Owner::Sys);
  s.add_variable("radio", Owner::Sys);
  s[Part::EnvInit].push_back({f_not(f_atom(0)), {}, -1});
  s[Part::SysTrans].push_back({f_implies(f_atom(1), f_or(f_atom(1, true), f_not(f_atom(2, true)))), {}, -1});
  s[Part::SysLiveness].push_back({f_iff(f_atom(1), f_atom(0)), {}, -1});
  JtlvInput files = write_jtlv(s);
  fuzz({files.ltl}, 500, [&](const std::string& t) { parse_jtlv(files.smv, "f.smv", t, "f.ltl"); });
  fuzz({files.smv}, 200, [&](const std::string& t) { parse_jtlv(t, "f.smv", files.ltl, "f.ltl"); });
}

}  // namespace
}  // namespace mnemo::ltlmop
