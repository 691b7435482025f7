#!/usr/bin/env python3
"""Casts end to end: lake_sim -> device emulators (real protocols on TCP) -> the real altimeter,
sonde, spooler and DVL drivers -> the profiler -> spooler commands -> the emulated winch. Checks
against the simulator's truth of the sonde (sim/sonde_height, sim/sonde_contacts): a cast stops
1.0 +- 0.1 m above the true bottom through the soft bottom's altimeter dropouts, never touches
it, counts every sample and takes a picture per trigger; a preempt mid-descent stows the sonde;
bad goals are rejected naming the field."""
import math
import threading
import unittest

import actionlib
import rospy
import tf2_ros
from endurance_msgs.msg import (BinnedProfile, ContactState, ProfileAction, ProfileGoal,
                                ProfileResult, SondeSample, SpoolerState)
from geometry_msgs.msg import PointStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import CameraInfo, Image, Range
from std_msgs.msg import Header
from visualization_msgs.msg import MarkerArray

SPOOLER_DEPTH_OFFSET = 0.8  # [m] spooler_link below base_link (URDF, config/profiler.yaml)


class Recorder:
    """Everything the test listens to, stamped with sim time."""

    def __init__(self):
        self.lock = threading.Lock()
        self.samples = []       # (stamp, sequence)
        self.altimeter = []     # (stamp, range)
        self.height = []        # (stamp, true face height above the bottom)
        self.port = None        # latest true pressure-port position (map)
        self.contacts = None    # latest sim/sonde_contacts
        self.spooler = None     # latest spooler/state
        self.spooler_gap = 0.0  # [s] longest interval between two spooler states
        self.images = []        # stamps of sonde/camera/image_raw
        self.camera_infos = 0
        self.triggers = []      # stamps of sonde/image_trigger
        self.markers = None
        self.profiles = []
        rospy.Subscriber("sonde/sample", SondeSample, self.on_sample, queue_size=1000)
        rospy.Subscriber("sonde/altimeter", Range, self.on_altimeter, queue_size=1000)
        rospy.Subscriber("sim/sonde_height", Range, self.on_height, queue_size=1000)
        rospy.Subscriber("sim/sonde_truth", PointStamped, self.on_port, queue_size=10)
        rospy.Subscriber("sim/sonde_contacts", ContactState, self.on_contacts, queue_size=10)
        rospy.Subscriber("spooler/state", SpoolerState, self.on_spooler, queue_size=10)
        # Not sim/ground_truth (100 Hz of sim time): read once when needed, to keep this Python
        # node's load off the simulation it measures.
        rospy.Subscriber("sonde/camera/image_raw", Image, self.on_image, queue_size=100)
        rospy.Subscriber("sonde/camera/camera_info", CameraInfo, self.on_camera_info,
                         queue_size=100)
        rospy.Subscriber("sonde/image_trigger", Header, self.on_trigger, queue_size=100)
        rospy.Subscriber("profile/markers", MarkerArray, self.on_markers, queue_size=10)
        rospy.Subscriber("profile/binned", BinnedProfile, self.on_profile, queue_size=10)

    def on_sample(self, m):
        with self.lock:
            self.samples.append((m.header.stamp.to_sec(), m.sequence))

    def on_altimeter(self, m):
        with self.lock:
            self.altimeter.append((m.header.stamp.to_sec(), m.range))

    def on_height(self, m):
        with self.lock:
            self.height.append((m.header.stamp.to_sec(), m.range))

    def on_port(self, m):
        with self.lock:
            self.port = m

    def on_contacts(self, m):
        with self.lock:
            self.contacts = m

    def on_spooler(self, m):
        with self.lock:
            if self.spooler is not None:
                self.spooler_gap = max(self.spooler_gap,
                                       (m.header.stamp - self.spooler.header.stamp).to_sec())
            self.spooler = m

    def on_image(self, m):
        with self.lock:
            self.images.append(m)

    def on_camera_info(self, m):
        with self.lock:
            self.camera_infos += 1

    def on_trigger(self, m):
        with self.lock:
            self.triggers.append(m.stamp.to_sec())

    def on_markers(self, m):
        with self.lock:
            self.markers = m

    def on_profile(self, m):
        with self.lock:
            self.profiles.append(m)


class TestProfilerEndToEnd(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_profiler_e2e")
        cls.rec = Recorder()
        cls.tf_buffer = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf_buffer)
        cls.client = actionlib.SimpleActionClient("profile", ProfileAction)
        assert cls.client.wait_for_server(rospy.Duration(60.0)), "no profile action server"
        # The drivers are connected once their messages flow.
        for topic, kind in (("spooler/state", SpoolerState), ("sonde/sample", SondeSample),
                            ("sonde/altimeter", Range), ("sim/sonde_height", Range)):
            rospy.wait_for_message(topic, kind, 60.0)
        # A cast begins once the vehicle is ice-picked: resting against the ice and still (what
        # the mission waits for; the profiler's own check guards the rest of the cast).
        deadline = rospy.Time.now() + rospy.Duration(120.0)
        still_since = None
        while rospy.Time.now() < deadline:
            c = rospy.wait_for_message("sim/contacts", ContactState, 10.0)
            v = rospy.wait_for_message("sim/ground_truth", Odometry, 10.0).twist.twist.linear
            if c.touching_ice and math.sqrt(v.x**2 + v.y**2 + v.z**2) < 0.01:
                still_since = still_since or rospy.Time.now()
                if rospy.Time.now() - still_since > rospy.Duration(3.0):
                    break
            else:
                still_since = None
        assert still_since is not None, "the vehicle did not come to rest against the ice"

    def contacts(self):
        with self.rec.lock:
            c = self.rec.contacts
        self.assertIsNotNone(c, "no sim/sonde_contacts")
        return c

    def payout(self):
        with self.rec.lock:
            return self.rec.spooler.payout

    def wait_until(self, predicate, timeout):
        """Sim-time wait; False on timeout."""
        deadline = rospy.Time.now() + rospy.Duration(timeout)
        while not rospy.is_shutdown() and rospy.Time.now() < deadline:
            if predicate():
                return True
            rospy.sleep(0.1)
        return predicate()

    def test_a_bad_goals_are_rejected_naming_the_field(self):
        for goal, field in ((ProfileGoal(target_height=float("nan")), "target_height"),
                            (ProfileGoal(target_height=-1.0), "target_height"),
                            (ProfileGoal(descent_speed=-0.2), "descent_speed"),
                            (ProfileGoal(max_payout=1000.0), "max_payout"),
                            (ProfileGoal(bin_size=float("inf")), "bin_size")):
            self.client.send_goal(goal)
            self.assertTrue(self.client.wait_for_result(rospy.Duration(10.0)))
            result = self.client.get_result()
            self.assertEqual(result.outcome, ProfileResult.OUTCOME_REJECTED, field)
            self.assertIn(field, result.message)
            self.assertEqual(self.client.get_state(), actionlib.GoalStatus.ABORTED)
        self.assertLess(self.payout(), 0.05, "a rejected goal moved the winch")

    def test_b_full_cast_stops_one_metre_above_the_true_bottom(self):
        feedback = []
        geometry = []  # (tf drop, true drop, marker cable end) while descending
        with self.rec.lock:
            images_before = len(self.rec.images)
            triggers_before = len(self.rec.triggers)
            profiles_before = len(self.rec.profiles)
        self.assertEqual(self.contacts().bottom_contacts, 0)
        # 0.4 m/s down (the default is 0.25) keeps the 33 m descent short in wall-clock time.
        self.client.send_goal(ProfileGoal(target_height=1.0, descent_speed=0.4, bottom_images=True),
                              feedback_cb=feedback.append)

        def sample_geometry():
            if not feedback or feedback[-1].state != "DESCENDING" or self.payout() < 2.0:
                return False
            t = self.tf_buffer.lookup_transform("spooler_link", "sonde_link", rospy.Time(0),
                                                rospy.Duration(2.0))
            odom = rospy.wait_for_message("sim/ground_truth", Odometry, 5.0)
            with self.rec.lock:
                port, markers = self.rec.port, self.rec.markers
            true_drop = (-port.point.z) - (-odom.pose.pose.position.z + SPOOLER_DEPTH_OFFSET)
            cable = [m for m in markers.markers if m.ns == "sonde_cable"]
            geometry.append((-t.transform.translation.z, true_drop,
                             -cable[0].points[-1].z if cable else float("nan")))
            return len(geometry) >= 3

        self.wait_until(sample_geometry, 200.0)
        self.assertTrue(self.client.wait_for_result(rospy.Duration(600.0)))
        result = self.client.get_result()
        self.assertEqual(self.client.get_state(), actionlib.GoalStatus.SUCCEEDED, result.message)
        self.assertEqual(result.outcome, ProfileResult.OUTCOME_SUCCEEDED)
        self.assertTrue(self.wait_until(lambda: len(self.rec.profiles) > profiles_before, 10.0))
        rospy.sleep(1.0)  # the last images and truth messages
        with self.rec.lock:
            profile = self.rec.profiles[-1]
            start, end = profile.start_time.to_sec(), profile.end_time.to_sec()
            heights = [h for t, h in self.rec.height if start <= t <= end]
            samples = [s for s in self.rec.samples if start <= s[0] <= end]
            altimeter = [r for t, r in self.rec.altimeter if start <= t <= end]
            images = self.rec.images[images_before:]
            triggers = self.rec.triggers[triggers_before:]
            infos = self.rec.camera_infos
        contacts = self.contacts()
        duration = end - start

        # The turn-around is the cast's lowest point: the true height of the altimeter face there.
        final_height = min(heights)
        self.assertAlmostEqual(final_height, 1.0, delta=0.1)
        self.assertEqual(contacts.bottom_contacts, 0)
        self.assertFalse(contacts.touching_bottom)
        self.assertEqual(contacts.max_penetration, 0.0)
        # The soft bottom's dropouts were there and the cast went through them.
        missing = sum(1 for r in altimeter if not math.isfinite(r))
        self.assertGreater(missing, 0.15 * len(altimeter))
        self.assertLess(missing, 0.45 * len(altimeter))
        # Every sample: the sonde's line counter has no gap, and the profiler kept every sample of
        # the cast (a sample stamped within one sonde period of the cast's start or end may fall
        # either side of it in the profiler's queue).
        sequences = [s[1] for s in samples]
        self.assertEqual(sequences, list(range(sequences[0], sequences[0] + len(sequences))))
        self.assertEqual(result.samples, profile.total_samples)
        self.assertEqual(sum(b.count for b in profile.bins), profile.total_samples)
        self.assertLessEqual(abs(result.samples - len(samples)), 2)
        self.assertGreater(len(samples), 0.9 * 10.0 * duration)  # the sonde's 10 Hz, end to end
        # Bins from the stowed depth to the deepest point are all filled.
        filled = [b for b in profile.bins if b.count > 0]
        self.assertEqual(len(filled), len(profile.bins))
        self.assertGreater(profile.bins[-1].depth_bottom, 30.0)
        # One picture per trigger, stamped with it, lit by the LED (the floor 1-2 m below), with
        # its calibration.
        self.assertGreater(result.images_taken, 0)
        self.assertEqual(len(triggers), result.images_taken)
        self.assertEqual(len(images), result.images_taken)
        self.assertGreaterEqual(infos, result.images_taken)
        self.assertEqual([i.header.stamp.to_sec() for i in images], triggers)
        means = []
        for image in images:
            self.assertEqual(image.encoding, "mono8")
            pixels = bytearray(image.data)
            means.append(sum(pixels) / len(pixels))
        # An unlit frame averages ~0.5 counts (ambient light under 3 m of ice and 35 m of water
        # plus sensor noise); the LED lights the floor, less as the sonde rises the metre.
        self.assertGreater(min(means), 5.0)
        self.assertGreater(means[0], 2.0 * means[-1])
        # sonde_link and the cable marker follow the true sonde while it goes down.
        self.assertGreaterEqual(len(geometry), 3)
        for tf_drop, true_drop, cable_end in geometry:
            self.assertAlmostEqual(tf_drop, true_drop, delta=0.15)
            self.assertAlmostEqual(cable_end, tf_drop, delta=0.2)
        # Stowed at the end.
        self.assertTrue(self.wait_until(lambda: self.payout() < 0.05, 10.0))
        rospy.loginfo("e2e cast: %.1f s sim, final true height %.3f m (estimated %.3f m), "
                      "%d samples, %d images, %d/%d altimeter returns missing, %d bins, "
                      "longest spooler state gap %.3f s, image means %.1f..%.1f", duration, final_height,
                      result.final_height, result.samples, result.images_taken, missing,
                      len(altimeter), len(profile.bins), self.rec.spooler_gap, means[0],
                      means[-1])

    def test_c_preempt_mid_descent_retracts(self):
        feedback = []
        self.client.send_goal(ProfileGoal(target_height=1.0), feedback_cb=feedback.append)
        self.assertTrue(self.wait_until(
            lambda: feedback and feedback[-1].state == "DESCENDING" and self.payout() > 4.0,
            200.0), "the descent did not start")
        self.client.cancel_goal()
        self.assertTrue(self.client.wait_for_result(rospy.Duration(200.0)))
        self.assertEqual(self.client.get_state(), actionlib.GoalStatus.PREEMPTED)
        self.assertEqual(self.client.get_result().outcome, ProfileResult.OUTCOME_PREEMPTED)
        self.assertTrue(self.wait_until(lambda: self.payout() < 0.05, 10.0),
                        "payout %.3f m after the preempt" % self.payout())
        self.assertEqual(self.contacts().bottom_contacts, 0)

    def test_d_profiling_view_shows_what_the_cast_published(self):
        """rviz/profiling.rviz names the topics and frames the cast published."""
        import os
        import rospkg
        import yaml
        package = rospkg.RosPack().get_path("endurance_system_tests")
        path = os.path.join(package, "..", "..", "rviz", "profiling.rviz")
        with open(path) as f:
            displays = yaml.safe_load(f)["Visualization Manager"]["Displays"]
        topics = {}
        frames = []
        for d in displays:
            for key in ("Marker Topic", "Topic", "Image Topic"):
                if key in d:
                    topics[d["Class"]] = d[key]
            if d["Class"] == "rviz/TF":
                frames = [name for name, v in d["Frames"].items()
                          if isinstance(v, dict) and v.get("Value")]
        self.assertIn("profile/markers", [d.get("Marker Topic") for d in displays])
        self.assertEqual(topics["rviz/Range"], "sonde/altimeter")
        self.assertEqual(topics["rviz/Image"], "sonde/camera/image_raw")
        with self.rec.lock:
            self.assertIsNotNone(self.rec.markers)
            self.assertGreater(len(self.rec.altimeter), 0)
            self.assertGreater(len(self.rec.images), 0)
            self.assertEqual({m.ns for m in self.rec.markers.markers},
                             {"sonde_cable", "sonde_body"})
        for frame in ("sonde_link", "sonde_altimeter_link"):
            self.assertIn(frame, frames)
            self.tf_buffer.lookup_transform("spooler_link", frame, rospy.Time(0),
                                            rospy.Duration(2.0))
        # The bottom camera's images are in a frame of the tf tree, looking down.
        with self.rec.lock:
            camera_frame = self.rec.images[-1].header.frame_id
        t = self.tf_buffer.lookup_transform("sonde_link", camera_frame, rospy.Time(0),
                                            rospy.Duration(2.0))
        q = t.transform.rotation
        optical_z_up = 1.0 - 2.0 * (q.x * q.x + q.y * q.y)  # z of the optical axis in sonde_link
        self.assertAlmostEqual(optical_z_up, -1.0, places=6)


if __name__ == "__main__":
    import rostest
    rostest.rosrun("endurance_system_tests", "profiler_e2e", TestProfilerEndToEnd)
