#!/usr/bin/env python3
"""The executive refuses a bad mission file before anything moves (executive_bad_mission.test):
for each class of error its loader exits non-zero and a FATAL message names the file, the entry
and the field and what is allowed; a good file starts it IDLE, publishing mission/state with the
plan's points and answering mission/pause with the reason it refuses (nothing to pause)."""
import os
import subprocess
import unittest

import rospy
import rostest
from endurance_msgs.msg import MissionState
from rosgraph_msgs.msg import Log
from std_srvs.srv import Trigger

NODELET = "endurance_mission/ExecutiveNodelet"

# file -> texts the FATAL message must contain
CASES = {
    "unknown_key.yaml": ["unknown_key.yaml", "points[0].dpeth: unknown key"],
    "outside_lake.yaml": ["outside_lake.yaml", "points[1]", "not in the lake"],
    "too_shallow.yaml": ["too_shallow.yaml", "points[1]", "too shallow", "needs >="],
    "over_budget.yaml": ["over_budget.yaml", "battery", "reserve"],
    "malformed.yaml": ["malformed.yaml"],
    "transit_too_deep.yaml": ["transit_too_deep.yaml", "transit/depth", "12"],
}


class ExecutiveBadMission(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.config = rospy.get_param("~config_dir")
        cls.missions = rospy.get_param("~missions_dir")
        cls.log = []
        cls.states = []
        rospy.Subscriber("/rosout", Log, cls.log.append, queue_size=200)
        rospy.Subscriber("mission/state", MissionState, cls.states.append, queue_size=10)
        rospy.sleep(1.0)

    def start(self, name, mission_file):
        ns = "/" + name
        rospy.set_param(ns + "/mission_file", mission_file)
        rospy.set_param(ns + "/world_file", os.path.join(self.config, "lake/west_lake_bonney.yaml"))
        rospy.set_param(ns + "/envelope_file", os.path.join(self.config, "mission_envelope.yaml"))
        rospy.set_param(ns + "/vehicle_file", os.path.join(self.config, "vehicle.yaml"))
        return subprocess.Popen(["rosrun", "nodelet", "nodelet", "load", NODELET,
                                 "mission_manager", "__name:=" + name])

    def wait_for(self, condition, timeout):
        deadline = rospy.Time.now() + rospy.Duration(timeout)
        while rospy.Time.now() < deadline and not condition():
            rospy.sleep(0.2)
        return condition()

    def test_each_bad_file_is_refused_naming_the_field(self):
        for i, (file_name, texts) in enumerate(sorted(CASES.items())):
            name = "executive_bad_%d" % i
            loader = self.start(name, os.path.join(self.missions, file_name))
            try:
                self.assertTrue(self.wait_for(lambda: loader.poll() is not None, 60.0),
                                "the executive accepted %s" % file_name)
                self.assertNotEqual(loader.returncode, 0, file_name)
                fatal = lambda: [m.msg for m in self.log
                                 if m.level == Log.FATAL and name in m.msg]
                self.assertTrue(self.wait_for(lambda: fatal(), 10.0),
                                "no FATAL message for %s" % file_name)
                for text in texts:
                    self.assertIn(text, fatal()[0], "%s: %s" % (file_name, fatal()[0]))
            finally:
                if loader.poll() is None:
                    loader.terminate()
                loader.wait()

    def test_a_good_file_starts_idle(self):
        loader = self.start("executive", os.path.join(self.config, "missions/four_points.yaml"))
        try:
            self.assertTrue(self.wait_for(lambda: len(self.states) > 0, 60.0), "no mission/state")
            s = self.states[-1]
            self.assertEqual(s.state, "IDLE")
            self.assertEqual(s.plan_name, "four_points")
            self.assertEqual(s.points_total, 4)
            self.assertTrue(s.reason)
            rospy.wait_for_service("mission/pause", 10.0)
            r = rospy.ServiceProxy("mission/pause", Trigger)()
            self.assertFalse(r.success)
            self.assertIn("IDLE", r.message)
            self.assertIsNone(loader.poll(), "the loader of a valid executive exited")
        finally:
            loader.terminate()
            loader.wait()


if __name__ == "__main__":
    rospy.init_node("test_executive_bad_mission")
    rostest.rosrun("endurance_mission", "executive_bad_mission", ExecutiveBadMission)
