#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "endurance_dock/docking_state_machine.h"
#include "kinematic_world.h"

using endurance_dock::AbortCause;
using endurance_dock::DockCommand;
using endurance_dock::DockGoal;
using endurance_dock::DockingStateMachine;
using endurance_dock::DockInput;
using endurance_dock::DockMode;
using endurance_dock::DockParams;
using endurance_dock::DockState;

using endurance_dock::kinematic::World;

namespace {

DockState run(DockingStateMachine* sm, World* w, double t_max) {
  while (w->t < t_max) {
    const DockCommand cmd = sm->step(w->sense());
    if (sm->state() == DockState::kDone || sm->state() == DockState::kAborted) {
      break;
    }
    w->apply(cmd, 0.1);
  }
  return sm->state();
}

}  // namespace

TEST(DockingStateMachine, SearchesTracksAndRisesUpTheHole) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ang(-M_PI, M_PI);
  std::uniform_real_distribution<double> rad(0.0, 1.0);
  int done = 0;
  for (int k = 0; k < 10; ++k) {
    DockParams params;
    params.spiral.camera_fov = 0.6;
    DockingStateMachine sm(params);
    World w;
    // Start and navigation error anywhere within the first spiral's radius of the hole.
    const double r = 2.0 * std::sqrt(rad(rng));
    const double a = ang(rng);
    w.p = Eigen::Vector2d(r * std::cos(a), r * std::sin(a));
    w.yaw = ang(rng);
    DockGoal goal;
    goal.mode = DockMode::kAscend;
    goal.hole = Eigen::Vector2d(0.8 * std::cos(a + 1.0), 0.8 * std::sin(a + 1.0));
    goal.distance_travelled = 500.0;
    ASSERT_EQ(sm.start(goal, w.sense()), "");
    EXPECT_EQ(sm.state(), DockState::kSearch);
    const DockState s = run(&sm, &w, 3000.0);
    SCOPED_TRACE(::testing::Message() << "run " << k << ": " << sm.message());
    EXPECT_EQ(s, DockState::kDone);
    EXPECT_LE(w.min_depth, params.surface_depth + 1e-9);
    EXPECT_LT(w.max_offset_in_hole, 0.1);  // about 10 cm of clearance in the seed
    EXPECT_LT(sm.lateralSigma(), 0.1);
    done += s == DockState::kDone ? 1 : 0;
  }
  EXPECT_EQ(done, 10);
}

TEST(DockingStateMachine, WiderSpiralsThenAbortsWithAReason) {
  DockParams params;
  params.spiral.max_spirals = 2;
  params.spiral.min_radius = 2.0;
  DockingStateMachine sm(params);
  World w;
  w.hole = Eigen::Vector2d(40.0, 40.0);  // far outside every spiral
  DockGoal goal;
  ASSERT_EQ(sm.start(goal, w.sense()), "");
  double first_radius = 0.0;
  double widest = 0.0;
  while (w.t < 5000.0 && sm.state() == DockState::kSearch) {
    const DockCommand cmd = sm.step(w.sense());
    if (first_radius == 0.0) {
      first_radius = cmd.spiral_radius;
    }
    widest = std::max(widest, cmd.spiral_radius);
    w.apply(cmd, 0.2);
  }
  EXPECT_EQ(sm.state(), DockState::kAborted);
  EXPECT_EQ(sm.abortCause(), AbortCause::kNotFound);
  EXPECT_EQ(sm.spiralsFlown(), 2);
  EXPECT_NEAR(widest, first_radius * params.spiral.restart_growth, 1e-9);
  EXPECT_NE(sm.message().find("not found after 2 spiral"), std::string::npos) << sm.message();
}

TEST(DockingStateMachine, DescendsKeepingTheLightCentred) {
  DockingStateMachine sm;
  World w;
  w.depth = 1.0;
  w.p = Eigen::Vector2d(0.05, -0.03);
  w.in_view_since = -10.0;  // the light has been overhead all along
  DockGoal goal;
  goal.mode = DockMode::kDescend;
  goal.target_depth = 6.0;
  ASSERT_EQ(sm.start(goal, w.sense()), "");
  EXPECT_EQ(run(&sm, &w, 2000.0), DockState::kDone);
  EXPECT_GE(w.depth, 6.0);
  EXPECT_LT(w.max_offset_in_hole, 0.1);
}

TEST(DockingStateMachine, PreemptHoversAndBadGoalsAreRejected) {
  DockingStateMachine sm;
  World w;
  DockGoal goal;
  ASSERT_EQ(sm.start(goal, w.sense()), "");
  sm.step(w.sense());
  const DockCommand c = sm.preempt(w.sense());
  EXPECT_EQ(sm.state(), DockState::kAborted);
  EXPECT_EQ(sm.abortCause(), AbortCause::kPreempted);
  EXPECT_EQ(c.surge, 0.0);
  EXPECT_EQ(c.sway, 0.0);
  EXPECT_EQ(c.vertical, DockCommand::Vertical::kHold);
  EXPECT_DOUBLE_EQ(c.hold_depth, w.depth);
  goal.search_radius_max = -1.0;
  EXPECT_NE(sm.start(goal, w.sense()).find("search_radius_max"), std::string::npos);
  EXPECT_EQ(sm.abortCause(), AbortCause::kRejected);
  goal = DockGoal();
  goal.mode = DockMode::kDescend;
  goal.target_depth = 1.0;  // above the ice underside
  EXPECT_NE(sm.start(goal, w.sense()).find("target_depth"), std::string::npos);
  DockParams bad;
  bad.surface_depth = 10.0;
  EXPECT_THROW(DockingStateMachine{bad}, std::invalid_argument);
}
