// ManualSensors against a small explicit oracle: random pulses and switches, read at random times.
#include <gtest/gtest.h>

#include <random>

#include "sim/manual_sensors.hpp"

namespace mnemo::sim {
namespace {

TEST(ManualSensors, PulsesHoldTheirLengthAndAreReadAtLeastOnce) {
  ManualSensors s({"order"});
  EXPECT_FALSE(s.read("order"));
  s.advance(1.0);
  s.pulse("order", 0.2);
  s.advance(1.1);
  EXPECT_TRUE(s.read("order"));
  s.advance(1.25);
  EXPECT_FALSE(s.read("order"));
  s.pulse("order", 0.0);  // shorter than any tick: seen once all the same
  s.advance(1.3);
  EXPECT_TRUE(s.read("order"));
  EXPECT_FALSE(s.read("order"));
  EXPECT_THROW(s.pulse("odrer", 1), std::invalid_argument);
  EXPECT_THROW(s.pulse("order", -1), std::invalid_argument);
}

TEST(ManualSensors, RandomPulsesAndSwitchesMatchAnOracle) {
  std::mt19937 random(3);
  const std::vector<std::string> names = {"a", "b"};
  for (int run = 0; run < 50; ++run) {
    ManualSensors s(names);
    std::map<std::string, std::vector<std::pair<double, double>>> pulses;  // [from, to)
    std::map<std::string, bool> switched, unread;
    double t = 0;
    for (int step = 0; step < 100; ++step) {
      t += 0.05 * (random() % 3);
      s.advance(t);
      const std::string& n = names[random() % 2];
      switch (random() % 4) {
        case 0: {
          double length = 0.05 * (random() % 6);
          s.pulse(n, length);
          pulses[n].push_back({t, t + length});
          unread[n] = true;
          break;
        }
        case 1: {
          bool v = random() % 2;
          s.set(n, v);
          switched[n] = v;
          break;
        }
        default: {
          bool expected = switched[n] || unread[n];
          for (auto [from, to] : pulses[n]) expected = expected || (from <= t && t < to);
          ASSERT_EQ(s.read(n), expected) << "run " << run << " step " << step;
          unread[n] = false;
        }
      }
    }
  }
}

}  // namespace
}  // namespace mnemo::sim
