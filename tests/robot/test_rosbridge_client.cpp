// The rosbridge v2 client against the stand-in server: the protocol's ops both ways, malformed and
// wrong messages ignored, a dropped link reconnected with everything subscribed and advertised again.
#include <gtest/gtest.h>

#include "robot/rosbridge_client.hpp"
#include "stand_in.hpp"

namespace mnemo::robot {
namespace {

using test::eventually;
using test::StandInRobot;

TEST(RosbridgeClient, SubscribesPublishesAndCallsServices) {
  StandInRobot server;
  server.set_topic("/order", {{"data", true}});
  RosbridgeClient client(server.url());
  client.subscribe("/order", "std_msgs/Bool");
  client.advertise("/wear_tux", "std_msgs/Bool");
  ASSERT_TRUE(client.wait_connected(5));
  ASSERT_TRUE(eventually([&] { return client.latest("/order").has_value(); }, 5));
  EXPECT_EQ(client.latest("/order")->msg, (nlohmann::json{{"data", true}}));
  EXPECT_TRUE(client.publish("/wear_tux", {{"data", true}}));
  EXPECT_TRUE(client.call_service("/navigate_to_pose/_action/cancel_goal", nlohmann::json::object()));
  ASSERT_TRUE(eventually([&] { return server.published("/wear_tux").size() == 1 && server.cancels() == 1; }, 5));
  EXPECT_EQ(server.published("/wear_tux")[0].message, (nlohmann::json{{"data", true}}));
  bool advertised = false, subscribed = false;
  for (const auto& r : server.received()) {
    if (r.message.value("op", "") == "advertise" && r.message.value("topic", "") == "/wear_tux") advertised = true;
    if (r.message.value("op", "") == "subscribe" && r.message.value("type", "") == "std_msgs/Bool") subscribed = true;
  }
  EXPECT_TRUE(advertised);
  EXPECT_TRUE(subscribed);
}

// A run's shutdown publishes every action's safe value and then the robot, with its client, is
// gone at once: what was sent before the client ends must reach the server, not die in its queue.
TEST(RosbridgeClient, WhatWasSentBeforeTheClientEndsIsWritten) {
  StandInRobot server;
  {
    RosbridgeClient client(server.url());
    client.advertise("/wear_tux", "std_msgs/Bool");
    ASSERT_TRUE(client.wait_connected(5));
    EXPECT_TRUE(client.call_service("/navigate_to_pose/_action/cancel_goal", nlohmann::json::object()));
    for (int i = 0; i < 200; ++i) EXPECT_TRUE(client.publish("/wear_tux", {{"data", i % 2 == 0}}));
  }
  ASSERT_TRUE(eventually([&] { return server.published("/wear_tux").size() == 200; }, 5))
      << server.published("/wear_tux").size() << " of 200 arrived";
  EXPECT_EQ(server.published("/wear_tux").back().message, (nlohmann::json{{"data", false}})) << "the last one last";
  EXPECT_EQ(server.cancels(), 1);
}

TEST(RosbridgeClient, MalformedMessagesAreLoggedAndIgnored) {
  StandInRobot server;
  RosbridgeClient client(server.url());
  client.subscribe("/order", "std_msgs/Bool");
  ASSERT_TRUE(client.wait_connected(5));
  ASSERT_TRUE(eventually([&] { return server.received().size() >= 1; }, 5));
  server.send_raw("{not json");
  server.send_raw(R"({"topic": "/order"})");
  server.send_raw(R"({"op": "publish", "topic": "/order"})");
  server.send_raw(R"([1, 2, 3])");
  server.send_raw(std::string(3, '\xff'));
  server.set_topic("/order", {{"data", false}});
  ASSERT_TRUE(eventually([&] { return client.latest("/order").has_value(); }, 5));
  std::vector<std::string> log;
  ASSERT_TRUE(eventually([&] {
    for (auto& l : client.take_log()) log.push_back(l);
    return log.size() >= 5;
  }, 5));
  EXPECT_NE(log[0].find("not a JSON object"), std::string::npos) << log[0];
  EXPECT_NE(log[1].find("without \"op\""), std::string::npos) << log[1];
  EXPECT_NE(log[2].find("without \"topic\" or \"msg\""), std::string::npos) << log[2];
  EXPECT_TRUE(client.connected());
}

TEST(RosbridgeClient, ReconnectsAfterADropAndSubscribesAgain) {
  StandInRobot server;
  RosbridgeClient client(server.url(), {0.5, 0.02, 0.2});
  client.subscribe("/amcl_pose", "geometry_msgs/PoseWithCovarianceStamped");
  ASSERT_TRUE(client.wait_connected(5));
  ASSERT_TRUE(eventually([&] { return client.latest("/amcl_pose").has_value(); }, 5));
  server.drop_connections(0.3);
  ASSERT_TRUE(eventually([&] { return !client.connected(); }, 5));
  EXPECT_FALSE(client.publish("/cmd_vel", nlohmann::json::object())) << "nothing is queued for later";
  ASSERT_TRUE(eventually([&] { return client.connected() && client.connections() >= 2; }, 10));
  const auto since = client.connected_since();
  ASSERT_TRUE(eventually([&] {
    auto m = client.latest("/amcl_pose");
    return m && m->arrived > since;
  }, 5)) << "the pose comes again: the subscription was sent again";
  EXPECT_GE(server.connections(), 2);
}

TEST(RosbridgeClient, ABadUrlIsRefusedAndAnAbsentServerIsRetriedQuietly) {
  EXPECT_THROW(RosbridgeClient("http://127.0.0.1:9090"), std::invalid_argument);
  EXPECT_THROW(RosbridgeClient("ws://127.0.0.1:port"), std::invalid_argument);
  int port = 0;
  {
    StandInRobot server;  // a port that was just free
    port = std::stoi(server.url().substr(server.url().rfind(':') + 1));
  }
  RosbridgeClient client("ws://127.0.0.1:" + std::to_string(port), {0.2, 0.01, 0.05});
  EXPECT_FALSE(client.wait_connected(0.5));
  const auto log = client.take_log();
  ASSERT_FALSE(log.empty());
  EXPECT_LE(log.size(), 2u) << "a refused connection is said once, not at every retry";
}

}  // namespace
}  // namespace mnemo::robot
