#!/usr/bin/env python3
"""A profiler started with an invalid parameter must not start its action server, must say, as a
fatal log message, which parameter is wrong and its allowed range, and its loader process must
exit non-zero (so that roslaunch's respawn / required act). The nodelet is loaded from here,
after the log subscription exists, so its one fatal message cannot be missed."""
import subprocess
import unittest

import rospy
from rosgraph_msgs.msg import Log


class TestBadParameter(unittest.TestCase):
    def test_fatal_message_names_the_parameter(self):
        rospy.init_node("test_bad_parameter")
        messages = []
        rospy.Subscriber("/rosout", Log, lambda m: messages.append(m))
        rospy.set_param("/profiler/max_velocity", -1.0)
        rospy.sleep(1.0)
        loader = subprocess.Popen(["rosrun", "nodelet", "nodelet", "load",
                                   "endurance_sonde/ProfilerNodelet", "sonde_manager",
                                   "__name:=profiler"])
        try:
            deadline = rospy.Time.now() + rospy.Duration(30.0)
            fatal = []
            while rospy.Time.now() < deadline and not fatal:
                fatal = [m for m in messages if m.level == Log.FATAL and "max_velocity" in m.msg]
                rospy.sleep(0.2)
            self.assertTrue(fatal, "no fatal message naming max_velocity")
            self.assertIn("outside", fatal[0].msg)
            topics = [t for t, _ in rospy.get_published_topics()]
            self.assertNotIn("/profile/status", topics)
            # The loader exits on its own, non-zero (bounded wait: a hang guard, not a timing).
            deadline = rospy.Time.now() + rospy.Duration(30.0)
            while loader.poll() is None and rospy.Time.now() < deadline:
                rospy.sleep(0.2)
            self.assertIsNotNone(loader.poll(), "the loader is still running")
            self.assertNotEqual(loader.returncode, 0)
        finally:
            if loader.poll() is None:
                loader.terminate()
                loader.wait()


if __name__ == "__main__":
    import rostest
    rostest.rosrun("endurance_sonde", "test_bad_parameter", TestBadParameter)
