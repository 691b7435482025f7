#!/usr/bin/env python3
"""Dock action through the full vehicle dynamics (dock_ascent_dynamics.test).

1. Preempt: an ASCEND goal cancelled during the search leaves the vehicle hovering: the last
   setpoint holds depth with zero surge/sway, the thrusts stay finite and within the rating, and
   the vehicle stays put.
2. Ascent: an ASCEND goal from 1.5 m off the hole axis at 5 m depth succeeds; the vehicle ends
   in the hole with its hull top near the water line, and the hull never touched the hole wall
   or the ice underside (sim/contacts counts every contact event).

The hole and the hull come from the same files the simulator reads (world and vehicle YAML)."""
import math
import threading
import unittest

import actionlib
import rospy
import rosunit
import yaml
from actionlib_msgs.msg import GoalStatus
from endurance_msgs.msg import (ContactState, DockAction, DockGoal, DockResult, ThrusterCommand,
                                VelocitySetpoint)
from nav_msgs.msg import Odometry


class DockDynamics(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with open(rospy.get_param('~world_file')) as f:
            world = yaml.safe_load(f)
        with open(rospy.get_param('~vehicle_file')) as f:
            vehicle = yaml.safe_load(f)
        cls.hole = world['melt_hole']['centre']
        cls.hole_radius = world['melt_hole']['radius']
        # Ice underside at the hole (the world's draft field, as the simulator evaluates it).
        ice = world['ice']
        cls.draft = ice['mean_draft'] + sum(
            u['amplitude'] * math.cos(2.0 * math.pi / u['wavelength'] *
                                      (math.cos(u['heading']) * cls.hole[0] +
                                       math.sin(u['heading']) * cls.hole[1]) + u['phase'])
            for u in ice.get('undulations', []))
        cls.hull_radius = vehicle['vehicle']['hull_radius']
        cls.half_height = 0.5 * vehicle['vehicle']['hull_height']
        cls.max_thrust = vehicle['thrusters']['max_thrust']
        cls.lock = threading.Lock()
        cls.odom = None
        cls.contacts = None
        cls.setpoint = None
        cls.thrust = None
        cls.track = []  # (t, x, y, z) while a goal runs
        cls.recording = False
        rospy.Subscriber('sim/ground_truth', Odometry, cls.on_odom, queue_size=50)
        rospy.Subscriber('sim/contacts', ContactState, cls.on_contacts, queue_size=5)
        rospy.Subscriber('cmd/velocity', VelocitySetpoint, cls.on_setpoint, queue_size=5)
        rospy.Subscriber('thrusters/command', ThrusterCommand, cls.on_thrust, queue_size=5)
        cls.client = actionlib.SimpleActionClient('dock', DockAction)
        assert cls.client.wait_for_server(rospy.Duration(60.0)), 'no dock action server'
        deadline = rospy.Time.now() + rospy.Duration(30.0)
        while cls.odom is None or cls.contacts is None:
            assert rospy.Time.now() < deadline, 'no sim/ground_truth or sim/contacts'
            rospy.sleep(0.1)

    @classmethod
    def on_odom(cls, m):
        with cls.lock:
            cls.odom = m
            if cls.recording:
                p = m.pose.pose.position
                cls.track.append((m.header.stamp.to_sec(), p.x, p.y, p.z))

    @classmethod
    def on_contacts(cls, m):
        with cls.lock:
            cls.contacts = m

    @classmethod
    def on_setpoint(cls, m):
        with cls.lock:
            cls.setpoint = m

    @classmethod
    def on_thrust(cls, m):
        with cls.lock:
            cls.thrust = m

    def position(self):
        with self.lock:
            p = self.odom.pose.pose.position
            return p.x, p.y, p.z

    def offset(self, x, y):
        return math.hypot(x - self.hole[0], y - self.hole[1])

    def test_1_preempt_leaves_the_vehicle_hovering(self):
        self.client.send_goal(DockGoal(mode=DockGoal.MODE_ASCEND))
        rospy.sleep(1.5)  # sim time: the search is under way, the vehicle speeding up
        with self.lock:
            v0 = math.hypot(self.odom.twist.twist.linear.x, self.odom.twist.twist.linear.y)
        self.client.cancel_goal()
        self.assertTrue(self.client.wait_for_result(rospy.Duration(10.0)))
        self.assertEqual(self.client.get_state(), GoalStatus.PREEMPTED)
        self.assertEqual(self.client.get_result().outcome, DockResult.OUTCOME_PREEMPTED)
        rospy.sleep(0.5)
        with self.lock:
            sp = self.setpoint
        # The server's last word: hold the current depth, no horizontal motion.
        self.assertEqual(sp.depth_mode, VelocitySetpoint.DEPTH_MODE_HOLD)
        self.assertEqual((sp.surge, sp.sway), (0.0, 0.0))
        held = sp.depth
        rospy.sleep(2.5)  # the server keeps the hover commanded for ~hold_after = 3 s
        with self.lock:
            thrust = list(self.thrust.thrust)
            twist = self.odom.twist.twist.linear
        _, _, z = self.position()
        for t in thrust:
            self.assertTrue(math.isfinite(t))
            self.assertLessEqual(abs(t), self.max_thrust + 1e-6)
        speed = math.hypot(twist.x, twist.y)
        rospy.loginfo('preempt: held depth %.2f m, depth now %.2f m, horizontal speed %.3f m/s '
                      '(%.3f m/s at the cancel)', held, -z, speed, v0)
        # Braking: the controller's velocity loop has a time constant of a few seconds.
        self.assertGreater(v0, 0.05)
        self.assertLess(speed, 0.5 * v0)
        self.assertLess(abs(-z - held), 0.1)
        # Then the setpoints stop and the controller idles every thruster (setpoint timeout
        # 1 s): the safe state under the ice, the slight positive buoyancy holds it there.
        rospy.sleep(3.0)
        with self.lock:
            thrust = list(self.thrust.thrust)
        self.assertEqual(thrust, [0.0] * len(thrust))

    def test_2_ascent_through_the_hole(self):
        with self.lock:
            c0 = self.contacts
            DockDynamics.track = []
            DockDynamics.recording = True
        x0, y0, z0 = self.position()
        rospy.loginfo('ascent from (%.2f, %.2f) at %.2f m depth, %.2f m off the axis',
                      x0, y0, -z0, self.offset(x0, y0))
        self.client.send_goal(DockGoal(mode=DockGoal.MODE_ASCEND))
        self.assertTrue(self.client.wait_for_result(rospy.Duration(240.0)),
                        'no result within 240 s of sim time')
        with self.lock:
            DockDynamics.recording = False
        result = self.client.get_result()
        rospy.loginfo('result: outcome %d "%s", %.1f s, lateral sigma (camera) %.3f m',
                      result.outcome, result.message, result.duration, result.lateral_sigma)
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED, result.message)
        self.assertEqual(result.outcome, DockResult.OUTCOME_SUCCEEDED)
        # A contact message sampled after the result.
        stamp = rospy.Time.now()
        deadline = stamp + rospy.Duration(5.0)
        while True:
            with self.lock:
                c1 = self.contacts
            if c1.header.stamp > stamp or rospy.Time.now() > deadline:
                break
            rospy.sleep(0.05)
        x, y, z = self.position()
        top = z + self.half_height  # [m] z of the hull top, 0 = water line
        rospy.loginfo('end: (%.3f, %.3f), hull top at z = %.3f m, %.3f m off the axis; contacts '
                      'ice %d, hole wall %d, max penetration %.4f m', x, y, top,
                      self.offset(x, y), c1.ice_contacts, c1.hole_wall_contacts,
                      c1.max_penetration)
        self.assertLess(self.offset(x, y), self.hole_radius - self.hull_radius)
        self.assertGreater(top, -0.2)
        self.assertLess(top, 0.2)
        self.assertEqual(c1.hole_wall_contacts - c0.hole_wall_contacts, 0)
        self.assertEqual(c1.ice_contacts - c0.ice_contacts, 0)
        self.assertFalse(c1.touching_hole_wall)
        # Lateral spread while the hull is inside the ice slab (ground truth, not the camera).
        with self.lock:
            track = list(self.track)
        inside = [self.offset(px, py) for _, px, py, pz in track if pz + self.half_height > -self.draft]
        self.assertGreater(len(inside), 10)
        sigma = math.sqrt(sum(o * o for o in inside) / len(inside))
        rospy.loginfo('in the hole: %d samples, RMS offset %.3f m, max %.3f m', len(inside),
                      sigma, max(inside))
        self.assertLess(max(inside), self.hole_radius - self.hull_radius)


    def test_3_camera_wrote_hand_labels(self):
        # upward_camera's ~labels_file: one row per image, `stamp,u,v,lit`: where the lamp is
        # while it is in the image (lit 1, or 0 in its dark phase); u, v, lit empty otherwise.
        with open(rospy.get_param('~labels_file')) as f:
            lines = f.read().splitlines()
        self.assertEqual(lines[0], 'stamp,u,v,lit')
        rows = [line.split(',') for line in lines[1:]]
        self.assertGreater(len(rows), 100)
        in_view = 0
        lit = 0
        previous = -1.0
        for stamp, u, v, on in rows:
            secs, nsecs = stamp.split('.')
            self.assertEqual(len(nsecs), 9)
            t = int(secs) + int(nsecs) * 1e-9
            self.assertGreater(t, previous)
            previous = t
            if u:
                in_view += 1
                lit += 1 if on == '1' else 0
                self.assertIn(on, ('0', '1'))
                self.assertTrue(0.0 <= float(u) <= 639.0 and 0.0 <= float(v) <= 479.0)
            else:
                self.assertEqual((v, on), ('', ''))
        # The light blinks with a duty of 0.5 and is in view for most of the ascent.
        self.assertGreater(in_view, 0.4 * len(rows))
        self.assertGreater(lit, 0.2 * in_view)
        self.assertLess(lit, 0.8 * in_view)


if __name__ == '__main__':
    rospy.init_node('test_dock_ascent_dynamics')
    rosunit.unitrun('endurance_system_tests', 'dock_ascent_dynamics', DockDynamics)
