#!/usr/bin/env python3
"""System test of launch/sim.launch: /clock advances, sim/ground_truth publishes finite poses in
`map`, the controller publishes thruster commands (idle: zero, no setpoint), and the vehicle comes to
rest against the ice underside within `~rest_within` seconds of simulated time."""
import math
import threading
import time
import unittest

import rospy
import rosunit
from endurance_msgs.msg import ContactState, ThrusterCommand
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock


class SimBringup(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.clock = []
        self.odom = []
        self.contacts = None
        self.thrust = None
        rospy.Subscriber('/clock', Clock, lambda m: self._add(self.clock, m.clock.to_sec()))
        rospy.Subscriber('sim/ground_truth', Odometry, lambda m: self._add(self.odom, m))
        rospy.Subscriber('sim/contacts', ContactState, self._contacts)
        rospy.Subscriber('thrusters/command', ThrusterCommand, self._thrust)

    def _add(self, seq, item):
        with self.lock:
            seq.append(item)

    def _contacts(self, m):
        with self.lock:
            self.contacts = m

    def _thrust(self, m):
        with self.lock:
            self.thrust = m

    def _wait(self, pred, wall_timeout):
        t0 = time.monotonic()
        while time.monotonic() - t0 < wall_timeout and not rospy.is_shutdown():
            with self.lock:
                if pred():
                    return True
            time.sleep(0.05)
        return False

    def test_rises_to_ice(self):
        rest_within = rospy.get_param('~rest_within', 60.0)
        self.assertTrue(self._wait(lambda: len(self.clock) > 10, 60.0), 'no /clock')
        self.assertTrue(self._wait(lambda: len(self.odom) > 10, 60.0), 'no sim/ground_truth')
        with self.lock:
            first = self.odom[0]
        self.assertEqual(first.header.frame_id, 'map')
        start = first.header.stamp.to_sec()
        # Resting: touching the ice, vertical speed ~0, before rest_within seconds of sim time.
        def resting():
            if not self.odom or self.contacts is None:
                return False
            o = self.odom[-1]
            return (self.contacts.touching_ice and abs(o.twist.twist.linear.z) < 0.02
                    and o.header.stamp.to_sec() - start <= rest_within)
        def past_deadline():
            return self.odom and self.odom[-1].header.stamp.to_sec() - start > rest_within
        self.assertTrue(self._wait(lambda: resting() or past_deadline(), 180.0), 'sim too slow')
        with self.lock:
            ok = resting()
            last = self.odom[-1]
            contacts = self.contacts
            thrust = self.thrust
            clock = list(self.clock)
        p = last.pose.pose.position
        self.assertTrue(all(math.isfinite(v) for v in (p.x, p.y, p.z)))
        self.assertTrue(ok, 'not resting against the ice after %.0f s sim time: z=%.2f vz=%.3f '
                        'touching_ice=%s' % (rest_within, p.z, last.twist.twist.linear.z,
                                             contacts.touching_ice if contacts else None))
        self.assertGreater(clock[-1], clock[0])
        self.assertIsNotNone(thrust, 'controller published no thruster command')
        self.assertEqual(len(thrust.thrust), 6)
        self.assertTrue(all(t == 0.0 for t in thrust.thrust), 'idle vehicle must not thrust')
        self.assertEqual(contacts.bottom_contacts, 0)
        self.assertEqual(contacts.hole_wall_contacts, 0)


if __name__ == '__main__':
    rospy.init_node('test_sim_bringup')
    rosunit.unitrun('endurance_system_tests', 'sim_bringup', SimBringup)
