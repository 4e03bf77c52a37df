// A synthesis result as bytes, for handing it from a child process to its parent (portfolio.hpp).
//
// Compact rather than readable: a controller of amba_03 has a million states of 60 propositions,
// which as JSON (nlohmann's tree) would take gigabytes in memory; here a valuation is packed 8 to a
// byte. decode_result(encode_result(r)) gives r back, field for field; bytes that are not an
// encoding (truncated, or trailing garbage) make decode_result throw std::runtime_error.
#pragma once

#include <string>
#include <string_view>

#include "synth/synthesis.hpp"

namespace mnemo {

std::string encode_result(const SynthesisResult& result);
SynthesisResult decode_result(std::string_view bytes);

}  // namespace mnemo
