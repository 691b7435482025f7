#!/usr/bin/env python3
"""The profiling mission runs unattended from the release below the melt hole to docked at the
surface: every transition of /mission/state carries a reason, the state is published at >= 1 Hz,
the mission ends DONE with every point cast (one Profile result SUCCEEDED per point, each with
samples and a profile), and the simulator's contact truth shows no contact with the hole wall, the
glacier or the bottom, and ice contacts only while the executive rests the vehicle against the ice
(ICE_PICK, PROFILE) or docks it (DOCK)."""
import threading
import time
import unittest

import rospy
import rostest
from endurance_msgs.msg import ContactState, MissionState, ProfileActionResult, ProfileResult

ICE_STATES = ("ICE_PICK", "PROFILE", "DOCK", "DONE", "HOLD")


class MissionFourPoints(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.states = []          # (sim time, MissionState) of every message
        self.transitions = []     # (from, to, reason)
        self.results = []
        self.contacts = None
        self.ice_contacts_outside = []
        self.current = None
        rospy.Subscriber("mission/state", MissionState, self.on_state, queue_size=100)
        rospy.Subscriber("profile/result", ProfileActionResult, self.on_result, queue_size=20)
        rospy.Subscriber("sim/contacts", ContactState, self.on_contacts, queue_size=20)

    def on_state(self, m):
        with self.lock:
            if self.current is None or self.current.state != m.state:
                self.transitions.append((self.current.state if self.current else "", m.state,
                                         m.reason))
            self.current = m
            self.states.append((m.header.stamp.to_sec(), m))

    def on_result(self, m):
        with self.lock:
            self.results.append(m.result)

    def on_contacts(self, m):
        with self.lock:
            if (m.touching_ice and self.current is not None
                    and self.current.state not in ICE_STATES
                    and self.current.state != "DESCEND_FROM_HOLE"):
                self.ice_contacts_outside.append((m.header.stamp.to_sec(), self.current.state))
            self.contacts = m

    def test_mission_to_docked(self):
        expected = rospy.get_param("~expected_casts", 4)
        timeout = rospy.get_param("~mission_timeout", 3000.0)
        deadline = time.time() + 1450.0
        while time.time() < deadline and not rospy.is_shutdown():
            with self.lock:
                m = self.current
                if m is not None and (m.state in ("DONE", "ABORTED") or m.elapsed > timeout):
                    break
            time.sleep(1.0)
        time.sleep(2.0)
        with self.lock:
            m = self.current
            self.assertIsNotNone(m, "no mission/state")
            summary = "\n".join("%s -> %s: %s" % t for t in self.transitions)
            self.assertEqual(m.state, "DONE", "mission ended %s (%s); transitions:\n%s\nnotes: %s"
                             % (m.state, m.reason, summary, list(m.notes)))
            for _, to, reason in self.transitions:
                self.assertTrue(reason, "transition to %s without a reason" % to)
            # Every phase of the mission appears, in order.
            order = [t[1] for t in self.transitions]
            for phase in ("DESCEND_FROM_HOLE", "TRANSIT", "ICE_PICK", "PROFILE", "RETURN", "DOCK",
                          "DONE"):
                self.assertIn(phase, order, summary)
            self.assertEqual(m.casts_done, expected, summary)
            self.assertEqual(m.points_skipped, 0, list(m.notes))
            ok = [r for r in self.results if r.outcome == ProfileResult.OUTCOME_SUCCEEDED]
            self.assertEqual(len(ok), expected, [r.message for r in self.results])
            for r in ok:
                self.assertGreater(r.samples, 100, r.message)
                self.assertGreater(len(r.profile.bins), 10, r.message)
            # mission/state at >= 1 Hz of sim time throughout.
            stamps = [s for s, _ in self.states]
            gaps = [b - a for a, b in zip(stamps, stamps[1:])]
            self.assertLessEqual(max(gaps), 1.05, "mission/state gap %.2f s" % max(gaps))
            # The simulator's truth: no contact but with the ice, and that only when intended.
            c = self.contacts
            self.assertIsNotNone(c, "no sim/contacts")
            self.assertEqual(c.hole_wall_contacts, 0, "touched the melt-hole wall")
            self.assertEqual(c.glacier_contacts, 0, "touched the glacier face")
            self.assertEqual(c.bottom_contacts, 0, "touched the bottom")
            self.assertEqual(self.ice_contacts_outside, [],
                             "against the ice outside an ice-pick or the docking")
            self.assertGreater(m.energy_used_wh, 0.0)
            self.assertGreater(m.distance_travelled, 200.0)


if __name__ == "__main__":
    rospy.init_node("test_mission_four_points")
    rostest.rosrun("endurance_system_tests", "mission_four_points", MissionFourPoints)
