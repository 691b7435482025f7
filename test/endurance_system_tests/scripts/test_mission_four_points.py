#!/usr/bin/env python3
"""The profiling mission runs unattended from the release below the melt hole to docked at the
surface: every transition of /mission/state carries a reason, the state is published at >= 1 Hz,
the mission ends DONE with every point cast (one Profile result SUCCEEDED per point, each with
samples and a profile), and the simulator's contact truth shows no contact with the hole wall, the
glacier or the bottom, and ice contacts only while the executive rests the vehicle against the ice
(ICE_PICK, PROFILE) or docks it (DOCK).

With ~faults the same mission is flown with faults injected while it flies: DVL bubbles
(dvl_bubbles) for 40 s in the first transit, USBL multipath (usbl_multipath) for 60 s in the
second, the navigation filter's process killed with SIGKILL once in the third transit (a crash,
not a clean unload: it respawns from its checkpoint), and altimeter dropouts (altimeter_dropout)
throughout every cast. It must still end docked with every point cast."""
import os
import signal
import threading
import time
import unittest
from xmlrpc.client import ServerProxy

import rosgraph
import rosnode

import rospy
import rostest
from endurance_msgs.msg import (BinnedProfile, ContactState, MissionState, ProfileActionResult,
                                ProfileResult)
from endurance_msgs.srv import SetFault

ICE_STATES = ("ICE_PICK", "PROFILE", "DOCK", "DONE", "HOLD")
ICE_DEPARTURE = 10.0  # [s] of sim time after an ice-pick in which a touch is still its departure


def sigkill_node_process(node):
    """SIGKILL the process of a ROS node (pid through its slave API's getPid)."""
    uri = rosnode.get_api_uri(rosgraph.Master(rospy.get_name()), node)
    code, msg, pid = ServerProxy(uri).getPid(rospy.get_name())
    if code != 1:
        raise RuntimeError("getPid of %s: %s" % (node, msg))
    os.kill(pid, signal.SIGKILL)
    return pid


class FaultInjector:
    """Switches the simulator's faults as the mission reaches its phases (sim time)."""

    def __init__(self):
        rospy.wait_for_service("sim/set_fault", 60.0)
        self.set_fault = rospy.ServiceProxy("sim/set_fault", SetFault)
        self.transits = 0
        self.active = {}       # fault -> sim time to end it (None: until told)
        self.killed = None
        self.log = []

    def switch(self, name, on, t):
        r = self.set_fault(name, on)
        if not r.success:
            raise RuntimeError("sim/set_fault %s: %s" % (name, r.message))
        self.log.append("%.0f s: %s %s" % (t, name, "on" if on else "off"))

    def on_transition(self, to, t):
        # Altimeter dropouts through every cast, off between them.
        if to == "PROFILE" and "altimeter_dropout" not in self.active:
            self.switch("altimeter_dropout", True, t)
            self.active["altimeter_dropout"] = None
        elif to != "PROFILE" and "altimeter_dropout" in self.active:
            self.switch("altimeter_dropout", False, t)
            del self.active["altimeter_dropout"]
        if to == "TRANSIT":
            self.transits += 1
            if self.transits == 1:
                self.switch("dvl_bubbles", True, t)
                self.active["dvl_bubbles"] = t + 40.0
            elif self.transits == 2:
                self.switch("usbl_multipath", True, t)
                self.active["usbl_multipath"] = t + 60.0
            elif self.transits == 3 and self.killed is None:
                self.killed = (t + 20.0, None)  # 20 s into the leg

    def on_time(self, t):
        for name, end in list(self.active.items()):
            if end is not None and t >= end:
                self.switch(name, False, t)
                del self.active[name]
        if self.killed is not None and self.killed[1] is None and t >= self.killed[0]:
            pid = sigkill_node_process("/nav_filter")
            self.killed = (self.killed[0], pid)
            self.log.append("%.0f s: nav_filter (pid %d) killed with SIGKILL" % (t, pid))


class MissionFourPoints(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.states = []          # (sim time, MissionState) of every message
        self.transitions = []     # (from, to, reason)
        self.results = []
        self.contacts = None
        self.ice_contacts_outside = []
        self.wall_events = []     # (sim time, mission state) of each new non-ice contact
        self.contacts_at_done = None  # sim/contacts when the mission reached DONE
        self.last_on_ice = -1e9       # sim time of the last contact message in an ICE_STATE
        self.profiles = {}        # cast number -> bins of the published BinnedProfile
        self.current = None
        self.faults = FaultInjector() if rospy.get_param("~faults", False) else None
        self.pending = []  # transitions for the fault injector, outside the callback
        rospy.Subscriber("mission/state", MissionState, self.on_state, queue_size=100)
        rospy.Subscriber("profile/result", ProfileActionResult, self.on_result, queue_size=20)
        rospy.Subscriber("sim/contacts", ContactState, self.on_contacts, queue_size=20)
        rospy.Subscriber("profile/binned", BinnedProfile, self.on_profile, queue_size=20)

    def on_profile(self, m):
        with self.lock:
            self.profiles[m.cast_number] = len(m.bins)

    def on_state(self, m):
        with self.lock:
            if self.current is None and m.previous_state:
                # Joined after the first transitions (they take a fraction of a second at the
                # start): the state it came from is in the message.
                self.transitions.append(("", m.previous_state, "(before the test joined)"))
            if self.current is None or self.current.state != m.state:
                self.transitions.append((self.current.state if self.current else
                                         m.previous_state, m.state, m.reason))
                self.pending.append((m.state, m.header.stamp.to_sec()))
            self.current = m
            self.states.append((m.header.stamp.to_sec(), m))
            if m.state == "DONE" and self.contacts_at_done is None:
                self.contacts_at_done = self.contacts

    def on_result(self, m):
        with self.lock:
            self.results.append(m.result)

    def on_contacts(self, m):
        with self.lock:
            t = m.header.stamp.to_sec()
            state = self.current.state if self.current is not None else ""
            if state in ICE_STATES:
                self.last_on_ice = t
            # A new contact with the ice (an event, not the rest it is leaving: breaking away from
            # the ice after a cast takes about a second) outside an ice-pick, a cast or the
            # docking, and not in the first seconds after leaving one.
            if (self.contacts is not None and m.ice_contacts > self.contacts.ice_contacts
                    and state not in ICE_STATES and state != "DESCEND_FROM_HOLE"
                    and t - self.last_on_ice > ICE_DEPARTURE):
                self.ice_contacts_outside.append((round(t, 1), state))
            if self.contacts is not None and (
                    m.hole_wall_contacts > self.contacts.hole_wall_contacts
                    or m.bottom_contacts > self.contacts.bottom_contacts
                    or m.glacier_contacts > self.contacts.glacier_contacts):
                self.wall_events.append((round(m.header.stamp.to_sec(), 1),
                                         self.current.state if self.current else ""))
            self.contacts = m

    def test_mission_to_docked(self):
        expected = rospy.get_param("~expected_casts", 4)
        timeout = rospy.get_param("~mission_timeout", 3000.0)
        deadline = time.time() + 2600.0  # wall: ~1 x on a loaded machine
        while time.time() < deadline and not rospy.is_shutdown():
            with self.lock:
                m = self.current
                pending, self.pending = self.pending, []
            if self.faults is not None:
                for to, t in pending:
                    self.faults.on_transition(to, t)
                self.faults.on_time(rospy.get_time())
            if m is not None and (m.state in ("DONE", "ABORTED") or m.elapsed > timeout):
                break
            time.sleep(0.5)
        time.sleep(2.0)
        with self.lock:
            m = self.current
            self.assertIsNotNone(m, "no mission/state")
            summary = "\n".join("%s -> %s: %s" % t for t in self.transitions)
            if self.faults is not None:
                summary += "\nfaults: " + "; ".join(self.faults.log)
                self.assertIsNotNone(self.faults.killed and self.faults.killed[1],
                                     "the filter was never killed: " + summary)
                self.assertGreaterEqual(len(self.faults.log), 6, summary)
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
            # Each cast's binned profile (profile/binned; the result carries counts only).
            self.assertGreaterEqual(len(self.profiles), expected, self.profiles)
            for cast, bins in self.profiles.items():
                self.assertGreater(bins, 10, "cast %d: %d bins" % (cast, bins))
            # mission/state at >= 1 Hz of sim time throughout.
            stamps = [s for s, _ in self.states]
            gaps = [b - a for a, b in zip(stamps, stamps[1:])]
            # (a timer of sim time: one late callback under load shifts a gap, not the rate)
            self.assertLessEqual(max(gaps), 1.5, "mission/state gap %.2f s" % max(gaps))
            self.assertGreaterEqual(len(stamps) / (stamps[-1] - stamps[0]), 0.99)
            # The simulator's truth up to docked (afterwards the vehicle floats in the hole with its
            # thrusters off, waiting to be lifted out): no contact but with the ice, and that only
            # when intended.
            c = self.contacts_at_done
            self.assertIsNotNone(c, "no sim/contacts")
            self.assertEqual(c.hole_wall_contacts, 0,
                             "touched the melt-hole wall: %s" % self.wall_events)
            self.assertEqual(c.glacier_contacts, 0, "touched the glacier face")
            self.assertEqual(c.bottom_contacts, 0, "touched the bottom")
            self.assertEqual(self.ice_contacts_outside, [],
                             "against the ice outside an ice-pick or the docking")
            self.assertGreater(m.energy_used_wh, 0.0)
            self.assertGreater(m.distance_travelled, 200.0)


if __name__ == "__main__":
    rospy.init_node("test_mission_four_points")
    rostest.rosrun("endurance_system_tests", "mission_four_points", MissionFourPoints)
