#include <gtest/gtest.h>

#include <Eigen/Geometry>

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

namespace {

// The view angles of the light (hole axis at the origin, light_depth) from a vehicle at
// base_link (x, y, depth) with roll, pitch, yaw and the camera camera_height above base_link.
DockInput viewFrom(double x, double y, double depth, double roll, double pitch, double yaw,
                   const DockParams& p) {
  DockInput in;
  in.position = Eigen::Vector2d(x, y);
  in.depth = depth;
  in.roll = roll;
  in.pitch = pitch;
  in.yaw = yaw;
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  const Eigen::Vector3d cam = Eigen::Vector3d(x, y, -depth) + r * Eigen::Vector3d(0, 0, p.camera_height);
  const Eigen::Vector3d d = r.transpose() * (Eigen::Vector3d(0.0, 0.0, -p.light_depth) - cam);
  // Optical frame: x = base +y, y = base -x, z = base +z.
  in.theta_x = std::atan(d.y() / d.z());
  in.theta_y = std::atan(-d.x() / d.z());
  in.light_found = true;
  return in;
}

}  // namespace

TEST(DockingStateMachine, AStaleTargetIsTreatedAsLost) {
  DockParams params;
  DockingStateMachine sm(params);
  DockInput in;
  in.depth = 6.0;
  in.stamp = 0.0;
  DockGoal goal;
  ASSERT_EQ(sm.start(goal, in), "");
  // Observed now, off centre: TRACK, steering toward it.
  in.light_found = true;
  in.light_age = 0.0;
  in.theta_x = 0.05;
  in.stamp = 0.1;
  DockCommand c = sm.step(in);
  EXPECT_EQ(sm.state(), DockState::kTrack);
  c = sm.step(in);
  EXPECT_NE(c.sway, 0.0);
  // The tracker keeps answering with the same position, its observation growing old.
  const double observed = in.stamp;
  bool steered_stale = false;
  DockState after = sm.state();
  for (int k = 1; k <= 50 && after == DockState::kTrack; ++k) {
    in.stamp = observed + 0.1 * k;
    in.light_age = in.stamp - observed;
    c = sm.step(in);
    after = sm.state();
    if (in.light_age > params.max_light_age && (c.surge != 0.0 || c.sway != 0.0)) {
      steered_stale = true;
    }
  }
  EXPECT_FALSE(steered_stale);
  // Lost lost_timeout after the observation (not after the last answer): search again.
  EXPECT_EQ(after, DockState::kSearch);
  EXPECT_NEAR(in.stamp - observed, params.lost_timeout, 0.1 + 1e-9);
}

TEST(DockingStateMachine, LateralSigmaIsTheOffsetInsideTheHoleWithTiltAndMount) {
  DockParams p;
  // One view from inside the hole, tilted: the offset of base_link from the axis is recovered.
  const DockInput in = viewFrom(0.03, -0.02, 3.0, -0.02, 0.03, 0.7, p);
  const Eigen::Vector2d off = DockingStateMachine::offsetFromLight(in, p);
  EXPECT_NEAR(off.x(), 0.03, 1e-9);
  EXPECT_NEAR(off.y(), -0.02, 1e-9);
  // What the angles alone give (range from base_link, no tilt): off by the tilt times the range.
  const double naive =
      (in.depth - p.light_depth) * std::hypot(std::tan(in.theta_x), std::tan(in.theta_y));
  EXPECT_GT(std::fabs(naive - off.norm()), 0.05);

  // Through the state machine: TRACK, ASCEND below the ice at 5 cm off (within the centre gate
  // at 6 m), then inside the hole 3.6 cm off. Only the frames inside the hole count.
  DockingStateMachine sm(p);
  DockInput start;
  start.depth = 6.0;
  ASSERT_EQ(sm.start(DockGoal(), start), "");
  double t = 0.0;
  for (double depth = 6.0; depth > p.ice_depth + p.hull_top + 0.05; depth -= 0.05) {
    DockInput v = viewFrom(0.05, 0.0, depth, 0.0, 0.0, 0.0, p);
    v.stamp = t += 0.1;
    sm.step(v);
  }
  EXPECT_EQ(sm.state(), DockState::kAscend);
  EXPECT_EQ(sm.lateralSigma(), 0.0);  // nothing counted below the ice
  for (double depth = p.ice_depth + p.hull_top - 0.05; depth > 1.0; depth -= 0.05) {
    DockInput v = viewFrom(0.03, -0.02, depth, -0.02, 0.03, 0.7, p);
    v.stamp = t += 0.1;
    sm.step(v);
  }
  EXPECT_NEAR(sm.lateralSigma(), std::hypot(0.03, -0.02), 1e-6);
  DockParams bad;
  bad.max_light_age = 0.0;
  EXPECT_NE(bad.validate().find("max_light_age"), std::string::npos);
}
