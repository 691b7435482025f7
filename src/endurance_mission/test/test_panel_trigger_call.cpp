// The operator panel's request path (AsyncRequests running callTrigger, as a button press does)
// against fake_executive_services.py in the namespace "vehicle".
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <chrono>
#include <thread>

#include "endurance_mission/rviz/async_requests.h"
#include "endurance_mission/rviz/trigger_call.h"

using endurance_mission::panel::AsyncRequests;
using endurance_mission::panel::callTrigger;

namespace {

// Polls as the panel's refresh timer does until something finishes or `limit` passes.
std::vector<AsyncRequests::Finished> waitFor(AsyncRequests& q, double limit_s) {
  const auto end =
      AsyncRequests::Clock::now() + std::chrono::duration_cast<AsyncRequests::Clock::duration>(
                                        std::chrono::duration<double>(limit_s));
  std::vector<AsyncRequests::Finished> got;
  while (got.empty() && AsyncRequests::Clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    got = q.poll();
  }
  return got;
}

void press(AsyncRequests& q, const std::string& service, double timeout_s) {
  q.submit(
      service, [service] { return callTrigger("vehicle", service, 10.0); },
      std::chrono::duration<double>(timeout_s));
}

}  // namespace

TEST(PanelTriggerCall, TheExecutivesRefusalAndItsReasonComeBack) {
  AsyncRequests q;
  press(q, "mission/pause", 15.0);
  const auto got = waitFor(q, 20.0);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].label, "mission/pause");
  EXPECT_TRUE(got[0].outcome.answered);
  EXPECT_FALSE(got[0].outcome.success);
  EXPECT_EQ(got[0].outcome.message,
            "cannot pause in PROFILE (an action is running: abort to home instead)");
}

TEST(PanelTriggerCall, AnAcceptedRequest) {
  const auto o = callTrigger("vehicle", "mission/start", 10.0);
  EXPECT_TRUE(o.answered);
  EXPECT_TRUE(o.success);
  EXPECT_EQ(o.message, "started: descending from the melt hole");
}

TEST(PanelTriggerCall, AServiceNobodyOffersIsSaidSo) {
  const auto o = callTrigger("vehicle", "mission/skip_point", 0.5);
  EXPECT_FALSE(o.answered);
  EXPECT_EQ(o.message, "/vehicle/mission/skip_point not available");
  // in another namespace the same request finds no executive either
  EXPECT_FALSE(callTrigger("other_vehicle", "mission/start", 0.5).answered);
}

TEST(PanelTriggerCall, AHungExecutiveTimesOutWithoutBlockingThePoller) {
  AsyncRequests q;
  const auto t0 = AsyncRequests::Clock::now();
  press(q, "mission/resume", 2.0);
  EXPECT_LT(std::chrono::duration<double>(AsyncRequests::Clock::now() - t0).count(), 0.5);
  const auto got = waitFor(q, 10.0);
  const double waited = std::chrono::duration<double>(AsyncRequests::Clock::now() - t0).count();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_FALSE(got[0].outcome.answered);
  EXPECT_EQ(got[0].outcome.message, "no answer within 2.0 s");
  EXPECT_GE(waited, 2.0);
  EXPECT_LT(waited, 5.0);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_panel_trigger_call");
  ros::NodeHandle nh;  // keeps the node alive between the tests' calls
  return RUN_ALL_TESTS();
}
