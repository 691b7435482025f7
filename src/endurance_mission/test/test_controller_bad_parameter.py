#!/usr/bin/env python3
"""The vehicle controller nodelet fails visibly on an invalid parameter and warns about unknown
ones (controller_bad_parameter.test).

1. ~rate = 500 Hz (allowed 1-200 Hz): the loader process exits non-zero, a FATAL message on
   /rosout names ~rate and its range, and /diagnostics carries an ERROR status naming it.
2. A valid start with a misspelt key (~rate_hz): the loader keeps running, thruster commands are
   published, and a warning names ~rate_hz.
The nodelet is loaded from here, after the subscriptions exist, so no message can be missed."""
import subprocess
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from endurance_msgs.msg import ThrusterCommand
from rosgraph_msgs.msg import Log

NODELET = "endurance_mission/VehicleControllerNodelet"


class ControllerBadParameter(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.vehicle_file = rospy.get_param("~vehicle_file")
        cls.log = []
        cls.diagnostics = []
        cls.commands = 0
        rospy.Subscriber("/rosout", Log, cls.log.append, queue_size=100)
        rospy.Subscriber("/diagnostics", DiagnosticArray, cls.on_diagnostics, queue_size=10)
        rospy.Subscriber("thrusters/command", ThrusterCommand, cls.on_command, queue_size=10)
        rospy.sleep(1.0)

    @classmethod
    def on_diagnostics(cls, msg):
        cls.diagnostics.extend(msg.status)

    @classmethod
    def on_command(cls, _):
        cls.commands += 1

    def load(self, name):
        return subprocess.Popen(["rosrun", "nodelet", "nodelet", "load", NODELET,
                                 "mission_manager", "__name:=" + name])

    def wait_for(self, condition, timeout):
        deadline = rospy.Time.now() + rospy.Duration(timeout)
        while rospy.Time.now() < deadline and not condition():
            rospy.sleep(0.2)
        return condition()

    def test_out_of_range_rate_stops_the_loader(self):
        rospy.set_param("/controller_bad_rate/vehicle_file", self.vehicle_file)
        rospy.set_param("/controller_bad_rate/rate", 500.0)
        loader = self.load("controller_bad_rate")
        try:
            self.assertTrue(self.wait_for(lambda: loader.poll() is not None, 30.0),
                            "the loader of a nodelet with ~rate = 500 Hz is still running")
            self.assertNotEqual(loader.returncode, 0)
            fatal = lambda: [m for m in self.log if m.level == Log.FATAL and "~rate" in m.msg]
            self.assertTrue(self.wait_for(lambda: fatal(), 10.0), "no FATAL message naming ~rate")
            self.assertIn("controller_bad_rate", fatal()[0].msg)
            self.assertIn("outside [1, 200] Hz", fatal()[0].msg)
            error = lambda: [s for s in self.diagnostics if s.level == DiagnosticStatus.ERROR and
                             "controller_bad_rate" in s.name and "~rate" in s.message]
            self.assertTrue(self.wait_for(lambda: error(), 10.0),
                            "no ERROR diagnostic naming ~rate")
        finally:
            if loader.poll() is None:
                loader.terminate()
            loader.wait()

    def test_unknown_key_is_warned_about(self):
        rospy.set_param("/controller_typo/vehicle_file", self.vehicle_file)
        rospy.set_param("/controller_typo/rate_hz", 30.0)
        loader = self.load("controller_typo")
        try:
            warned = lambda: [m for m in self.log if m.level == Log.WARN and "~rate_hz" in m.msg]
            self.assertTrue(self.wait_for(lambda: warned(), 30.0),
                            "no warning naming the unknown key ~rate_hz")
            self.assertIn("controller_typo", warned()[0].msg)
            self.assertTrue(self.wait_for(lambda: self.commands > 5, 10.0),
                            "no thruster commands from the started controller")
            self.assertIsNone(loader.poll(), "the loader of a valid controller exited")
        finally:
            loader.terminate()
            loader.wait()


if __name__ == "__main__":
    rospy.init_node("test_controller_bad_parameter")
    rostest.rosrun("endurance_mission", "controller_bad_parameter", ControllerBadParameter)
