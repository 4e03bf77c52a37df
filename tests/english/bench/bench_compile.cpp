// How long compiling a task takes (an LTLMoP-size spec must take a few milliseconds): from the files
// (reading .spec and .regions included) and from files already read (the compiler alone).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <vector>

#include "english/compile.hpp"

namespace {

std::vector<std::pair<std::string, std::string>> tasks() {
  std::string corpus = std::string(MNEMO_SHARED_DIR) + "/corpus/ltlmop/";
  std::string examples = std::string(MNEMO_SOURCE_DIR) + "/examples/restaurant/";
  std::vector<std::pair<std::string, std::string>> out = {
      {"restaurant", examples + "restaurant.spec"},
      {"restaurant_explicit", examples + "restaurant_explicit.spec"},
      {"firefighting", corpus + "firefighting/firefighting.spec"},
      {"meals", corpus + "DeliverMeals/meals.spec"},
      {"linefollower", corpus + "lineFollower/linefollower.spec"},
      {"robotWaiter", corpus + "robotWaiter/robotWaiter.spec"},
      {"unsynth_simple", corpus + "unsynth/unsynth_simple.spec"},
      {"grocery", corpus + "grocery/grocery.spec"},
  };
  std::erase_if(out, [](const auto& t) { return !std::filesystem::exists(t.second); });
  return out;
}

void compile_from_files(benchmark::State& state, const std::string& path) {
  std::size_t requirements = 0;
  for (auto _ : state) {
    auto task = mnemo::english::compile_task(path);
    requirements = 0;
    for (mnemo::Part p : mnemo::kAllParts) requirements += task.spec[p].size();
    benchmark::DoNotOptimize(task);
  }
  state.counters["requirements"] = static_cast<double>(requirements);
}

void compile_in_memory(benchmark::State& state, const std::string& path) {
  auto file = mnemo::ltlmop::read_spec_file(path);
  auto map = mnemo::ltlmop::read_region_map(file.region_path());
  for (auto _ : state) benchmark::DoNotOptimize(mnemo::english::compile_spec(file, map));
}

const bool registered = [] {
  for (const auto& [name, path] : tasks()) {
    benchmark::RegisterBenchmark(("compile_task/" + name).c_str(), compile_from_files, path)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("compile_spec/" + name).c_str(), compile_in_memory, path)
        ->Unit(benchmark::kMicrosecond);
  }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
