#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <functional>
#include <string>

#include "endurance_sonde/profiler.h"

namespace endurance_sonde {
namespace {
// An idealised winch (first-order velocity lag) and sonde hanging straight under an ice-picked
// vehicle; faults are injected through the public knobs. The physical plant lives in the cast
// simulation tests; this one isolates the state machine.
struct SimpleCast {
  ProfilerConfig config;
  double bottom = 20.0;        // [m]
  double vehicle_depth = 4.0;  // [m]
  double payout = 0.0;         // [m]
  double rate = 0.0;           // [m/s]
  double t = 0.0;              // [s]
  bool altimeter_on = true;
  // The mission's ice-pick state, one per tick while `ice_pick_publishing`: SETTLED while
  // `ice_picked`, else `ice_pick_state` with `ice_pick_reason`.
  bool ice_picked = true;
  bool ice_pick_publishing = true;
  std::string ice_pick_state = "RISING";
  std::string ice_pick_reason = "vertical thrusters idle: floating up";
  bool vehicle_publishing = true;  // false: no new vehicle depth (it goes stale)
  bool spooler_fault = false;
  bool frozen = false;           // the drum does not move (snag)
  bool slack = false;            // no cable tension (sonde resting somewhere)
  double max_rate_seen = 0.0;    // [m/s] while paying out
  double max_payout_seen = 0.0;  // [m]
  bool led_seen = false;
  unsigned images = 0;
  double led_first_on = -1.0;  // [s] first command with the LED on
  double first_image = -1.0;   // [s] first picture trigger
  bool image_unlit = false;    // a trigger with the LED off
  // The drive line's latency: the spooler state is the drum's payout `state_latency` ago, and
  // carries that time of validity when `report_measured`.
  double state_latency = 0.0;  // [s]
  bool report_measured = true;
  std::deque<std::pair<double, double>> drum;  // (t, payout)
  SpoolCommandOut last_cmd;
  std::unique_ptr<Profiler> profiler;

  SimpleCast() {
    config.estimator.altimeter_offset = 0.3;
    profiler = std::make_unique<Profiler>(config);
  }
  void rebuild() { profiler = std::make_unique<Profiler>(config); }
  double sondeDepth() const { return vehicle_depth + config.spooler_depth_offset + payout; }
  double trueHeight() const { return bottom - sondeDepth() - 0.3; }

  void tick(double dt = 0.05) {
    t += dt;
    if (vehicle_publishing) {
      VehicleInput v;
      v.stamp = t;
      v.valid = true;
      v.depth = vehicle_depth;
      profiler->updateVehicle(v);
    }
    if (ice_pick_publishing) {
      IcePickInput ip;
      ip.stamp = t;
      ip.valid = true;
      ip.settled = ice_picked;
      ip.state = ice_picked ? "SETTLED" : ice_pick_state;
      ip.reason = ice_picked ? "touching and still" : ice_pick_reason;
      profiler->updateIcePick(ip);
    }
    // 10 Hz sensors on every other tick.
    if (std::fmod(t + 1e-9, 0.1) < 0.05) {
      SondeSampleData s;
      s.stamp = t;
      s.depth = sondeDepth();
      for (size_t k = 0; k < kInstrumentCount; ++k) s.values[k] = s.depth * (k + 1);
      profiler->addSample(s);
      profiler->addAltimeter(t, trueHeight(), altimeter_on);
    }
    SpoolerInput sp;
    sp.stamp = t;
    sp.valid = true;
    sp.fault = spooler_fault;
    sp.payout = payout;
    if (state_latency > 0.0) {
      drum.emplace_back(t, payout);
      while (drum.size() > 1 && drum[1].first <= t - state_latency + 1e-9) drum.pop_front();
      sp.payout = drum.front().second;
      if (report_measured) sp.measured = drum.front().first;
    }
    sp.payout_rate = rate;
    const double weight = slack ? 0.0 : config.sonde_wet_weight;
    sp.motor_current = weight * profiler->kinematics().effectiveRadius(payout) /
                       (config.motor_torque_constant * config.spool.gear_ratio);
    last_cmd = profiler->step(sp);
    const double cmd_rate =
        last_cmd.mode == SpoolCommandOut::Mode::VELOCITY ? last_cmd.payout_rate : 0.0;
    if (!frozen) {
      rate += (cmd_rate - rate) * std::min(1.0, dt / 0.1);
      payout += rate * dt;
    } else {
      rate = 0.0;
    }
    max_rate_seen = std::max(max_rate_seen, rate);
    max_payout_seen = std::max(max_payout_seen, payout);
    led_seen = led_seen || last_cmd.led_on;
    images += last_cmd.capture_image ? 1 : 0;
    if (last_cmd.led_on && led_first_on < 0.0) led_first_on = t;
    if (last_cmd.capture_image && first_image < 0.0) first_image = t;
    image_unlit = image_unlit || (last_cmd.capture_image && !last_cmd.led_on);
  }

  // Runs until the profiler is no longer active or `until` returns true.
  void run(double max_time, const std::function<bool()>& until = nullptr) {
    const double end = t + max_time;
    while (t < end && profiler->active()) {
      tick();
      if (until && until()) return;
    }
  }

  bool start(const ProfileGoal& goal = ProfileGoal()) {
    std::string error;
    tick();
    return profiler->startCast(goal, t, &error);
  }
};
}  // namespace

TEST(ProfilerGoal, DefaultsAreApplied) {
  Profiler p;
  ProfileGoal g;
  ProfileGoal n;
  ASSERT_EQ(p.validateGoal(g, &n), "");
  EXPECT_DOUBLE_EQ(n.target_height, 1.0);
  EXPECT_DOUBLE_EQ(n.bin_size, 0.1);
  EXPECT_DOUBLE_EQ(n.descent_speed, p.config().default_descent_speed);
  EXPECT_DOUBLE_EQ(n.ascent_speed, p.config().default_ascent_speed);
  EXPECT_DOUBLE_EQ(n.max_payout, p.config().spool.cable_length - p.config().cable_reserve);
}

TEST(ProfilerGoal, BadGoalsRejectedNamingFieldAndRange) {
  Profiler p;
  struct Case {
    std::function<void(ProfileGoal&)> set;
    const char* field;
  };
  const Case cases[] = {
      {[](ProfileGoal& g) { g.target_height = std::nan(""); }, "target_height"},
      {[](ProfileGoal& g) { g.target_height = -1.0; }, "target_height"},
      {[](ProfileGoal& g) { g.target_height = 0.1; }, "target_height"},
      {[](ProfileGoal& g) { g.max_payout = -2.0; }, "max_payout"},
      {[](ProfileGoal& g) { g.max_payout = 500.0; }, "max_payout"},
      {[](ProfileGoal& g) { g.max_payout = INFINITY; }, "max_payout"},
      {[](ProfileGoal& g) { g.descent_speed = -0.1; }, "descent_speed"},
      {[](ProfileGoal& g) { g.descent_speed = 5.0; }, "descent_speed"},
      {[](ProfileGoal& g) { g.ascent_speed = std::nan(""); }, "ascent_speed"},
      {[](ProfileGoal& g) { g.bin_size = 7.0; }, "bin_size"},
      {[](ProfileGoal& g) { g.bin_size = -0.1; }, "bin_size"},
  };
  for (const Case& c : cases) {
    ProfileGoal g;
    c.set(g);
    std::string error;
    EXPECT_FALSE(p.startCast(g, 0.0, &error)) << c.field;
    EXPECT_NE(error.find(c.field), std::string::npos) << error;
    EXPECT_NE(error.find("allowed"), std::string::npos) << error;
    EXPECT_EQ(p.phase(), Phase::IDLE);
  }
}

TEST(ProfilerConfigCheck, BadParameterNamed) {
  ProfilerConfig c;
  c.min_clearance = -1.0;
  EXPECT_NE(validateProfilerConfig(c).find("min_clearance"), std::string::npos);
  EXPECT_THROW(Profiler{c}, std::invalid_argument);
  c = ProfilerConfig();
  c.default_descent_speed = 2.0;  // above the winch limit
  EXPECT_NE(validateProfilerConfig(c).find("default_descent_speed"), std::string::npos);
}

TEST(Profiler, NominalCastStopsAtOneMetreImagesAndStows) {
  SimpleCast sim;
  sim.profiler->setBottomPrior(0.0, 20.3, 0.5, BottomSource::DVL_ALTITUDE);
  ASSERT_TRUE(sim.start());
  double height_at_turn = -1.0;
  sim.run(600.0, [&] {
    if (height_at_turn < 0.0 && sim.profiler->phase() == Phase::IMAGING)
      height_at_turn = sim.trueHeight();
    return false;
  });
  const ProfileResult& r = sim.profiler->result();
  EXPECT_EQ(r.outcome, Outcome::SUCCEEDED) << r.message;
  EXPECT_NEAR(height_at_turn, 1.0, 0.05);
  EXPECT_NEAR(r.final_height, 1.0, 0.05);
  EXPECT_EQ(r.final_estimator_state, EstimatorState::ALTIMETER_LOCKED);
  EXPECT_EQ(r.images_taken, 11u);  // every 0.1 m over 1 m of rise, both ends
  EXPECT_EQ(sim.images, 11u);
  EXPECT_TRUE(sim.led_seen);
  // The lamp is on led_warmup before the first picture, and on for every picture.
  EXPECT_GE(sim.first_image - sim.led_first_on, sim.config.led_warmup - 1e-9);
  EXPECT_FALSE(sim.image_unlit);
  EXPECT_FALSE(sim.last_cmd.led_on);
  EXPECT_EQ(sim.last_cmd.mode, SpoolCommandOut::Mode::STOP);
  EXPECT_NEAR(sim.payout, 0.0, 0.03);
  EXPECT_LE(sim.max_rate_seen, 0.25 * 1.05);
  EXPECT_NEAR(r.deepest_depth, 20.0 - 1.3, 0.05);
  EXPECT_EQ(r.samples, sim.profiler->binner().samples().size());
  EXPECT_GT(r.samples, 1000u);
  EXPECT_DOUBLE_EQ(sim.profiler->binner().filledFraction(r.start_depth, r.deepest_depth), 1.0);
}

TEST(Profiler, WaitsForAStableIcePick) {
  SimpleCast sim;
  sim.ice_picked = false;
  sim.profiler->setBottomPrior(0.0, 20.0, 0.5, BottomSource::DVL_ALTITUDE);
  ASSERT_TRUE(sim.start());
  sim.run(10.0);
  EXPECT_EQ(sim.profiler->phase(), Phase::ICE_PICK_CHECK);
  EXPECT_DOUBLE_EQ(sim.max_payout_seen, 0.0);
  EXPECT_EQ(sim.profiler->feedback().waiting,
            "waiting for the ice-pick: RISING (vertical thrusters idle: floating up)");
  sim.ice_pick_state = "CONTACT";
  sim.ice_pick_reason = "stopped rising at 4 m";
  sim.tick();
  EXPECT_EQ(sim.profiler->feedback().waiting,
            "waiting for the ice-pick: CONTACT (stopped rising at 4 m)");
  sim.ice_picked = true;
  const double settled_at = sim.t + 0.05;  // the next tick
  sim.run(sim.config.ice_pick_stable_time + 1.0, [&] {
    if (sim.profiler->phase() == Phase::ICE_PICK_CHECK) {
      EXPECT_NE(sim.profiler->feedback().waiting.find("stay SETTLED for ice_pick_stable_time"),
                std::string::npos)
          << sim.profiler->feedback().waiting;
    }
    return sim.profiler->phase() == Phase::DESCENDING;
  });
  EXPECT_EQ(sim.profiler->phase(), Phase::DESCENDING);
  // Not before ice_pick_stable_time of SETTLED.
  EXPECT_GE(sim.t - settled_at, sim.config.ice_pick_stable_time - 1e-9);
  EXPECT_EQ(sim.profiler->feedback().waiting, "");
}

TEST(Profiler, AnInterruptedSettledRestartsTheConfirmation) {
  SimpleCast sim;
  sim.profiler->setBottomPrior(0.0, 20.0, 0.5, BottomSource::DVL_ALTITUDE);
  ASSERT_TRUE(sim.start());
  const double stable = sim.config.ice_pick_stable_time;
  sim.run(0.75 * stable);
  sim.ice_picked = false;
  sim.ice_pick_state = "CONTACT";
  sim.tick();
  sim.ice_picked = true;
  sim.run(0.75 * stable);  // 1.5 x stable_time since the start, but never stable_time in a row
  EXPECT_EQ(sim.profiler->phase(), Phase::ICE_PICK_CHECK);
  EXPECT_DOUBLE_EQ(sim.max_payout_seen, 0.0);
  sim.run(stable, [&] { return sim.profiler->phase() == Phase::DESCENDING; });
  EXPECT_EQ(sim.profiler->phase(), Phase::DESCENDING);
}

TEST(Profiler, IcePickTimeoutAborts) {
  SimpleCast sim;
  sim.config.ice_pick_timeout = 5.0;
  sim.rebuild();
  sim.ice_picked = false;
  sim.ice_pick_state = "CONTACT";
  sim.ice_pick_reason = "stopped rising at 4 m, not yet still";
  ASSERT_TRUE(sim.start());
  sim.run(20.0);
  EXPECT_EQ(sim.profiler->result().outcome, Outcome::ABORTED_FAULT);
  EXPECT_EQ(sim.profiler->result().message,
            "ice-pick not SETTLED within ice_pick_timeout: last CONTACT (stopped rising at 4 m, "
            "not yet still)");
  EXPECT_NEAR(sim.profiler->result().duration, 5.0, 0.06);
  EXPECT_DOUBLE_EQ(sim.max_payout_seen, 0.0);
}

TEST(Profiler, NoIcePickStateWaitsThenAbortsNamingIt) {
  SimpleCast sim;
  sim.config.ice_pick_timeout = 5.0;
  sim.rebuild();
  sim.ice_pick_publishing = false;
  ASSERT_TRUE(sim.start());
  sim.run(1.0);
  EXPECT_EQ(sim.profiler->phase(), Phase::ICE_PICK_CHECK);
  EXPECT_EQ(sim.profiler->feedback().waiting,
            "waiting for the ice-pick: no ice-pick state received");
  sim.run(20.0);
  EXPECT_EQ(sim.profiler->result().outcome, Outcome::ABORTED_FAULT);
  EXPECT_EQ(sim.profiler->result().message,
            "ice-pick not SETTLED within ice_pick_timeout: no ice-pick state received");
  EXPECT_DOUBLE_EQ(sim.max_payout_seen, 0.0);
}

TEST(Profiler, AStaleSettledIsNotIcePicked) {
  SimpleCast sim;
  sim.config.ice_pick_timeout = 10.0;
  sim.config.vehicle_timeout = 1.0;  // stale well before ice_pick_stable_time (2 s) is over
  sim.rebuild();
  sim.tick();  // one SETTLED, then nothing more
  sim.ice_pick_publishing = false;
  ASSERT_TRUE(sim.start());
  sim.run(sim.config.vehicle_timeout + sim.config.ice_pick_stable_time + 1.0);
  EXPECT_EQ(sim.profiler->phase(), Phase::ICE_PICK_CHECK);
  EXPECT_DOUBLE_EQ(sim.max_payout_seen, 0.0);
  const std::string waiting = sim.profiler->feedback().waiting;
  EXPECT_EQ(waiting.rfind("waiting for the ice-pick: ice-pick state ", 0), 0u) << waiting;
  EXPECT_NE(waiting.find("s old (timeout 1 s): last SETTLED (touching and still)"),
            std::string::npos)
      << waiting;
  sim.run(20.0);
  EXPECT_EQ(sim.profiler->result().outcome, Outcome::ABORTED_FAULT);
  EXPECT_EQ(sim.profiler->result().message.rfind(
                "ice-pick not SETTLED within ice_pick_timeout: ice-pick state ", 0),
            0u)
      << sim.profiler->result().message;
}

TEST(Profiler, AStaleVehicleDepthWaits) {
  SimpleCast sim;
  sim.config.ice_pick_timeout = 5.0;
  sim.rebuild();
  sim.vehicle_publishing = false;  // never a vehicle depth
  ASSERT_TRUE(sim.start());
  sim.run(3.0);
  EXPECT_EQ(sim.profiler->phase(), Phase::ICE_PICK_CHECK);
  EXPECT_EQ(sim.profiler->feedback().waiting,
            "waiting for the vehicle depth: no valid vehicle depth");
  sim.run(20.0);
  EXPECT_EQ(sim.profiler->result().outcome, Outcome::ABORTED_FAULT);
  EXPECT_EQ(sim.profiler->result().message,
            "vehicle depth not available within ice_pick_timeout: no valid vehicle depth");
  EXPECT_DOUBLE_EQ(sim.max_payout_seen, 0.0);
}

TEST(Profiler, PreemptMidCastRetracts) {
  SimpleCast sim;
  sim.profiler->setBottomPrior(0.0, 20.0, 0.5, BottomSource::DVL_ALTITUDE);
  ASSERT_TRUE(sim.start());
  sim.run(200.0, [&] { return sim.payout > 8.0; });
  ASSERT_GT(sim.payout, 8.0);
  sim.profiler->requestPreempt(sim.t);
  EXPECT_EQ(sim.profiler->phase(), Phase::RETRACTING);
  sim.run(300.0);
  EXPECT_EQ(sim.profiler->result().outcome, Outcome::PREEMPTED);
  EXPECT_NEAR(sim.payout, 0.0, 0.03);
  EXPECT_LT(sim.max_payout_seen, 8.5);
  EXPECT_EQ(sim.last_cmd.mode, SpoolCommandOut::Mode::STOP);
}

TEST(Profiler, LongTotalDropoutFallsBackToPriorSlowsAndKeepsMargin) {
  SimpleCast sim;
  sim.altimeter_on = false;
  sim.profiler->setBottomPrior(0.0, 20.0, 0.3, BottomSource::KNOWN_DEPTH);
  ASSERT_TRUE(sim.start());
  double height_at_turn = -1.0;
  sim.run(900.0, [&] {
    if (height_at_turn < 0.0 && sim.profiler->phase() == Phase::IMAGING)
      height_at_turn = sim.trueHeight();
    return false;
  });
  const ProfileResult& r = sim.profiler->result();
  EXPECT_EQ(r.outcome, Outcome::SUCCEEDED) << r.message;
  EXPECT_EQ(r.final_estimator_state, EstimatorState::DEAD_RECKONING_ON_PRIOR);
  EXPECT_LE(sim.max_rate_seen, sim.config.dead_reckoning_speed * 1.05);
  // Stop height = max(1.0, clearance + 3 sigma) with sigma ~0.3 m: the margin is kept.
  EXPECT_GT(height_at_turn, sim.config.min_clearance + 3 * 0.3 - 0.05);
  EXPECT_NEAR(r.final_height, sim.config.min_clearance + 3 * r.final_height_sigma, 0.05);
  EXPECT_NE(r.message.find("DEAD_RECKONING_ON_PRIOR"), std::string::npos) << r.message;
  EXPECT_NEAR(sim.payout, 0.0, 0.03);
}

TEST(Profiler, NoBottomEstimateHoldsThenAbortsWithConfidence) {
  SimpleCast sim;
  sim.altimeter_on = false;  // and no prior either
  ASSERT_TRUE(sim.start());
  sim.run(120.0);
  EXPECT_EQ(sim.profiler->result().outcome, Outcome::ABORTED_CONFIDENCE);
  EXPECT_LT(sim.max_payout_seen, 0.05);
  EXPECT_NEAR(sim.payout, 0.0, 0.03);
}

TEST(Profiler, StallOnTheWayDownRetractsThenHoldsIfStillStuck) {
  SimpleCast sim;
  sim.profiler->setBottomPrior(0.0, 20.0, 0.5, BottomSource::DVL_ALTITUDE);
  ASSERT_TRUE(sim.start());
  sim.run(200.0, [&] { return sim.payout > 5.0; });
  sim.frozen = true;
  sim.run(30.0, [&] { return sim.profiler->phase() == Phase::RETRACTING; });
  EXPECT_EQ(sim.profiler->phase(), Phase::RETRACTING);
  sim.run(60.0);
  EXPECT_EQ(sim.profiler->phase(), Phase::FAULT_HOLD);
  EXPECT_EQ(sim.profiler->result().outcome, Outcome::ABORTED_STALL);
  EXPECT_EQ(sim.last_cmd.mode, SpoolCommandOut::Mode::STOP);
  EXPECT_FALSE(sim.last_cmd.led_on);
  std::string error;
  EXPECT_FALSE(sim.profiler->startCast(ProfileGoal(), sim.t, &error));
  EXPECT_NE(error.find("FAULT_HOLD"), std::string::npos);
}

TEST(Profiler, StallFreedByTheRetryIsRecovered) {
  SimpleCast sim;
  sim.profiler->setBottomPrior(0.0, 20.0, 0.5, BottomSource::DVL_ALTITUDE);
  ASSERT_TRUE(sim.start());
  sim.run(400.0, [&] { return sim.profiler->phase() == Phase::ASCENDING && sim.payout < 10.0; });
  sim.frozen = true;
  sim.run(2.0);        // stall detected after the following error builds up; pause begins
  sim.frozen = false;  // the snag lets go during the pause
  sim.run(300.0);
  EXPECT_EQ(sim.profiler->result().outcome, Outcome::ABORTED_STALL);
  EXPECT_NE(sim.profiler->result().message.find("recovered"), std::string::npos);
  EXPECT_NEAR(sim.payout, 0.0, 0.03);
}

// A spooler state 0.8 s old (a slow drive line, a loaded computer; 0.2 s of wall clock in a 4x
// simulation) lags the 0.5 m/s haul-in by 0.4 m, well above max_following_error (0.15 m):
// compared with the reference of the moment the payout was read it is no stall, while a snag is
// still caught. Taken as current, the same reading is a stall.
TEST(Profiler, DriveLineLatencyIsNotAStall) {
  SimpleCast sim;
  sim.state_latency = 0.8;
  sim.profiler->setBottomPrior(0.0, 20.3, 0.5, BottomSource::DVL_ALTITUDE);
  ASSERT_TRUE(sim.start());
  sim.run(600.0);
  const ProfileResult& r = sim.profiler->result();
  EXPECT_EQ(r.outcome, Outcome::SUCCEEDED) << r.message;
  EXPECT_NEAR(r.final_height, 1.0, 0.1);
  EXPECT_NEAR(sim.payout, 0.0, 0.03);
  // A correction 0.8 s late overshoots a little (gain 1/s: 46 deg of phase at crossover).
  EXPECT_LE(sim.max_rate_seen, 0.25 * 1.1);
}

TEST(Profiler, DriveLineLatencyWithoutTimeOfValidityLooksLikeAStall) {
  SimpleCast sim;
  sim.state_latency = 0.8;
  sim.report_measured = false;
  sim.profiler->setBottomPrior(0.0, 20.3, 0.5, BottomSource::DVL_ALTITUDE);
  ASSERT_TRUE(sim.start());
  sim.run(600.0);
  EXPECT_EQ(sim.profiler->result().outcome, Outcome::ABORTED_STALL);
}

TEST(Profiler, SnagIsCaughtThroughALatentDriveLine) {
  SimpleCast sim;
  sim.state_latency = 0.8;
  sim.profiler->setBottomPrior(0.0, 20.0, 0.5, BottomSource::DVL_ALTITUDE);
  ASSERT_TRUE(sim.start());
  sim.run(200.0, [&] { return sim.payout > 5.0; });
  sim.frozen = true;
  const double t_snag = sim.t;
  sim.run(30.0, [&] { return sim.profiler->phase() == Phase::RETRACTING; });
  EXPECT_EQ(sim.profiler->phase(), Phase::RETRACTING);
  // The reading shows the snag 0.8 s late; the following error then needs 0.15 m / 0.25 m/s
  // and stall_time more.
  EXPECT_LT(sim.t - t_snag, 0.8 + 0.15 / 0.25 + sim.config.stall_time + 0.5);
}

TEST(Profiler, SlackCableStopsDescentAndRetracts) {
  SimpleCast sim;
  sim.profiler->setBottomPrior(0.0, 20.0, 0.5, BottomSource::DVL_ALTITUDE);
  ASSERT_TRUE(sim.start());
  sim.run(200.0, [&] { return sim.payout > 6.0; });
  sim.slack = true;
  sim.run(10.0, [&] { return sim.profiler->phase() == Phase::RETRACTING; });
  const double payout_at_detect = sim.payout;
  sim.slack = false;
  sim.run(300.0);
  EXPECT_EQ(sim.profiler->result().outcome, Outcome::ABORTED_STALL);
  EXPECT_NE(sim.profiler->result().message.find("slack"), std::string::npos);
  EXPECT_LT(payout_at_detect, 6.0 + 0.25 * 2.0);
  EXPECT_NEAR(sim.payout, 0.0, 0.03);
}

TEST(Profiler, VehicleLeavingIcePickRetracts) {
  for (const char* state : {"CONTACT", "RISING", "FAILED", "IDLE"}) {
    SimpleCast sim;
    sim.profiler->setBottomPrior(0.0, 20.0, 0.5, BottomSource::DVL_ALTITUDE);
    ASSERT_TRUE(sim.start());
    sim.run(200.0, [&] { return sim.payout > 4.0; });
    ASSERT_EQ(sim.profiler->phase(), Phase::DESCENDING) << state;
    sim.ice_picked = false;
    sim.ice_pick_state = state;
    sim.ice_pick_reason = "sinking at 0.08 m/s";
    sim.tick();
    EXPECT_EQ(sim.profiler->phase(), Phase::RETRACTING) << state;  // at once
    sim.run(300.0);
    EXPECT_EQ(sim.profiler->result().outcome, Outcome::ABORTED_FAULT) << state;
    EXPECT_EQ(sim.profiler->result().message,
              std::string("vehicle left the ice-pick: ice-pick ") + state +
                  " (sinking at 0.08 m/s); retracting; sonde stowed");
    EXPECT_NEAR(sim.payout, 0.0, 0.03) << state;
  }
}

TEST(Profiler, AStaleIcePickMidCastRetracts) {
  SimpleCast sim;
  sim.profiler->setBottomPrior(0.0, 20.0, 0.5, BottomSource::DVL_ALTITUDE);
  ASSERT_TRUE(sim.start());
  sim.run(200.0, [&] { return sim.payout > 4.0; });
  const double last_state = sim.t;
  sim.ice_pick_publishing = false;
  sim.run(10.0, [&] { return sim.profiler->phase() == Phase::RETRACTING; });
  ASSERT_EQ(sim.profiler->phase(), Phase::RETRACTING);
  // Stale once older than vehicle_timeout: at the first step after it.
  EXPECT_GT(sim.t - last_state, sim.config.vehicle_timeout);
  EXPECT_LE(sim.t - last_state, sim.config.vehicle_timeout + 0.05 + 1e-9);
  sim.run(300.0);
  EXPECT_EQ(sim.profiler->result().outcome, Outcome::ABORTED_FAULT);
  const std::string& m = sim.profiler->result().message;
  EXPECT_EQ(m.rfind("ice-pick lost: ice-pick state ", 0), 0u) << m;
  EXPECT_NE(m.find("last SETTLED (touching and still); retracting"), std::string::npos) << m;
  EXPECT_NEAR(sim.payout, 0.0, 0.03);
}

TEST(Profiler, AStaleVehicleDepthMidCastRetracts) {
  SimpleCast sim;
  sim.profiler->setBottomPrior(0.0, 20.0, 0.5, BottomSource::DVL_ALTITUDE);
  ASSERT_TRUE(sim.start());
  sim.run(200.0, [&] { return sim.payout > 4.0; });
  sim.vehicle_publishing = false;
  sim.run(300.0);
  EXPECT_EQ(sim.profiler->result().outcome, Outcome::ABORTED_FAULT);
  const std::string& m = sim.profiler->result().message;
  EXPECT_EQ(m.rfind("vehicle depth lost: vehicle depth ", 0), 0u) << m;
  EXPECT_NEAR(sim.payout, 0.0, 0.03);
}

TEST(Profiler, TheAscentGoesOnWhenTheIcePickIsLost) {
  // Hauling in is what the sonde needs when the vehicle moves: the ascent is not interrupted.
  SimpleCast sim;
  sim.profiler->setBottomPrior(0.0, 20.0, 0.5, BottomSource::DVL_ALTITUDE);
  ASSERT_TRUE(sim.start());
  sim.run(600.0, [&] { return sim.profiler->phase() == Phase::ASCENDING; });
  ASSERT_EQ(sim.profiler->phase(), Phase::ASCENDING);
  sim.ice_picked = false;
  sim.run(600.0);
  EXPECT_EQ(sim.profiler->result().outcome, Outcome::SUCCEEDED) << sim.profiler->result().message;
  EXPECT_NEAR(sim.payout, 0.0, 0.03);
}

TEST(Profiler, SpoolerFaultStopsEverything) {
  SimpleCast sim;
  sim.profiler->setBottomPrior(0.0, 20.0, 0.5, BottomSource::DVL_ALTITUDE);
  ASSERT_TRUE(sim.start());
  sim.run(200.0, [&] { return sim.payout > 3.0; });
  sim.spooler_fault = true;
  sim.tick();
  EXPECT_EQ(sim.profiler->phase(), Phase::FAULT_HOLD);
  EXPECT_EQ(sim.profiler->result().outcome, Outcome::ABORTED_FAULT);
  EXPECT_EQ(sim.last_cmd.mode, SpoolCommandOut::Mode::STOP);
  EXPECT_FALSE(sim.last_cmd.led_on);
}

TEST(Profiler, MaxPayoutIsAHardLimit) {
  SimpleCast sim;
  sim.profiler->setBottomPrior(0.0, 20.0, 0.5, BottomSource::DVL_ALTITUDE);
  ProfileGoal goal;
  goal.max_payout = 5.0;
  ASSERT_TRUE(sim.start(goal));
  sim.run(600.0);
  EXPECT_EQ(sim.profiler->result().outcome, Outcome::ABORTED_PAYOUT_LIMIT);
  EXPECT_LE(sim.max_payout_seen, 5.0 + sim.config.arrive_tolerance);
  EXPECT_GT(sim.max_payout_seen, 4.9);
  EXPECT_EQ(sim.images, 0u);
  EXPECT_NEAR(sim.payout, 0.0, 0.03);
}

TEST(Profiler, BottomShallowerThanThePriorIsNeverTouched) {
  SimpleCast sim;
  sim.bottom = 12.0;
  sim.profiler->setBottomPrior(0.0, 16.0, 0.5, BottomSource::DVL_ALTITUDE);  // 4 m off
  ASSERT_TRUE(sim.start());
  double min_height = 1e9;
  sim.run(600.0, [&] {
    min_height = std::min(min_height, sim.trueHeight());
    return false;
  });
  EXPECT_EQ(sim.profiler->result().outcome, Outcome::SUCCEEDED);
  EXPECT_GT(min_height, 0.9);
}

TEST(Profiler, ManualMovesUnderTheSameLimits) {
  SimpleCast sim;
  sim.profiler->setBottomPrior(0.0, 20.0, 0.5, BottomSource::DVL_ALTITUDE);
  sim.tick();
  ManualRequest down;
  down.mode = ManualRequest::Mode::RELATIVE;
  down.distance = 3.0;
  std::string error;
  ASSERT_TRUE(sim.profiler->startManual(down, sim.t, &error)) << error;
  sim.run(120.0);
  EXPECT_EQ(sim.profiler->result().outcome, Outcome::SUCCEEDED);
  EXPECT_NEAR(sim.payout, 3.0, 0.03);

  // A depth below the bottom stops at the hard limit above the estimated bottom.
  ManualRequest deep;
  deep.mode = ManualRequest::Mode::TO_DEPTH;
  deep.depth = 25.0;
  ASSERT_TRUE(sim.profiler->startManual(deep, sim.t, &error)) << error;
  sim.run(400.0);
  EXPECT_EQ(sim.profiler->result().outcome, Outcome::ABORTED_PAYOUT_LIMIT);
  EXPECT_GT(sim.trueHeight(), sim.config.min_clearance - 0.05);
  EXPECT_LT(sim.trueHeight(), sim.config.min_clearance + 0.3);

  ManualRequest bad;
  bad.mode = ManualRequest::Mode::RELATIVE;
  bad.distance = std::nan("");
  EXPECT_FALSE(sim.profiler->startManual(bad, sim.t, &error));
  EXPECT_NE(error.find("distance"), std::string::npos);

  ManualRequest stow;
  stow.mode = ManualRequest::Mode::STOW;
  ASSERT_TRUE(sim.profiler->startManual(stow, sim.t, &error)) << error;
  sim.run(400.0);
  EXPECT_EQ(sim.profiler->result().outcome, Outcome::SUCCEEDED);
  EXPECT_NEAR(sim.payout, 0.0, 0.03);
}

}  // namespace endurance_sonde

namespace endurance_sonde {
TEST(Profiler, WinchNotReadyWaitsThenAbortsNamingIt) {
  SimpleCast sim;
  sim.config.ice_pick_timeout = 5.0;
  sim.rebuild();
  sim.spooler_fault = true;
  ASSERT_TRUE(sim.start());
  sim.run(2.0);
  EXPECT_EQ(sim.profiler->phase(), Phase::ICE_PICK_CHECK);  // still waiting, nothing moved
  EXPECT_DOUBLE_EQ(sim.max_payout_seen, 0.0);
  sim.run(10.0);
  EXPECT_EQ(sim.profiler->result().outcome, Outcome::ABORTED_FAULT);
  EXPECT_NE(sim.profiler->result().message.find("spooler"), std::string::npos);
}
}  // namespace endurance_sonde

namespace endurance_sonde {
TEST(Profiler, NoPriorStartsOnceTheAltimeterSeesTheBottom) {
  SimpleCast sim;  // no DVL, no known depth: LOST until the altimeter is believed
  ASSERT_TRUE(sim.start());
  double height_at_turn = -1.0;
  sim.run(600.0, [&] {
    if (height_at_turn < 0.0 && sim.profiler->phase() == Phase::IMAGING)
      height_at_turn = sim.trueHeight();
    return false;
  });
  EXPECT_EQ(sim.profiler->result().outcome, Outcome::SUCCEEDED) << sim.profiler->result().message;
  EXPECT_NEAR(height_at_turn, 1.0, 0.05);
}
}  // namespace endurance_sonde
