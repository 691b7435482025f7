#!/usr/bin/env python3
"""rostest of lake_sim: clock, ground truth, contacts, latched world markers, rise to the ice, and
the thruster command path."""
import math
import threading
import time
import unittest

import rospy
import rostest
from endurance_msgs.msg import ContactState, ThrusterCommand
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from visualization_msgs.msg import Marker, MarkerArray


class LakeSimTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.clock = []
        self.odom = None
        self.first_odom = None
        self.contacts = None
        self.markers = None
        self.rest_time = None  # sim time [s] of the first message showing the vehicle at rest
        rospy.Subscriber('/clock', Clock, self._clock)
        rospy.Subscriber('sim/ground_truth', Odometry, self._odom)
        rospy.Subscriber('sim/contacts', ContactState, self._contacts)
        rospy.Subscriber('sim/world_markers', MarkerArray, self._markers)
        self.cmd_pub = rospy.Publisher('thrusters/command', ThrusterCommand, queue_size=10)

    def _clock(self, m):
        with self.lock:
            if len(self.clock) < 1000:
                self.clock.append(m.clock.to_sec())

    def _odom(self, m):
        with self.lock:
            self.odom = m
            if self.first_odom is None:
                self.first_odom = m

    def _contacts(self, m):
        with self.lock:
            self.contacts = m
            # Decided in the callback: as fast as possible, the sim outruns any polling loop.
            if (self.rest_time is None and m.touching_ice and self.odom is not None and
                    abs(self.odom.twist.twist.linear.z) < 0.005):
                self.rest_time = m.header.stamp.to_sec()

    def _markers(self, m):
        with self.lock:
            self.markers = m

    def _wait(self, pred, wall_timeout):
        t0 = time.monotonic()
        while time.monotonic() - t0 < wall_timeout and not rospy.is_shutdown():
            with self.lock:
                if pred():
                    return True
            time.sleep(0.02)
        return False

    def test_sim(self):
        self.assertTrue(self._wait(lambda: len(self.clock) > 20 and self.odom is not None, 30.0),
                        'no /clock or sim/ground_truth')
        with self.lock:
            clock = list(self.clock)
            first = self.first_odom
        self.assertTrue(all(b >= a for a, b in zip(clock, clock[1:])), 'clock went backwards')
        self.assertTrue(self._wait(lambda: self.clock[-1] > clock[0] + 1.0, 30.0),
                        'clock does not advance')
        self.assertEqual(first.header.frame_id, 'map')
        self.assertEqual(first.child_frame_id, 'base_link')
        start = first.header.stamp.to_sec()
        # Starts near the initial pose of sim.yaml (5 m east of the hole at 5 m depth).
        self.assertAlmostEqual(first.pose.pose.position.x, 5.0, delta=0.1)
        self.assertAlmostEqual(first.pose.pose.position.z, -5.0, delta=0.2)

        def late():
            return self.odom.header.stamp.to_sec() - start > 60.0

        self.assertTrue(self._wait(lambda: self.rest_time is not None or late(), 120.0),
                        'sim too slow')
        with self.lock:
            rest_time = self.rest_time
            odom, contacts = self.odom, self.contacts
        p = odom.pose.pose.position
        self.assertIsNotNone(rest_time, 'not resting against the ice within 60 s: z=%.3f' % p.z)
        self.assertLessEqual(rest_time - start, 60.0)
        self.assertTrue(contacts.touching_ice)
        # The hull top (0.8 m above base_link) at the ice underside (3.0-3.5 m draft here).
        self.assertGreater(p.z + 0.8, -3.6)
        self.assertLess(p.z + 0.8, -2.9)
        self.assertEqual(contacts.ice_contacts, 1)
        self.assertEqual(contacts.bottom_contacts, 0)
        self.assertEqual(contacts.hole_wall_contacts, 0)
        self.assertEqual(contacts.glacier_contacts, 0)
        self.assertLess(contacts.max_penetration, 0.005)

        # World markers, latched: the bottom mesh, the ice, the hole, the glacier, the transponder.
        self.assertTrue(self._wait(lambda: self.markers is not None, 10.0), 'no world markers')
        with self.lock:
            markers = {m.ns: m for m in self.markers.markers}
        for ns in ('lake_bottom', 'ice_underside', 'melt_hole', 'glacier_face', 'usbl_transponder',
                   'labels'):
            self.assertIn(ns, markers)
        bottom = markers['lake_bottom']
        self.assertEqual(bottom.type, Marker.TRIANGLE_LIST)
        self.assertEqual(bottom.header.frame_id, 'map')
        self.assertGreater(len(bottom.points), 3000)
        self.assertEqual(len(bottom.points) % 3, 0)
        self.assertEqual(len(bottom.colors), len(bottom.points))
        self.assertLess(min(q.z for q in bottom.points), -35.0)
        self.assertLess(markers['ice_underside'].color.a, 1.0)
        self.assertAlmostEqual(markers['usbl_transponder'].pose.position.z, -8.0, delta=1e-6)

        # Thrusters down: the vehicle leaves the ice.
        cmd = ThrusterCommand()
        cmd.thrust = [0.0, 0.0, 0.0, 0.0, -150.0, -150.0]
        z0 = p.z
        t0 = time.monotonic()
        left = False
        while time.monotonic() - t0 < 30.0 and not rospy.is_shutdown():
            cmd.header.stamp = rospy.Time.now()
            self.cmd_pub.publish(cmd)
            time.sleep(0.02)
            with self.lock:
                if self.odom.pose.pose.position.z < z0 - 0.5 and not self.contacts.touching_ice:
                    left = True
                    vz = self.odom.twist.twist.linear.z  # while thrusting down
                    z = self.odom.pose.pose.position.z
                    break
        self.assertTrue(left, 'thruster command did not move the vehicle down')
        self.assertTrue(math.isfinite(z))
        self.assertLess(vz, -0.05)  # body z = map z when level


if __name__ == '__main__':
    rospy.init_node('test_lake_sim')
    rostest.rosrun('endurance_sim', 'lake_sim_rostest', LakeSimTest)
