#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "endurance_dock/candidate_extractor.h"
#include "endurance_dock/light_tracker.h"
#include "synthetic_scene.h"

using endurance_dock::Candidate;
using endurance_dock::CandidateExtractor;
using endurance_dock::LightTracker;
using endurance_dock::Target;
using endurance_dock::TrackerParams;

namespace {

Candidate cand(double theta_x, double theta_y, float radius) {
  Candidate c;
  c.theta_x = theta_x;
  c.theta_y = theta_y;
  c.u = static_cast<float>(320.0 + 500.0 * theta_x);
  c.v = static_cast<float>(240.0 + 500.0 * theta_y);
  c.radius = radius;
  return c;
}

struct RunStats {
  int frames = 0;
  double acquisition = -1.0;  // [s] from the first lit frame to the first identification
  int misclassified = 0;
  int drops = 0;
  double sum_px = 0.0;
  int n_px = 0;
};

RunStats runScene(const endurance_dock::synthetic::SceneParams& sp, double rate) {
  endurance_dock::synthetic::Scene scene(sp);
  CandidateExtractor ex;
  LightTracker tracker;
  std::vector<Candidate> cs;
  RunStats s;
  double first_lit = -1.0;  // [s]
  const int n = static_cast<int>(sp.duration * rate);
  for (int i = 0; i < n; ++i) {
    const double t = i / rate;
    const auto f = scene.render(t);
    EXPECT_TRUE(ex.extract(f.image, &cs));
    const Target tg = tracker.update(cs, t, &ex.rejected());
    ++s.frames;
    if (first_lit < 0.0 && f.lamp_on) {
      first_lit = t;
    }
    if (s.acquisition < 0.0 && tg.found) {
      s.acquisition = t - first_lit;  // Table I: from the first candidate of the light
    }
    // Judged like a hand label: only frames where the lamp is lit and so visible.
    if (!f.lamp_on) {
      continue;
    }
    if (!tg.found) {
      if (s.acquisition >= 0.0) {
        ++s.drops;
      }
      continue;
    }
    const double d = std::hypot(tg.u - f.u, tg.v - f.v);
    if (d > 10.0) {
      ++s.misclassified;
    } else {
      s.sum_px += d;
      ++s.n_px;
    }
  }
  return s;
}

}  // namespace

TEST(LightTracker, SteadyLightsNeverQualify) {
  LightTracker tracker;
  for (int i = 0; i < 200; ++i) {
    const std::vector<Candidate> cs = {cand(0.0, 0.0, 5), cand(0.1, 0.05, 3)};
    const Target t = tracker.update(cs, i / 6.0);
    EXPECT_FALSE(t.found);
  }
  EXPECT_EQ(tracker.numTracks(), 2);
}

TEST(LightTracker, BlinkingLightScoreCountsTransitionsOverTheTimeSpan) {
  // Same 1 Hz blink seen at 6 Hz and at 30 Hz: the score spans ~4 s at both rates.
  for (const double rate : {6.0, 30.0}) {
    LightTracker tracker;
    Target t;
    const int n = static_cast<int>(12.0 * rate);
    for (int i = 0; i < n; ++i) {
      const double stamp = i / rate;
      std::vector<Candidate> cs = {cand(0.2, -0.1, 4)};  // a steady distractor
      const double phase = stamp * 1.0 + 0.1;
      if (phase - std::floor(phase) < 0.5) {
        cs.push_back(cand(0.0, 0.0, 6));
      }
      t = tracker.update(cs, stamp);
    }
    ASSERT_TRUE(t.found) << "rate " << rate;
    EXPECT_NEAR(t.theta_x, 0.0, 1e-9);
    EXPECT_GE(t.score, 7) << "rate " << rate;  // 8 transitions in 4 s, +/- one at the edges
    EXPECT_LE(t.score, 9) << "rate " << rate;
  }
}

TEST(LightTracker, IdentifiesAfterThresholdTransitionsIncludingBirth) {
  TrackerParams p;
  LightTracker tracker(p);
  // on, on, off, off, on, on, off: birth(1) off(2) on(3) off(4).
  const bool pattern[] = {true, true, false, false, true, true, false};
  int found_at = -1;
  for (int i = 0; i < 7; ++i) {
    std::vector<Candidate> cs;
    if (pattern[i]) {
      cs.push_back(cand(0.01, 0.02, 5));
    }
    const Target t = tracker.update(cs, i / 6.0);
    if (t.found && found_at < 0) {
      found_at = i;
      EXPECT_EQ(t.score, 4);
      EXPECT_FALSE(t.seen_now);
      EXPECT_NEAR(t.theta_y, 0.02, 1e-9);  // last seen position while the lamp is off
    }
  }
  EXPECT_EQ(found_at, 6);
}

TEST(LightTracker, GatesOnDistanceAndSize) {
  LightTracker tracker;
  tracker.update({cand(0.0, 0.0, 5)}, 0.0);
  ASSERT_EQ(tracker.numTracks(), 1);
  // 12 deg away: beyond the 10 deg gate, so a new track.
  tracker.update({cand(0.21, 0.0, 5)}, 0.1);
  EXPECT_EQ(tracker.numTracks(), 2);
  // Same place as the first, much smaller: the size gate keeps it apart.
  tracker.update({cand(0.0, 0.0, 1)}, 0.2);
  EXPECT_EQ(tracker.numTracks(), 3);
  // Same place, similar size: matches the first track.
  tracker.update({cand(0.005, 0.0, 6)}, 0.3);
  EXPECT_EQ(tracker.numTracks(), 3);
}

TEST(LightTracker, LongestEdgesGoFirstButNeverOrphanBothEnds) {
  LightTracker tracker;
  // Two tracks A (0) and B (0.05 rad right).
  tracker.update({cand(0.0, 0.0, 5), cand(0.05, 0.0, 5)}, 0.0);
  std::vector<LightTracker::TrackView> views;
  tracker.tracks(&views);
  ASSERT_EQ(views.size(), 2U);
  // Both move right by 0.02: the long cross edges go, each track keeps its own candidate.
  tracker.update({cand(0.07, 0.0, 5), cand(0.02, 0.0, 5)}, 0.1);
  tracker.tracks(&views);
  ASSERT_EQ(views.size(), 2U);
  for (const auto& v : views) {
    EXPECT_TRUE(v.seen_now);
    EXPECT_EQ(v.score, 1);  // only the birth transition: no unseen frame
  }
  // One candidate between them, nearer A: A keeps it; B's edge is removed (orphans only B).
  tracker.update({cand(0.03, 0.0, 5)}, 0.2);
  tracker.tracks(&views);
  ASSERT_EQ(views.size(), 2U);
  int seen = 0;
  for (const auto& v : views) {
    if (v.seen_now) {
      ++seen;
      EXPECT_NEAR(v.u, 320.0F + 500.0F * 0.03F, 1e-3);
    }
  }
  EXPECT_EQ(seen, 1);
}

TEST(LightTracker, ExpiresTracksAndResetsOnTimeGoingBack) {
  LightTracker tracker;
  tracker.update({cand(0.0, 0.0, 5)}, 10.0);
  tracker.update({cand(0.0, 0.0, 5)}, 10.1);
  EXPECT_EQ(tracker.numTracks(), 1);
  tracker.update({}, 13.0);
  EXPECT_EQ(tracker.numTracks(), 1);
  tracker.update({}, 14.5);  // unseen for longer than the 4 s span
  EXPECT_EQ(tracker.numTracks(), 0);
  // A track seen in one image only (a glint) is forgotten once stale (max_age).
  tracker.update({cand(0.1, 0.0, 5)}, 14.6);
  tracker.update({}, 15.0);
  EXPECT_EQ(tracker.numTracks(), 1);
  tracker.update({}, 15.7);
  EXPECT_EQ(tracker.numTracks(), 0);
  tracker.update({cand(0.0, 0.0, 5)}, 15.0);
  tracker.update({cand(0.0, 0.0, 5)}, 1.0);  // replay restarted
  EXPECT_EQ(tracker.numTracks(), 1);
  TrackerParams p;
  p.history_span = 0.0;
  EXPECT_THROW(LightTracker{p}, std::invalid_argument);
  p = TrackerParams();
  p.max_size_ratio = 0.5;
  EXPECT_NE(p.validate().find("max_size_ratio"), std::string::npos);
}

TEST(LightTracker, SyntheticAscentsWithDistractorsAndGlare) {
  // Blinking lamp among steady distractors, a glare beside the lamp only while it is off.
  int runs = 0;
  for (const double rate : {6.0, 30.0}) {
    for (const double blink : {0.8, 1.3, 2.0}) {
      for (unsigned seed = 1; seed <= 2; ++seed) {
        endurance_dock::synthetic::SceneParams sp;
        sp.blink_hz = blink;
        sp.blink_phase = 0.37 * seed;
        sp.seed = seed;
        const RunStats s = runScene(sp, rate);
        SCOPED_TRACE(::testing::Message()
                     << "rate " << rate << " blink " << blink << " seed " << seed);
        EXPECT_EQ(s.misclassified, 0);
        EXPECT_EQ(s.drops, 0);
        EXPECT_GE(s.acquisition, 0.0);
        EXPECT_LE(s.acquisition, 2.0 + 1e-9);
        ASSERT_GT(s.n_px, 0);
        EXPECT_LT(s.sum_px / s.n_px, 2.0);
        ++runs;
      }
    }
  }
  EXPECT_EQ(runs, 12);
}

TEST(LightTracker, WithoutTheSizeGateTheGlareHidesTheLamp) {
  // The reason for the size gate: the glare fills the lamp's dark phase, so a track that takes
  // both sees "on" in every frame and never scores.
  endurance_dock::synthetic::SceneParams sp;
  sp.glare_offset = 0.5;
  sp.glare_radius = 2.5;  // large and bright enough never to flicker
  sp.n_distractors = 0;
  endurance_dock::synthetic::Scene scene(sp);
  CandidateExtractor ex;
  TrackerParams gated;
  TrackerParams ungated;
  ungated.max_size_ratio = 100.0;
  LightTracker with_gate(gated);
  LightTracker without_gate(ungated);
  std::vector<Candidate> cs;
  bool found_with = false;
  bool found_without = false;
  for (int i = 0; i < 48; ++i) {
    const auto f = scene.render(i / 6.0);
    ex.extract(f.image, &cs);
    found_with = with_gate.update(cs, i / 6.0, &ex.rejected()).found || found_with;
    found_without = without_gate.update(cs, i / 6.0).found || found_without;
  }
  EXPECT_TRUE(found_with);
  EXPECT_FALSE(found_without);
}

TEST(LightTracker, ALightLeavingTheViewIsNotUnseen) {
  // A steady light drifting out of the image: while its last circle was near the edge, frames
  // without it record nothing, so it does not score as blinking.
  LightTracker tracker;
  for (int i = 0; i < 60; ++i) {
    std::vector<Candidate> cs;
    if (i % 10 < 5) {  // visible, then out of view, again and again (at the edge)
      Candidate c = cand(0.3, 0.0, 4);
      c.edge_distance = 3.0F;
      cs.push_back(c);
    }
    EXPECT_FALSE(tracker.update(cs, i / 6.0).found) << "frame " << i;
  }
  // The same pattern away from the edge is a blinking light.
  LightTracker inner;
  bool found = false;
  for (int i = 0; i < 60; ++i) {
    std::vector<Candidate> cs;
    if (i % 10 < 5) {
      cs.push_back(cand(0.0, 0.0, 4));
    }
    found = inner.update(cs, i / 6.0).found || found;
  }
  EXPECT_TRUE(found);
}

TEST(LightTracker, AGrowingPatchCrossingAGateIsNotABlink) {
  // A sun patch whose area crosses max_area every other frame: the extractor rejects it then,
  // and the tracker, told of the rejected blob, does not count those frames as unseen.
  LightTracker with_rejected;
  LightTracker without_rejected;
  bool found_with = false;
  bool found_without = false;
  for (int i = 0; i < 60; ++i) {
    std::vector<Candidate> cs;
    std::vector<Candidate> rejected;
    Candidate patch = cand(0.1, 0.1, 40);
    (i % 2 == 0 ? cs : rejected).push_back(patch);
    found_with = with_rejected.update(cs, i / 6.0, &rejected).found || found_with;
    found_without = without_rejected.update(cs, i / 6.0).found || found_without;
  }
  EXPECT_FALSE(found_with);
  EXPECT_TRUE(found_without);  // the failure the rejected list prevents
  // A much smaller rejected blob does not hide a blinking lamp.
  LightTracker lamp;
  bool found_lamp = false;
  for (int i = 0; i < 30; ++i) {
    std::vector<Candidate> cs;
    std::vector<Candidate> rejected;
    if (i % 4 < 2) {
      cs.push_back(cand(0.0, 0.0, 8));
    } else {
      rejected.push_back(cand(0.0, 0.0, 1));  // e.g. a blurred glare failing roundness
    }
    found_lamp = lamp.update(cs, i / 6.0, &rejected).found || found_lamp;
  }
  EXPECT_TRUE(found_lamp);
}

TEST(LightTracker, TargetCarriesTheAgeOfItsLastObservation) {
  // 1 Hz blink at 6 Hz: lit frames are answered with age 0, dark frames with the time since the
  // last lit frame, which never exceeds the longest gap seen (+ half a frame).
  LightTracker tracker;
  int answered_dark = 0;
  for (int i = 0; i < 48; ++i) {
    const double stamp = i / 6.0;
    const bool lit = std::fmod(stamp + 0.05, 1.0) < 0.5;
    std::vector<Candidate> cs;
    if (lit) {
      cs.push_back(cand(0.0, 0.0, 5));
    }
    const Target t = tracker.update(cs, stamp);
    if (!t.found) {
      continue;
    }
    if (lit) {
      EXPECT_EQ(t.age, 0.0) << "frame " << i;
    } else {
      ++answered_dark;
      EXPECT_GT(t.age, 0.0) << "frame " << i;
      EXPECT_LE(t.age, 0.5 + 1.0 / 6.0 + 1e-6) << "frame " << i;  // one dark phase at most
    }
  }
  EXPECT_GT(answered_dark, 0);  // the light is reported through its dark phases
}

TEST(LightTracker, ALightThatVanishesIsNotReportedOnceStale) {
  // The lamp blinks at 0.8 Hz in mid-image for 5 s, then is gone (hidden by the rim): the tracker
  // may answer for at most one dark phase (+ half a frame), never beyond max_age, and never with
  // the lamp's old position afterwards.
  for (const double rate : {6.0, 30.0}) {
    LightTracker tracker;
    double last_answer = -1.0;
    bool found_before = false;
    const double gone_at = 5.0;
    for (int i = 0; i < static_cast<int>(9.0 * rate); ++i) {
      const double stamp = i / rate;
      std::vector<Candidate> cs = {cand(0.25, -0.2, 4)};  // a steady distractor stays
      const bool lit = std::fmod(stamp * 0.8, 1.0) < 0.5;
      if (lit && stamp < gone_at) {
        cs.push_back(cand(0.0, 0.02, 5));
      }
      const Target t = tracker.update(cs, stamp);
      if (t.found) {
        EXPECT_LE(t.age, tracker.params().max_age + 1e-9);
        if (stamp < gone_at) {
          found_before = true;
        } else {
          last_answer = stamp;
        }
      }
    }
    SCOPED_TRACE(::testing::Message() << "rate " << rate);
    EXPECT_TRUE(found_before);
    // The last lit frame before 5 s is at or before 5 s; the longest dark gap is 0.625 s.
    EXPECT_LT(last_answer, gone_at + 0.625 + 1.0 / rate + 1e-6);
  }
}

TEST(LightTracker, ALightLeavingAtTheEdgeIsNotReportedWhenUnseen) {
  // Blinking well inside the image, last seen within edge_margin of the edge, then gone: an
  // unmatched track last seen that close to the edge may have left the view: not reported.
  // The same light last seen well inside, at the end of a whole lit phase, is reported through
  // the dark frame that follows.
  for (const float last_edge : {4.0F, 40.0F}) {
    LightTracker tracker;
    bool found = false;
    for (int i = 0; i <= 32; ++i) {  // frames 30-32 (5.0-5.33 s): a whole lit phase
      const double stamp = i / 6.0;
      std::vector<Candidate> cs;
      if (std::fmod(stamp, 1.0) < 0.5) {
        Candidate c = cand(0.3, 0.0, 4);
        c.edge_distance = i == 32 ? last_edge : 40.0F;
        cs.push_back(c);
      }
      found = tracker.update(cs, stamp).found || found;
    }
    EXPECT_TRUE(found);
    const Target after = tracker.update({}, 33.0 / 6.0);  // dark, as the blink says
    EXPECT_EQ(after.found, last_edge > tracker.params().edge_margin) << "edge " << last_edge;
  }
  TrackerParams p;
  p.max_age = 0.0;
  EXPECT_NE(p.validate().find("max_age"), std::string::npos);
}

TEST(LightTracker, MotionPredictionKeepsAFastMovingLampsTrack) {
  // The camera yaws at 2.5 rad/s 1.5 m below the lamp, the lamp 0.45 (normalised) off the axis:
  // at 6 Hz its image swings 0.19 rad a frame about the axis, beyond the 10 deg gate. With the
  // camera's motion its track keeps its identity and locks within 2 s of the lamp coming into
  // view; without it every lit frame starts a new track, and nothing scores until the lamp
  // comes round to an old track again (one turn, 2.5 s).
  endurance_dock::CameraMotion m;
  m.valid = true;
  m.wz = 2.5;
  m.range = 1.5;
  const double dt = 1.0 / 6.0;
  for (const bool with_motion : {true, false}) {
    LightTracker tracker;
    double first_found = -1.0;
    uint32_t id = 0;
    bool id_changed = false;
    for (int i = 0; i < 36; ++i) {
      const double stamp = i * dt;
      const double a = m.wz * stamp;  // image rotation: dx/dt = y wz, dy/dt = -x wz
      std::vector<Candidate> cs;
      if (std::fmod(stamp, 1.0) < 0.5) {
        cs.push_back(cand(std::atan(0.45 * std::cos(a)), std::atan(-0.45 * std::sin(a)), 5));
      }
      const Target t = tracker.update(cs, stamp, nullptr, with_motion ? &m : nullptr);
      if (t.found) {
        if (first_found < 0.0) {
          first_found = stamp;
        }
        id_changed = id_changed || (id != 0 && t.track_id != id);
        id = t.track_id;
      }
    }
    SCOPED_TRACE(with_motion ? "with motion" : "without motion");
    if (with_motion) {
      EXPECT_GE(first_found, 0.0);
      EXPECT_LE(first_found, 2.0);
      EXPECT_FALSE(id_changed);
    } else {
      EXPECT_TRUE(first_found < 0.0 || first_found > 2.0) << first_found;
    }
  }
  TrackerParams p;
  p.motion_gate = 0.0;
  EXPECT_NE(p.validate().find("motion_gate"), std::string::npos);
}

TEST(LightTracker, ALightGoneBeforeItsLitPhaseEndsIsHiddenNotDark) {
  // 1 Hz at 30 Hz, lit phases of 0.5 s. The lamp is hidden by the rim 0.1 s into a lit phase:
  // it is not reported (a blink would have kept it lit for 0.4 s more). The same lamp going dark
  // at the end of its lit phase is reported through the dark phase.
  for (const double hidden_at : {6.1, 6.5}) {
    LightTracker tracker;
    Target t;
    for (int i = 0; i < 6 * 30 + 18; ++i) {  // to 6.57 s: dark for either
      const double stamp = i / 30.0;
      std::vector<Candidate> cs;
      if (std::fmod(stamp + 1e-9, 1.0) < 0.5 && stamp < hidden_at - 1e-9) {
        cs.push_back(cand(0.0, 0.05, 5));
      }
      t = tracker.update(cs, stamp);
    }
    EXPECT_EQ(t.found, hidden_at > 6.3) << "hidden at " << hidden_at;
  }
}
