// Which strategy a controller is extracted with, from the same winning region (the verdict and Z
// never depend on it; only the layers kept for extraction, and with them the moves, do).
//
//   standard  the layers of the fixpoint's last round (Bloem et al., JCSS 2012): correct, but a
//             state may wait for an environment liveness although it could force its goal alone.
//   eager     eager_layers.hpp: forced progress first, waiting only where no such move exists,
//             and then where the environment's help suffices at once (cooperative waiting).
#pragma once

#include <optional>
#include <string>

namespace mnemo {

enum class StrategyKind { Eager, Standard };

inline const char* strategy_name(StrategyKind k) { return k == StrategyKind::Eager ? "eager" : "standard"; }

inline std::optional<StrategyKind> parse_strategy_kind(const std::string& s) {
  if (s == "eager") return StrategyKind::Eager;
  if (s == "standard") return StrategyKind::Standard;
  return std::nullopt;
}

}  // namespace mnemo
