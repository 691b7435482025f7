#!/usr/bin/env python3
"""The setpoint watchdog nodelet between a setpoint stream and the controller's input
(setpoint_watchdog.test; no executive, no simulator).

The test publishes the vehicle's odometry on nav/odom and setpoints on cmd/velocity, and reads
cmd/velocity_checked, watchdog/event and /diagnostics:
1. a setpoint inside the envelope passes unchanged;
2. a hold depth of 20 m comes out as max_transit_depth 12 m;
3. 40 m from the Taylor Glacier face (inside the 50 m keep-out), heading west toward it, the
   westward motion is removed; heading east it passes;
4. with the odometry stopped for longer than ~odom_timeout, only the safe setpoint passes
   (no horizontal motion, DEPTH_MODE_IDLE);
5. a setpoint with a NaN field is replaced by the safe setpoint;
6. a watchdog with ~lookahead = 100 s (allowed (0, 30] s): its loader exits non-zero and a FATAL
   message names ~lookahead and its range."""
import math
import subprocess
import threading
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from endurance_msgs.msg import VelocitySetpoint
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Log
from std_msgs.msg import String

NODELET = "endurance_mission/SetpointWatchdog"


class SetpointWatchdogTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.world_file = rospy.get_param("~world_file")
        cls.lock = threading.Lock()
        cls.checked = []
        cls.events = []
        cls.log = []
        cls.diagnostics = []
        cls.pose = None  # (x, y, depth, yaw) published at 20 Hz while set
        rospy.Subscriber("cmd/velocity_checked", VelocitySetpoint, cls.on_checked, queue_size=100)
        rospy.Subscriber("watchdog/event", String, cls.on_event, queue_size=100)
        rospy.Subscriber("/rosout", Log, cls.on_log, queue_size=100)
        rospy.Subscriber("/diagnostics", DiagnosticArray, cls.on_diagnostics, queue_size=10)
        cls.pub_odom = rospy.Publisher("nav/odom", Odometry, queue_size=10)
        cls.pub_sp = rospy.Publisher("cmd/velocity", VelocitySetpoint, queue_size=10)
        cls.odom_timer = rospy.Timer(rospy.Duration(0.05), cls.publish_odom)
        deadline = rospy.Time.now() + rospy.Duration(30.0)
        while rospy.Time.now() < deadline and (cls.pub_sp.get_num_connections() == 0 or
                                               cls.pub_odom.get_num_connections() == 0):
            rospy.sleep(0.1)

    @classmethod
    def on_checked(cls, msg):
        with cls.lock:
            cls.checked.append(msg)

    @classmethod
    def on_event(cls, msg):
        with cls.lock:
            cls.events.append(msg.data)

    @classmethod
    def on_log(cls, msg):
        with cls.lock:
            cls.log.append(msg)

    @classmethod
    def on_diagnostics(cls, msg):
        with cls.lock:
            cls.diagnostics.extend(msg.status)

    @classmethod
    def publish_odom(cls, _):
        pose = cls.pose
        if pose is None:
            return
        x, y, depth, yaw = pose
        m = Odometry()
        m.header.stamp = rospy.Time.now()
        m.header.frame_id = "map"
        m.child_frame_id = "base_link"
        m.pose.pose.position.x = x
        m.pose.pose.position.y = y
        m.pose.pose.position.z = -depth
        m.pose.pose.orientation.z = math.sin(yaw / 2.0)
        m.pose.pose.orientation.w = math.cos(yaw / 2.0)
        cls.pub_odom.publish(m)

    def wait_for(self, condition, timeout):
        deadline = rospy.Time.now() + rospy.Duration(timeout)
        while rospy.Time.now() < deadline and not condition():
            rospy.sleep(0.05)
        return condition()

    def at(self, x, y, depth, yaw):
        type(self).pose = (x, y, depth, yaw)
        rospy.sleep(0.3)  # several odometry messages reach the watchdog

    def send(self, surge=0.0, sway=0.0, depth_mode=VelocitySetpoint.DEPTH_MODE_HOLD, depth=6.0,
             heave=0.0):
        """Publishes a setpoint and returns what the watchdog passed on for it."""
        sp = VelocitySetpoint()
        sp.header.stamp = rospy.Time.now()
        sp.surge, sp.sway, sp.heave = surge, sway, heave
        sp.depth_mode, sp.depth = depth_mode, depth
        sp.heading_mode = VelocitySetpoint.HEADING_MODE_RATE
        with self.lock:
            n = len(self.checked)
        self.pub_sp.publish(sp)
        self.assertTrue(self.wait_for(lambda: len(self.checked) > n, 5.0),
                        "nothing on cmd/velocity_checked")
        with self.lock:
            out = self.checked[n]
        self.assertEqual(out.header.stamp, sp.header.stamp)
        return out

    def assert_safe(self, out):
        self.assertEqual(out.depth_mode, VelocitySetpoint.DEPTH_MODE_IDLE)
        self.assertEqual((out.surge, out.sway, out.heave, out.yaw_rate), (0.0, 0.0, 0.0, 0.0))

    def event(self, text):
        with self.lock:
            return [e for e in self.events if text in e]

    def test_1_inside_the_envelope_passes(self):
        self.at(200.0, 0.0, 6.0, 0.0)
        out = self.send(surge=0.5, sway=0.1, depth=6.0)
        self.assertEqual((out.surge, out.sway, out.depth), (0.5, 0.1, 6.0))
        self.assertEqual(out.depth_mode, VelocitySetpoint.DEPTH_MODE_HOLD)

    def test_2_too_deep_is_clamped(self):
        self.at(200.0, 0.0, 6.0, 0.0)
        out = self.send(surge=0.5, depth=20.0)
        self.assertEqual(out.depth, 12.0)
        self.assertEqual(out.surge, 0.5)
        self.assertTrue(self.wait_for(lambda: self.event("depth_ceiling"), 5.0),
                        "no watchdog/event naming depth_ceiling")

    def test_3_toward_the_glacier_inside_the_keep_out(self):
        self.at(-1200.0, 0.0, 6.0, math.pi)  # ~41 m east of the face, heading west
        out = self.send(surge=0.5, depth=6.0)
        # Body -> map for a vehicle facing west: east = -surge, north = -sway.
        self.assertLess(abs(out.surge), 0.01, "still moving toward the glacier face")
        self.assertTrue(self.wait_for(lambda: self.event("glacier"), 5.0),
                        "no watchdog/event naming the glacier keep-out")
        self.assertIn("inside the 50 m keep-out from the glacier face", self.event("glacier")[0])
        self.at(-1200.0, 0.0, 6.0, 0.0)  # heading east, away from it
        out = self.send(surge=0.5, depth=6.0)
        self.assertEqual(out.surge, 0.5)

    def test_4_stale_odometry_gives_the_safe_setpoint(self):
        self.at(200.0, 0.0, 6.0, 0.0)
        self.assertEqual(self.send(surge=0.5).surge, 0.5)
        type(self).pose = None  # odometry stops
        rospy.sleep(1.0)  # > odom_timeout 0.5 s
        out = self.send(surge=0.5, depth=6.0)
        self.assert_safe(out)
        self.assertTrue(self.wait_for(lambda: self.event("stale_odometry"), 5.0),
                        "no watchdog/event naming stale_odometry")
        warn = lambda: [s for s in self.diagnostics if s.level == DiagnosticStatus.WARN and
                        "setpoint watchdog" in s.name and "odometry" in s.message]
        self.assertTrue(self.wait_for(lambda: warn(), 5.0), "no WARN diagnostic on stale odometry")
        self.at(200.0, 0.0, 6.0, 0.0)  # odometry back: setpoints pass again
        self.assertEqual(self.send(surge=0.5).surge, 0.5)

    def test_5_nan_gives_the_safe_setpoint(self):
        self.at(200.0, 0.0, 6.0, 0.0)
        out = self.send(surge=float("nan"), depth=6.0)
        self.assert_safe(out)
        self.assertTrue(self.wait_for(lambda: self.event("non_finite"), 5.0),
                        "no watchdog/event naming non_finite")

    def test_6_bad_parameter_stops_the_loader(self):
        name = "watchdog_bad_lookahead"
        rospy.set_param("/%s/world_file" % name, self.world_file)
        rospy.set_param("/%s/lookahead" % name, 100.0)
        loader = subprocess.Popen(["rosrun", "nodelet", "nodelet", "load", NODELET,
                                   "watchdog_manager", "__name:=" + name])
        try:
            self.assertTrue(self.wait_for(lambda: loader.poll() is not None, 30.0),
                            "the loader of a watchdog with ~lookahead = 100 s is still running")
            self.assertNotEqual(loader.returncode, 0)
            fatal = lambda: [m for m in self.log if m.level == Log.FATAL and "~lookahead" in m.msg]
            self.assertTrue(self.wait_for(lambda: fatal(), 10.0),
                            "no FATAL message naming ~lookahead")
            self.assertIn(name, fatal()[0].msg)
            self.assertIn("outside (0, 30] s", fatal()[0].msg)
        finally:
            if loader.poll() is None:
                loader.terminate()
            loader.wait()


if __name__ == "__main__":
    rospy.init_node("test_setpoint_watchdog")
    rostest.rosrun("endurance_mission", "setpoint_watchdog_checks", SetpointWatchdogTest)
