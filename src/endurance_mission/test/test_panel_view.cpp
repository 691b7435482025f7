// The operator panel's text and request logic, without ROS or Qt.
#include <gtest/gtest.h>

#include <future>
#include <thread>

#include "endurance_mission/rviz/async_requests.h"
#include "endurance_mission/rviz/panel_view.h"

using endurance_mission::panel::AsyncRequests;
using endurance_mission::panel::describe;
using endurance_mission::panel::formatDuration;
using endurance_mission::panel::makeView;
using endurance_mission::panel::offered;
using endurance_mission::panel::Outcome;
using endurance_mission::panel::PanelState;
using endurance_mission::panel::Request;

namespace {

PanelState transit() {
  PanelState s;
  s.plan_name = "west_lobe";
  s.state = "TRANSIT";
  s.previous_state = "DESCEND_FROM_HOLE";
  s.reason = "to point 2";
  s.time_in_state = 42.0;
  s.elapsed = 3725.0;
  s.point_index = 2;
  s.points_total = 8;
  s.casts_done = 2;
  s.points_skipped = 0;
  s.ice_pick = "IDLE";
  s.nav_mode = "AIDED";
  s.horizontal_sigma = 1.24;
  s.distance_travelled = 1234.4;
  s.battery_wh = 800.0;
  s.energy_used_wh = 188.0;
  s.energy_left_wh = 612.0;
  s.energy_reserve_wh = 120.0;
  for (int i = 0; i < 7; ++i) s.notes.push_back("note " + std::to_string(i));
  return s;
}

}  // namespace

TEST(PanelView, ShowsTheStateWithItsReasonAndNumbers) {
  const auto v = makeView(transit(), 0.4, 3.0);
  EXPECT_TRUE(v.have_state);
  EXPECT_FALSE(v.stale);
  EXPECT_EQ(v.state, "TRANSIT");
  EXPECT_EQ(v.reason, "to point 2");
  EXPECT_EQ(v.age, "state 0.4 s old");
  EXPECT_EQ(v.timing, "in state 42 s (from DESCEND_FROM_HOLE), mission 1:02:05, plan west_lobe");
  EXPECT_EQ(v.navigation, "AIDED, drift 1.2 m (1 sigma)");
  EXPECT_EQ(v.energy, "612 of 800 Wh left (used 188, reserve 120)");
  EXPECT_NEAR(v.energy_fraction, 612.0 / 800.0, 1e-12);
  EXPECT_NEAR(v.reserve_fraction, 120.0 / 800.0, 1e-12);
  EXPECT_FALSE(v.below_reserve);
  EXPECT_EQ(v.progress, "point 3 of 8, 2 casts done, 0 skipped, 1234 m travelled");
  EXPECT_EQ(v.ice_pick, "IDLE");
  ASSERT_EQ(v.notes.size(), 5u);  // the latest five, newest last
  EXPECT_EQ(v.notes.front(), "note 2");
  EXPECT_EQ(v.notes.back(), "note 6");
  const std::string text = describe(v);
  EXPECT_NE(text.find("state: TRANSIT\n"), std::string::npos) << text;
  EXPECT_NE(text.find("reason: to point 2\n"), std::string::npos) << text;
  EXPECT_NE(text.find("note: note 6\n"), std::string::npos) << text;
}

TEST(PanelView, StaleAndMissingStateAreSaid) {
  const auto stale = makeView(transit(), 12.3, 3.0);
  EXPECT_TRUE(stale.stale);
  EXPECT_EQ(stale.age, "no state for 12 s");
  EXPECT_EQ(stale.state, "TRANSIT");  // the last one known stays visible, greyed out
  EXPECT_NE(describe(stale).find("(stale)"), std::string::npos);

  const auto none = makeView(std::nullopt, 0.0, 3.0);
  EXPECT_FALSE(none.have_state);
  EXPECT_TRUE(none.stale);
  EXPECT_EQ(none.age, "no state received");
  EXPECT_EQ(describe(none), "state: -\nage: no state received (stale)\n");
}

TEST(PanelView, EnergyBelowReserveAndDegenerateNumbers) {
  PanelState s = transit();
  s.energy_left_wh = 100.0;
  auto v = makeView(s, 0.0, 3.0);
  EXPECT_TRUE(v.below_reserve);
  EXPECT_NE(v.energy.find("BELOW RESERVE"), std::string::npos);
  s.battery_wh = 0.0;  // not configured: no bar rather than a division by zero
  s.energy_left_wh = -5.0;
  v = makeView(s, 0.0, 3.0);
  EXPECT_EQ(v.energy_fraction, 0.0);
  EXPECT_EQ(v.reserve_fraction, 0.0);
  s.points_total = 0;
  s.nav_mode.clear();
  v = makeView(s, 0.0, 3.0);
  EXPECT_EQ(v.progress.rfind("no points", 0), 0u);
  EXPECT_EQ(v.navigation.rfind("NONE", 0), 0u);
  EXPECT_EQ(formatDuration(-1.0), "-");
  EXPECT_EQ(formatDuration(59.9), "0:00:59");
}

TEST(PanelView, RequestsOfferedAsTheExecutiveAcceptsThem) {
  EXPECT_TRUE(offered(Request::START, "IDLE", true));
  EXPECT_FALSE(offered(Request::START, "TRANSIT", true));
  for (const char* s : {"TRANSIT", "RETURN", "ICE_PICK"}) {
    EXPECT_TRUE(offered(Request::PAUSE, s, true)) << s;
  }
  EXPECT_FALSE(offered(Request::PAUSE, "PROFILE", true));
  EXPECT_FALSE(offered(Request::PAUSE, "DOCK", true));
  EXPECT_TRUE(offered(Request::RESUME, "PAUSED", true));
  EXPECT_FALSE(offered(Request::RESUME, "TRANSIT", true));
  EXPECT_TRUE(offered(Request::SKIP_POINT, "PROFILE", true));
  EXPECT_FALSE(offered(Request::SKIP_POINT, "RETURN", true));
  EXPECT_TRUE(offered(Request::RESTART_SEARCH, "HOLD", true));
  EXPECT_FALSE(offered(Request::RESTART_SEARCH, "DOCK", true));
  // abort is never withheld; without a fresh state every request goes to the executive
  for (const char* s : {"IDLE", "DONE", "ABORTED", "DOCK", "PROFILE"}) {
    EXPECT_TRUE(offered(Request::ABORT, s, true)) << s;
  }
  EXPECT_TRUE(offered(Request::START, "TRANSIT", false));
  EXPECT_TRUE(offered(Request::RESUME, "-", false));
}

TEST(AsyncRequests, AnswersArriveOnPollWithoutBlockingTheCaller) {
  AsyncRequests q;
  std::promise<void> release;
  std::shared_future<void> go = release.get_future().share();
  const auto t0 = AsyncRequests::Clock::now();
  q.submit(
      "mission/pause",
      [go] {
        go.wait();
        return Outcome{true, false, "cannot pause in PROFILE"};
      },
      std::chrono::seconds(5), t0);
  // submit returned while the call waits
  EXPECT_EQ(q.pending(), 1u);
  EXPECT_TRUE(q.poll(t0).empty());
  release.set_value();
  std::vector<AsyncRequests::Finished> got;
  for (int i = 0; i < 200 && got.empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    got = q.poll(t0);
  }
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].label, "mission/pause");
  EXPECT_TRUE(got[0].outcome.answered);
  EXPECT_FALSE(got[0].outcome.success);
  EXPECT_EQ(got[0].outcome.message, "cannot pause in PROFILE");
  EXPECT_EQ(q.pending(), 0u);
}

TEST(AsyncRequests, ACallWithoutAnswerTimesOutOnceAndItsLateAnswerIsDropped) {
  AsyncRequests q;
  std::promise<void> release;
  std::shared_future<void> go = release.get_future().share();
  const auto t0 = AsyncRequests::Clock::now();
  q.submit(
      "mission/resume",
      [go] {
        go.wait();
        return Outcome{true, true, "late"};
      },
      std::chrono::milliseconds(1500), t0);
  q.submit(
      "mission/start",
      [] {
        return Outcome{true, true, ""};
      },
      std::chrono::seconds(5), t0);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const auto got = q.poll(t0 + std::chrono::seconds(2));
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].label, "mission/resume");
  EXPECT_FALSE(got[0].outcome.answered);
  EXPECT_EQ(got[0].outcome.message, "no answer within 1.5 s");
  EXPECT_EQ(got[1].label, "mission/start");
  EXPECT_TRUE(got[1].outcome.success);
  release.set_value();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_TRUE(q.poll(t0 + std::chrono::seconds(3)).empty());
}

TEST(AsyncRequests, AThrowingCallIsReportedAsNoAnswer) {
  AsyncRequests q;
  q.submit(
      "mission/abort", []() -> Outcome { throw std::runtime_error("bad name"); },
      std::chrono::seconds(5));
  std::vector<AsyncRequests::Finished> got;
  for (int i = 0; i < 200 && got.empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    got = q.poll();
  }
  ASSERT_EQ(got.size(), 1u);
  EXPECT_FALSE(got[0].outcome.answered);
  EXPECT_EQ(got[0].outcome.message, "call failed: bad name");
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
