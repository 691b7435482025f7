#!/usr/bin/env python3
"""The profiler nodelet against the fake plant: a bad goal is rejected naming the field, a full
cast stops 1 m above the bottom, photographs, stows and publishes its binned profile and tf, a
preempt mid-descent retracts, manual moves work."""
import math
import threading
import unittest

import actionlib
import rospy
import tf2_ros
from endurance_msgs.msg import BinnedProfile, ProfileAction, ProfileGoal, ProfileResult
from endurance_msgs.srv import SpoolManual, SpoolManualRequest
from diagnostic_msgs.msg import DiagnosticArray
from std_msgs.msg import Float64


class TestProfilerNode(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_profiler_node")
        cls.client = actionlib.SimpleActionClient("profile", ProfileAction)
        assert cls.client.wait_for_server(rospy.Duration(30.0)), "no profile action server"
        # The fake drivers must be up (and the DVL prior received) before the first goal.
        rospy.wait_for_message("fake/payout", Float64, 30.0)
        rospy.sleep(1.0)
        cls.payout = 0.0
        cls.profiles = []
        cls.lock = threading.Lock()
        rospy.Subscriber("fake/payout", Float64, cls.on_payout)
        rospy.Subscriber("profile/binned", BinnedProfile, cls.on_profile)
        cls.diagnostics = []
        rospy.Subscriber("/diagnostics", DiagnosticArray, cls.on_diagnostics)
        cls.tf_buffer = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf_buffer)

    @classmethod
    def on_payout(cls, msg):
        cls.payout = msg.data

    @classmethod
    def on_profile(cls, msg):
        with cls.lock:
            cls.profiles.append(msg)

    @classmethod
    def on_diagnostics(cls, msg):
        with cls.lock:
            cls.diagnostics.extend(s for s in msg.status if "profiler" in s.name)

    def wait_stowed(self):
        deadline = rospy.Time.now() + rospy.Duration(60.0)
        while rospy.Time.now() < deadline and self.payout > 0.05:
            rospy.sleep(0.2)

    def test_a_bad_goal_is_rejected_naming_the_field(self):
        goal = ProfileGoal(target_height=float("nan"))
        self.client.send_goal(goal)
        self.assertTrue(self.client.wait_for_result(rospy.Duration(10.0)))
        result = self.client.get_result()
        self.assertEqual(result.outcome, ProfileResult.OUTCOME_REJECTED)
        self.assertIn("target_height", result.message)
        goal = ProfileGoal(max_payout=1000.0)
        self.client.send_goal(goal)
        self.assertTrue(self.client.wait_for_result(rospy.Duration(10.0)))
        self.assertIn("max_payout", self.client.get_result().message)
        self.assertEqual(self.client.get_state(), actionlib.GoalStatus.ABORTED)

    def test_b_full_cast(self):
        feedback = []
        self.client.send_goal(ProfileGoal(descent_speed=0.5, bottom_images=True),
                              feedback_cb=lambda f: feedback.append(f))
        rospy.sleep(5.0)
        transform = self.tf_buffer.lookup_transform("spooler_link", "sonde_link", rospy.Time(0),
                                                    rospy.Duration(5.0))
        self.assertLessEqual(transform.transform.translation.z, 0.0)
        self.assertTrue(self.client.wait_for_result(rospy.Duration(180.0)))
        result = self.client.get_result()
        self.assertEqual(self.client.get_state(), actionlib.GoalStatus.SUCCEEDED, result.message)
        self.assertEqual(result.outcome, ProfileResult.OUTCOME_SUCCEEDED)
        self.assertAlmostEqual(result.final_height, 1.0, delta=0.1)
        # bottom 10 m, altimeter 0.3 m below the port: the port stops at 10 - 1.3 m
        self.assertAlmostEqual(result.deepest_depth, 8.7, delta=0.1)
        self.assertEqual(result.images_taken, 11)
        self.assertGreater(result.samples, 100)
        states = set(f.state for f in feedback)
        for s in ("DESCENDING", "IMAGING"):
            self.assertIn(s, states)
        self.assertIn("ALTIMETER_LOCKED", set(f.estimator_state for f in feedback))
        self.wait_stowed()
        self.assertLess(self.payout, 0.05)
        rospy.sleep(1.0)
        with self.lock:
            self.assertGreaterEqual(len(self.profiles), 1)
            profile = self.profiles[-1]
        self.assertEqual(profile.total_samples, result.samples)
        self.assertEqual(sum(b.count for b in profile.bins), result.samples)
        self.assertAlmostEqual(profile.bin_size, 0.1)
        self.assertEqual(len(profile.instrument_names), 9)
        self.assertAlmostEqual(profile.position.x, 12.0)
        filled = [b for b in profile.bins if b.count > 0]
        self.assertGreaterEqual(len(filled), 0.99 * len(profile.bins))

    def test_c_preempt_mid_descent_retracts(self):
        self.client.send_goal(ProfileGoal(descent_speed=0.3))
        deadline = rospy.Time.now() + rospy.Duration(60.0)
        while rospy.Time.now() < deadline and self.payout < 1.5:
            rospy.sleep(0.1)
        self.assertGreater(self.payout, 1.5)
        self.client.cancel_goal()
        self.assertTrue(self.client.wait_for_result(rospy.Duration(120.0)))
        self.assertEqual(self.client.get_state(), actionlib.GoalStatus.PREEMPTED)
        self.assertEqual(self.client.get_result().outcome, ProfileResult.OUTCOME_PREEMPTED)
        self.assertLess(self.payout, 0.05)

    def test_e_diagnostics(self):
        deadline = rospy.Time.now() + rospy.Duration(5.0)
        while rospy.Time.now() < deadline and not self.diagnostics:
            rospy.sleep(0.2)
        with self.lock:
            self.assertTrue(self.diagnostics)
            status = self.diagnostics[-1]
        values = {kv.key: kv.value for kv in status.values}
        self.assertIn("estimator_state", values)
        self.assertGreater(int(values["casts"]), 1)
        self.assertGreater(int(values["altimeter_accepted"]), 0)

    def test_d_manual_moves(self):
        rospy.wait_for_service("profile/manual", 10.0)
        manual = rospy.ServiceProxy("profile/manual", SpoolManual)
        res = manual(SpoolManualRequest(mode=SpoolManualRequest.RELATIVE, distance=1.0, speed=0.3))
        self.assertTrue(res.success, res.message)
        self.assertAlmostEqual(res.payout, 1.0, delta=0.05)
        res = manual(SpoolManualRequest(mode=7))
        self.assertFalse(res.success)
        self.assertIn("mode", res.message)
        res = manual(SpoolManualRequest(mode=SpoolManualRequest.STOW))
        self.assertTrue(res.success, res.message)
        self.assertLess(res.payout, 0.05)


if __name__ == "__main__":
    import rostest
    rostest.rosrun("endurance_sonde", "test_profiler_node", TestProfilerNode)
