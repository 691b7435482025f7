#!/usr/bin/env python3
"""The simulated lake brought up from the install space (`catkin_make install`, then
`source install/setup.bash; roslaunch endurance_mission sim.launch`): run by
scripts/test_install_space.sh against that launch's master. Checks, each a JUnit test case:
  - the launch files, configs and rviz views are found in the install space, not the source tree;
  - the navigation filter, the drivers and the simulator run from installed executables;
  - the filter publishes finite nav/odom and every navigation driver reports frames parsed.
Writes the JUnit XML to argv[1]. Waits are bounded hang guards, not timing assertions."""
import math
import os
import sys
import threading
import time
import unittest
from xmlrpc.client import ServerProxy

import rosgraph
import rosnode
import rospkg
import rospy
from diagnostic_msgs.msg import DiagnosticArray
from nav_msgs.msg import Odometry

INSTALL = os.path.realpath(os.environ["ENDURANCE_INSTALL_SPACE"])
GUARD = 120.0  # [s] wall


def node_exe(node):
    uri = rosnode.get_api_uri(rosgraph.Master("/check_install_space"), node, skip_cache=True)
    if not uri:
        return None
    code, _, pid = ServerProxy(uri).getPid("/check_install_space")
    return os.path.realpath("/proc/%d/exe" % pid) if code == 1 else None


class InstallSpace(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("check_install_space", anonymous=False)
        cls.lock = threading.Lock()
        cls.odom = []
        cls.parsed = {}
        rospy.Subscriber("nav/odom", Odometry, cls.on_odom, queue_size=10)
        rospy.Subscriber("/diagnostics", DiagnosticArray, cls.on_diag, queue_size=50)

    @classmethod
    def on_odom(cls, m):
        p = m.pose.pose.position
        with cls.lock:
            cls.odom.append((p.x, p.y, p.z))

    @classmethod
    def on_diag(cls, m):
        with cls.lock:
            for s in m.status:
                for kv in s.values:
                    if kv.key == "frames parsed":
                        cls.parsed[s.name] = int(kv.value)

    def wait(self, cond, what):
        deadline = time.time() + GUARD
        while time.time() < deadline and not rospy.is_shutdown():
            if cond():
                return
            time.sleep(0.5)
        self.fail("no %s within %.0f s" % (what, GUARD))

    def test_resources_come_from_the_install_space(self):
        pkg = os.path.realpath(rospkg.RosPack().get_path("endurance_mission"))
        self.assertTrue(pkg.startswith(INSTALL), pkg)
        for rel in ("launch/sim.launch", "config/vehicle.yaml", "config/lake/west_lake_bonney.yaml",
                    "rviz/overview.rviz"):
            self.assertTrue(os.path.isfile(os.path.join(pkg, rel)), rel)
        world = rospy.get_param("/lake_sim/world_file")
        self.assertTrue(os.path.realpath(world).startswith(INSTALL), world)

    def test_nodes_run_installed_executables(self):
        self.wait(lambda: node_exe("/nav_filter") is not None, "nav_filter node")
        for node in ("/nav_filter", "/lake_sim", "/device_emulators"):
            exe = node_exe(node)
            self.assertIsNotNone(exe, node)
            self.assertTrue(exe.startswith(INSTALL), "%s runs %s" % (node, exe))
        # The drivers are nodelets: their manager loads the plugin libraries of the install space.
        uri = rosnode.get_api_uri(rosgraph.Master("/check_install_space"), "/driver_manager",
                                  skip_cache=True)
        _, _, pid = ServerProxy(uri).getPid("/check_install_space")
        self.wait(lambda: "libendurance_driver_nodelets" in open("/proc/%d/maps" % pid).read(),
                  "driver plugin library in driver_manager")
        libs = {l.split()[-1] for l in open("/proc/%d/maps" % pid) if "libendurance_driver" in l}
        self.assertTrue(libs and all(os.path.realpath(l).startswith(INSTALL) for l in libs), libs)

    def test_navigation_runs(self):
        self.wait(lambda: len(self.odom) >= 10, "nav/odom")
        with self.lock:
            self.assertTrue(all(math.isfinite(v) for p in self.odom for v in p))
        drivers = ("ahrs", "dvl", "depth_fwd", "depth_aft")
        self.wait(lambda: all(any(d in n and v > 0 for n, v in self.parsed.items()) for d in drivers),
                  "frames parsed by every navigation driver")


if __name__ == "__main__":
    from rosunit.xmlrunner import XMLTestRunner
    suite = unittest.TestLoader().loadTestsFromTestCase(InstallSpace)
    with open(sys.argv[1], "w") as f:
        result = XMLTestRunner(stream=f).run(suite)
    sys.exit(0 if result.wasSuccessful() else 1)
