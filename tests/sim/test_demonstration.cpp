// The paper's demonstration (Sections V and VI), asserted from the trace of the synthesized restaurant
// (examples/restaurant) on the simulated robot: memory set by a sensor is forgotten during motion
// without the stay-there conditions, and kept with them.
#include <gtest/gtest.h>

#include <random>

#include "english/compile.hpp"
#include "exec/task_model.hpp"
#include "ltlmop/region_map.hpp"
#include "sim/simulate.hpp"
#include "synth/synthesis.hpp"

namespace mnemo {
namespace {

const std::string kExamples = std::string(MNEMO_SOURCE_DIR) + "/examples/restaurant/";

struct Restaurant {
  english::CompiledTask task;
  ltlmop::RegionMap map;
  Controller controller;

  explicit Restaurant(bool stay_there) {
    english::CompileOptions options;
    options.stay_there = stay_there;
    task = english::compile_task(kExamples + "restaurant.spec", options);
    map = task.decomposition.pieces;  // the map the controller runs on (as drawn: `decompose: False`)
    SynthesisResult s = synthesize(task.spec, {InitSemantics::Robotics, true});
    if (!s.realizable || !s.controller) throw std::runtime_error("the restaurant should be realizable");
    controller = std::move(*s.controller);
  }

  sim::SimulationResult run(const sim::Scenario& scenario, std::optional<std::uint64_t> seed = {}) const {
    sim::SimulationOptions options;
    options.spec = &task.spec;
    options.seed = seed;
    return sim::simulate(controller, task_execution_model(task), map, scenario, options);
  }
};

int column(const sim::SimulationResult& r, const std::string& name) {
  for (std::size_t i = 0; i < r.columns.size(); ++i)
    if (r.columns[i] == name) return static_cast<int>(i);
  throw std::runtime_error("no column " + name);
}

// The first time at or after `from` when the robot is physically in `region`, or -1.
double first_arrival(const sim::SimulationResult& r, const ltlmop::RegionMap& map, const std::string& region,
                     double from = 0) {
  for (const sim::TraceRow& row : r.trace)
    if (row.time >= from && row.region >= 0 && map.regions[static_cast<std::size_t>(row.region)].name == region)
      return row.time;
  return -1;
}

double first_rise(const sim::SimulationResult& r, const std::string& name) {
  int c = column(r, name);
  for (const sim::TraceRow& row : r.trace)
    if (row.values[static_cast<std::size_t>(c)]) return row.time;
  return -1;
}

TEST(Demonstration, AMomentaryOrderDuringMotionIsKeptWithTheStaysAndForgottenWithout) {
  sim::Scenario scenario = sim::read_scenario(kExamples + "order_pulse.json");

  sim::SimulationResult kept = Restaurant(true).run(scenario);
  EXPECT_TRUE(kept.violations.empty());
  double order = first_rise(kept, "order");
  ASSERT_GT(order, 0) << "the scenario's order pulse never happened";
  double memory = first_rise(kept, "m_order_kitchen");
  ASSERT_GE(memory, order) << "with the stays the order is remembered";
  EXPECT_LE(memory, order + 0.2) << "and at once, in a motionless step";
  EXPECT_GT(first_arrival(kept, Restaurant(true).map, "kitchen", order), order) << "then the robot goes to the kitchen";

  Restaurant forgetful(false);
  sim::SimulationResult lost = forgetful.run(scenario);
  ASSERT_GT(first_rise(lost, "order"), 0);
  EXPECT_LT(first_rise(lost, "m_order_kitchen"), 0) << "without the stays the memory never rises";
  EXPECT_GT(lost.rechoices_during_motion, 0) << "the executor chose again during the motion";
  // The order is forgotten altogether: the customer's patrol never ends (its memory is never reset),
  // and the kitchen is never the robot's goal. (The robot may still pass through the kitchen, the
  // hub between the dining rooms, while it patrols.)
  int customer = column(lost, "m_customer_order");
  EXPECT_TRUE(lost.trace.back().values[static_cast<std::size_t>(customer)]);
  EXPECT_FALSE(kept.trace.back().values[static_cast<std::size_t>(column(kept, "m_customer_order"))]);
}

TEST(Demonstration, ThePapersStory) {
  Restaurant restaurant(true);
  sim::SimulationResult r = restaurant.run(sim::read_scenario(kExamples + "story.json"));
  EXPECT_TRUE(r.violations.empty());
  auto in = [&](const std::string& region, double from = 0) { return first_arrival(r, restaurant.map, region, from); };

  double desk = in("check_in_desk");
  double truck_gone = 1.5;
  double dock = in("loading_dock");
  ASSERT_GT(desk, 0);
  ASSERT_GT(dock, 0);
  EXPECT_LT(desk, dock) << "check-in desk first";
  EXPECT_GT(dock, truck_gone) << "the truck seen on the way sends the robot to the dock after it is gone";
  EXPECT_GT(first_rise(r, "m_truck"), 0);

  // wear_tux never before the dock, always after.
  int tux = column(r, "wear_tux");
  for (const sim::TraceRow& row : r.trace) {
    bool wearing = row.values[static_cast<std::size_t>(tux)];
    if (row.time < dock) {
      EXPECT_FALSE(wearing) << "wear_tux at " << row.time;
    } else if (row.time > dock + 0.5) {
      EXPECT_TRUE(wearing) << "no wear_tux at " << row.time;
    }
  }

  // After the customer: a dining room is patrolled until the order, then the kitchen.
  double customer = first_rise(r, "customer");
  double order = first_rise(r, "order");
  ASSERT_GT(customer, 0);
  ASSERT_GT(order, customer);
  double dining = std::min({in("room1", customer) < 0 ? 1e9 : in("room1", customer),
                            in("room2", customer) < 0 ? 1e9 : in("room2", customer),
                            in("room3", customer) < 0 ? 1e9 : in("room3", customer)});
  EXPECT_LT(dining, order) << "the dining rooms are patrolled before the order";
  EXPECT_GT(in("kitchen", order), order) << "the order sends the robot to the kitchen";
}

// Many seeds of short random order pulses: how often an order is never remembered (its memory is not
// true during or just after the pulse). With the stays, never; without, counted and reported.
int forgotten_orders(const Restaurant& restaurant, std::uint64_t seed, int& pulses) {
  sim::Scenario scenario = sim::parse_scenario(R"({"duration": 300, "start": {"region": "entrance"}, "events": [
      {"sensor": "customer", "random": {"mean_gap": 30, "length": 0.3}},
      {"sensor": "order", "random": {"mean_gap": 12, "length": 0.1}}]})",
                                               "pulses.json");
  sim::SimulationResult r = restaurant.run(scenario, seed);
  EXPECT_TRUE(r.violations.empty());
  int order = column(r, "order"), memory = column(r, "m_order_kitchen");
  int forgotten = 0;
  for (std::size_t k = 1; k < r.trace.size(); ++k) {
    const sim::TraceRow& row = r.trace[k];
    bool rise = row.values[static_cast<std::size_t>(order)] && !r.trace[k - 1].values[static_cast<std::size_t>(order)];
    // An order sensed in the kitchen breaks the task's assumption ("if you were in kitchen then do not
    // order"): the controller owes nothing there.
    if (!rise || restaurant.map.regions[static_cast<std::size_t>(row.region)].name == "kitchen") continue;
    ++pulses;
    bool remembered = false;
    for (std::size_t j = k - 1; j < r.trace.size() && r.trace[j].time <= row.time + 0.3; ++j)
      remembered = remembered || r.trace[j].values[static_cast<std::size_t>(memory)];
    forgotten += remembered ? 0 : 1;
  }
  return forgotten;
}

TEST(Demonstration, WithTheStaysNoRandomOrderIsForgotten) {
  Restaurant with(true), without(false);
  int pulses_with = 0, pulses_without = 0, lost_with = 0, lost_without = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    lost_with += forgotten_orders(with, seed, pulses_with);
    lost_without += forgotten_orders(without, seed, pulses_without);
  }
  ASSERT_GT(pulses_with, 50);
  EXPECT_EQ(lost_with, 0) << "of " << pulses_with << " orders";
  std::cout << "[ forgetting ] with the stays " << lost_with << " of " << pulses_with
            << " orders forgotten; without them " << lost_without << " of " << pulses_without << "\n";
  EXPECT_GT(lost_without, 0) << "without the stays some order should be forgotten";
}

}  // namespace
}  // namespace mnemo
