#!/usr/bin/env python3
"""System test of launch/sim.launch: /clock advances, sim/ground_truth publishes finite poses in
`map`, the controller publishes thruster commands (idle: zero, no setpoint), and the vehicle comes to
rest against the ice underside within `~rest_within` seconds of simulated time. The rest time is
recorded in the callbacks, so a simulator running hundreds of times faster than real time cannot
slip past the deadline between two polls."""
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
        self.first = None
        self.last = None
        self.n_odom = 0
        self.touching_ice = False
        self.contacts = None
        self.thrust = None
        self.rest_time = None   # sim time [s] after start when first resting against the ice
        rospy.Subscriber('/clock', Clock, self._clock)
        rospy.Subscriber('sim/ground_truth', Odometry, self._odom)
        rospy.Subscriber('sim/contacts', ContactState, self._contacts)
        rospy.Subscriber('thrusters/command', ThrusterCommand, self._thrust)

    def _clock(self, m):
        with self.lock:
            self.clock.append(m.clock.to_sec())

    def _odom(self, m):
        with self.lock:
            if self.first is None:
                self.first = m
            self.last = m
            self.n_odom += 1
            if (self.rest_time is None and self.touching_ice
                    and abs(m.twist.twist.linear.z) < 0.02):
                self.rest_time = m.header.stamp.to_sec() - self.first.header.stamp.to_sec()

    def _contacts(self, m):
        with self.lock:
            self.contacts = m
            self.touching_ice = m.touching_ice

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
        self.assertTrue(self._wait(lambda: self.n_odom > 10, 60.0), 'no sim/ground_truth')
        self.assertEqual(self.first.header.frame_id, 'map')

        def elapsed():
            return self.last.header.stamp.to_sec() - self.first.header.stamp.to_sec()
        self.assertTrue(self._wait(lambda: self.rest_time is not None or elapsed() > rest_within,
                                   180.0), 'simulation too slow')
        with self.lock:
            rest_time = self.rest_time
            last = self.last
            contacts = self.contacts
            thrust = self.thrust
            clock = list(self.clock)
        p = last.pose.pose.position
        self.assertTrue(all(math.isfinite(v) for v in (p.x, p.y, p.z)))
        self.assertIsNotNone(rest_time, 'not resting against the ice after %.0f s of sim time: '
                             'z=%.2f vz=%.3f' % (rest_within, p.z, last.twist.twist.linear.z))
        self.assertLessEqual(rest_time, rest_within)
        self.assertLess(p.z, -2.5, 'resting under the ice (3.2-3.8 m draft), not in the hole')
        self.assertGreater(clock[-1], clock[0])
        self.assertIsNotNone(thrust, 'controller published no thruster command')
        self.assertEqual(len(thrust.thrust), 6)
        self.assertTrue(all(t == 0.0 for t in thrust.thrust), 'idle vehicle must not thrust')
        self.assertEqual(contacts.bottom_contacts, 0)
        self.assertEqual(contacts.hole_wall_contacts, 0)


if __name__ == '__main__':
    rospy.init_node('test_sim_bringup')
    rosunit.unitrun('endurance_system_tests', 'sim_bringup', SimBringup)
