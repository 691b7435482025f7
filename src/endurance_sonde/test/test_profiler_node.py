#!/usr/bin/env python3
"""The profiler nodelet against the fake plant: a bad goal is rejected naming the field, a full
cast stops 1 m above the bottom, photographs, stows and publishes its binned profile and tf, a
preempt mid-descent retracts, manual moves work. The ice-pick is the mission's (mission/ice_pick,
faked): a goal while it is not SETTLED waits naming its state and aborts after ice_pick_timeout; a
CONTACT or RISING mid-cast retracts the sonde; a stale state (none coming, or stamped too long
ago) is not an ice-pick."""
import math
import threading
import unittest

import actionlib
import rospy
import tf2_ros
from endurance_msgs.msg import (BinnedProfile, IcePickState, ProfileAction, ProfileGoal,
                                ProfileResult)
from endurance_msgs.srv import SpoolManual, SpoolManualRequest
from diagnostic_msgs.msg import DiagnosticArray
from std_msgs.msg import Float64, String

ICE_PICK_TIMEOUT = 8.0  # [s] as in profiler_node.test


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
        cls.ice_pick = None
        cls.ice_pick_received = None
        rospy.Subscriber("mission/ice_pick", IcePickState, cls.on_ice_pick)
        cls.vehicle_pub = rospy.Publisher("fake/vehicle", String, queue_size=1, latch=True)

    @classmethod
    def on_ice_pick(cls, msg):
        with cls.lock:
            cls.ice_pick = msg
            cls.ice_pick_received = rospy.Time.now()

    def set_vehicle(self, mode, state=None):
        """Commands the fake vehicle's ice-pick and waits until mission/ice_pick shows it (state
        None: until it is silent; mode 'late': stamped over 2 s before its arrival)."""
        self.vehicle_pub.publish(String(mode))
        deadline = rospy.Time.now() + rospy.Duration(10.0)
        while rospy.Time.now() < deadline:
            with self.lock:
                msg, received = self.ice_pick, self.ice_pick_received
            if state is None:
                if received is None or rospy.Time.now() - received > rospy.Duration(0.5):
                    return
            elif msg is not None and msg.state == state and \
                    rospy.Time.now() - received < rospy.Duration(0.2) and \
                    (mode != "late" or received - msg.header.stamp > rospy.Duration(2.0)):
                return
            rospy.sleep(0.05)
        self.fail("the fake vehicle did not switch to '%s'" % mode)

    def setUp(self):
        self.set_vehicle("resting", IcePickState.SETTLED)

    def tearDown(self):
        self.set_vehicle("resting", IcePickState.SETTLED)
        if self.client.get_state() in (actionlib.GoalStatus.ACTIVE, actionlib.GoalStatus.PENDING):
            self.client.cancel_goal()
            self.client.wait_for_result(rospy.Duration(60.0))
        self.wait_stowed()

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
        # The mission's ice-pick as the profiler judges it: the fake vehicle rests.
        self.assertEqual(values["ice_pick"], "SETTLED (touching the ice and still for 5 s)")
        self.assertEqual(values["ice_picked"], "yes")

    def test_f_a_goal_while_not_settled_waits_then_aborts_naming_the_state(self):
        self.set_vehicle("rising", IcePickState.RISING)
        with self.lock:
            del self.diagnostics[:]
        feedback = []
        start = rospy.Time.now()
        self.client.send_goal(ProfileGoal(), feedback_cb=feedback.append)
        self.assertTrue(self.client.wait_for_result(rospy.Duration(ICE_PICK_TIMEOUT + 20.0)))
        waited = (rospy.Time.now() - start).to_sec()
        result = self.client.get_result()
        self.assertEqual(self.client.get_state(), actionlib.GoalStatus.ABORTED)
        self.assertEqual(result.outcome, ProfileResult.OUTCOME_ABORTED_FAULT)
        self.assertEqual(result.message, "ice-pick not SETTLED within ice_pick_timeout: last "
                         "RISING (vertical thrusters idle: floating up)")
        self.assertGreater(waited, ICE_PICK_TIMEOUT - 0.5)
        self.assertLess(self.payout, 0.02)  # nothing moved
        waiting = "ICE_PICK_CHECK: waiting for the ice-pick: RISING (vertical thrusters idle: " \
                  "floating up)"
        states = [f.state for f in feedback]
        self.assertIn(waiting, states)
        # Waiting all along (the last feedback is the end of the cast: DONE).
        self.assertEqual(set(states) - {"DONE"}, {waiting})
        with self.lock:
            summaries = [s.message for s in self.diagnostics]
            last = {kv.key: kv.value for kv in self.diagnostics[-1].values}
        self.assertIn(waiting, summaries)
        self.assertEqual(last["ice_pick"], "RISING (vertical thrusters idle: floating up)")
        self.assertEqual(last["ice_picked"], "no")

    def test_g_settled_then_contact_or_rising_mid_cast_retracts(self):
        for mode, state, name, reason in (
                ("contact", IcePickState.CONTACT, "CONTACT",
                 "stopped rising at the ice's draft, not yet still"),
                ("rising", IcePickState.RISING, "RISING", "vertical thrusters idle: floating up")):
            self.set_vehicle("resting", IcePickState.SETTLED)
            self.wait_stowed()
            self.client.send_goal(ProfileGoal(descent_speed=0.3))
            deadline = rospy.Time.now() + rospy.Duration(60.0)
            while rospy.Time.now() < deadline and self.payout < 1.0:
                rospy.sleep(0.05)
            self.assertGreater(self.payout, 1.0, name)
            self.set_vehicle(mode, state)
            left_at = self.payout
            self.assertTrue(self.client.wait_for_result(rospy.Duration(120.0)), name)
            result = self.client.get_result()
            self.assertEqual(self.client.get_state(), actionlib.GoalStatus.ABORTED, name)
            self.assertEqual(result.outcome, ProfileResult.OUTCOME_ABORTED_FAULT, name)
            self.assertEqual(result.message, "vehicle left the ice-pick: ice-pick %s (%s); "
                             "retracting; sonde stowed" % (name, reason))
            self.assertLess(result.deepest_depth, 4.0 + 0.8 + left_at + 0.5, name)
            self.assertLess(self.payout, 0.05, name)

    def test_h_a_stale_ice_pick_is_not_an_ice_pick(self):
        # Stamped too long ago: a goal waits, naming the age.
        self.set_vehicle("late", IcePickState.SETTLED)
        feedback = []
        self.client.send_goal(ProfileGoal(), feedback_cb=feedback.append)
        rospy.sleep(3.0)
        self.assertLess(self.payout, 0.02)
        self.assertTrue(feedback)
        self.assertTrue(all(f.state.startswith(
            "ICE_PICK_CHECK: waiting for the ice-pick: ice-pick state ") for f in feedback),
            feedback[-1].state)
        self.assertIn("s old (timeout 1 s): last SETTLED (touching the ice and still for 5 s)",
                      feedback[-1].state)
        self.client.cancel_goal()
        self.assertTrue(self.client.wait_for_result(rospy.Duration(10.0)))
        self.assertEqual(self.client.get_state(), actionlib.GoalStatus.PREEMPTED)
        self.assertLess(self.payout, 0.02)
        # None coming any more, mid-cast: the sonde is retracted.
        self.set_vehicle("resting", IcePickState.SETTLED)
        self.client.send_goal(ProfileGoal(descent_speed=0.3))
        deadline = rospy.Time.now() + rospy.Duration(60.0)
        while rospy.Time.now() < deadline and self.payout < 1.0:
            rospy.sleep(0.05)
        self.assertGreater(self.payout, 1.0)
        self.set_vehicle("silent")
        self.assertTrue(self.client.wait_for_result(rospy.Duration(120.0)))
        result = self.client.get_result()
        self.assertEqual(self.client.get_state(), actionlib.GoalStatus.ABORTED)
        self.assertEqual(result.outcome, ProfileResult.OUTCOME_ABORTED_FAULT)
        self.assertTrue(result.message.startswith("ice-pick lost: ice-pick state "),
                        result.message)
        self.assertIn("last SETTLED (touching the ice and still for 5 s); retracting",
                      result.message)
        self.assertLess(self.payout, 0.05)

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
