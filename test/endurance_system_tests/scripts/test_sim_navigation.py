#!/usr/bin/env python3
"""The vehicle flies a scripted out-and-back from the melt hole with every instrument in the loop:
simulator -> device emulators (real protocols over TCP/UDP) -> driver nodelets -> navigation
filter -> controller -> thrusters. On the way out the DVL loses bottom lock for 60 s (fault
dvl_min_range, seed Mission 15); on the way back the filter's process (nav_filter_node, hosting
nothing else) is killed with SIGKILL, a crash rather than a clean unload, and respawns from its checkpoint (seed
Mission 16). Checked against the simulator's ground truth:
  - every navigation driver publishes diagnostics with frames parsed and no stale data;
  - the filter's horizontal error stays bounded and finite throughout, the outage is reported in
    nav/status (no DVL lock, dead reckoning) and the error grows by less than ~max_outage_growth;
  - the restart moves the estimate by at most ~max_restart_jump relative to the true motion;
  - the crash takes nothing else with it: the processes of the drivers and of the vehicle
    controller are the same before and after, and the DVL, depth and thruster topics publish
    across it without a gap longer than ~max_other_gap (well under a respawn);
  - back at the hole the estimate is within ~max_return_error of the truth.
"""
import math
import os
import signal
import sys
import threading
import unittest
from xmlrpc.client import ServerProxy

import rosgraph
import rosnode
import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from endurance_msgs.msg import Dvl, NavStatus, ThrusterCommand
from sensor_msgs.msg import FluidPressure
from endurance_msgs.srv import SetFault
from nav_msgs.msg import Odometry
from std_msgs.msg import Bool

NAV_DRIVERS = ["ahrs", "dvl", "depth_fwd", "depth_aft", "usbl"]


def node_pid(node):
    """The process id of a ROS node, through its slave API's getPid."""
    uri = rosnode.get_api_uri(rosgraph.Master(rospy.get_name()), node, skip_cache=True)
    if not uri:
        raise RuntimeError("node %s is not registered" % node)
    code, msg, pid = ServerProxy(uri).getPid(rospy.get_name())
    if code != 1:
        raise RuntimeError("getPid of %s: %s" % (node, msg))
    return pid


def sigkill_node_process(node):
    """SIGKILLs the process of a ROS node on this host: a crash, not a clean unload."""
    pid = node_pid(node)
    os.kill(pid, signal.SIGKILL)
    return pid


class ArrivalGaps:
    """Header stamps of a topic, for the largest gap between consecutive messages in a window."""

    def __init__(self, topic, msg_type):
        self.lock = threading.Lock()
        self.stamps = []
        rospy.Subscriber(topic, msg_type, self.on_msg, queue_size=100)

    def on_msg(self, msg):
        with self.lock:
            self.stamps.append(msg.header.stamp.to_sec())

    def largest_gap(self, t0, t1):
        with self.lock:
            s = sorted(t for t in self.stamps if t0 <= t <= t1)
        if len(s) < 2:
            return float("inf")
        return max(b - a for a, b in zip(s, s[1:]))


class Recorder:
    """Keeps the latest truth and the paired horizontal errors of every nav/odom message."""

    def __init__(self):
        self.lock = threading.Lock()
        self.truth = []  # (t, x, y), bounded to the last few seconds
        self.errors = []  # (t, error_m)
        self.nav_last = None  # (t, x, y)
        self.truth_at_past = None
        self.gaps = []  # (nav before, truth before, nav after, truth after) around nav/odom gaps
        self.status = None
        self.status_history = []
        self.done = False
        self.diagnostics = {}
        rospy.Subscriber("sim/ground_truth", Odometry, self.on_truth, queue_size=200,
                         tcp_nodelay=True)
        rospy.Subscriber("nav/odom", Odometry, self.on_nav, queue_size=200, tcp_nodelay=True)
        rospy.Subscriber("nav/status", NavStatus, self.on_status, queue_size=20)
        rospy.Subscriber("scripted_path/done", Bool, self.on_done, queue_size=1)
        rospy.Subscriber("/diagnostics", DiagnosticArray, self.on_diagnostics, queue_size=50)

    def on_truth(self, msg):
        p = msg.pose.pose.position
        with self.lock:
            self.truth.append((msg.header.stamp.to_sec(), p.x, p.y))
            if len(self.truth) > 1000:
                del self.truth[:500]

    def truth_at(self, t):
        best = None
        for s in reversed(self.truth):
            if best is None or abs(s[0] - t) < abs(best[0] - t):
                best = s
            if s[0] < t - 0.05:
                break
        return best

    def on_nav(self, msg):
        t = msg.header.stamp.to_sec()
        p = msg.pose.pose.position
        with self.lock:
            truth = self.truth_at(t)
            if self.nav_last is not None and t - self.nav_last[0] > 0.5:
                self.gaps.append((self.nav_last, self.truth_at_past, (t, p.x, p.y), truth))
            self.nav_last = (t, p.x, p.y)
            self.truth_at_past = truth
            if truth is not None and abs(truth[0] - t) <= 0.05:
                if not (math.isfinite(p.x) and math.isfinite(p.y)):
                    self.errors.append((t, float("nan")))
                else:
                    self.errors.append((t, math.hypot(p.x - truth[1], p.y - truth[2])))

    def on_status(self, msg):
        with self.lock:
            self.status = msg
            self.status_history.append(msg)

    def on_done(self, msg):
        self.done = self.done or msg.data

    def on_diagnostics(self, msg):
        for s in msg.status:
            with self.lock:
                self.diagnostics[s.name] = s

    def error_now(self):
        with self.lock:
            return self.errors[-1][1] if self.errors else None

    def max_error(self, t0, t1):
        with self.lock:
            e = [x for (t, x) in self.errors if t0 <= t <= t1]
        return max(e) if e else None


class SimNavigationTest(unittest.TestCase):
    def wait_until(self, condition, timeout_sim, what):
        deadline = rospy.get_time() + timeout_sim
        while not rospy.is_shutdown() and rospy.get_time() < deadline:
            if condition():
                return
            rospy.sleep(0.5)
        self.fail("timed out after %.0f s sim time waiting for %s" % (timeout_sim, what))

    def test_mission_with_dvl_outage_and_filter_restart(self):
        rec = Recorder()
        outage_start = rospy.get_param("~outage_start", 60.0)
        outage = rospy.get_param("~outage_duration", 60.0)
        restart_at = rospy.get_param("~restart_at", 200.0)
        max_outage_growth = rospy.get_param("~max_outage_growth", 2.0)
        max_restart_jump = rospy.get_param("~max_restart_jump", 0.5)
        max_return_error = rospy.get_param("~max_return_error", 3.0)
        max_error = rospy.get_param("~max_error", 5.0)
        max_other_gap = rospy.get_param("~max_other_gap", 1.0)
        others = {"dvl/data": ArrivalGaps("dvl/data", Dvl),
                  "depth/fwd/pressure": ArrivalGaps("depth/fwd/pressure", FluidPressure),
                  "thrusters/command": ArrivalGaps("thrusters/command", ThrusterCommand)}

        self.wait_until(lambda: rec.error_now() is not None, 120.0, "nav/odom paired with truth")
        t_start = rospy.get_time()

        # Every navigation driver reports frames parsed in its diagnostics.
        def parsed(d):
            with rec.lock:
                statuses = [st for n, st in rec.diagnostics.items() if d in n and "nav" not in n]
            return [int(kv.value) for st in statuses for kv in st.values
                    if kv.key == "frames parsed"]

        def silent_drivers():
            return [d for d in NAV_DRIVERS if not parsed(d) or max(parsed(d)) == 0]

        self.wait_until(lambda: not silent_drivers(), 60.0,
                        "frames parsed by every navigation driver")

        # 60 s without bottom lock on the way out.
        set_fault = rospy.ServiceProxy("sim/set_fault", SetFault)
        rospy.wait_for_service("sim/set_fault", 30.0)
        self.wait_until(lambda: rospy.get_time() >= t_start + outage_start, outage_start + 10,
                        "the outage start")
        e_before = rec.max_error(t_start, rospy.get_time())
        t_out0 = rospy.get_time()
        self.assertTrue(set_fault("dvl_min_range", True).success)
        self.wait_until(lambda: rospy.get_time() >= t_out0 + outage, outage + 10, "the outage end")
        with rec.lock:
            during = [s for s in rec.status_history
                      if t_out0 + 5.0 <= s.header.stamp.to_sec() <= t_out0 + outage]
        self.assertTrue(set_fault("dvl_min_range", False).success)
        t_out1 = rospy.get_time()
        self.assertTrue(during, "no nav/status during the outage")
        self.assertTrue(all(not s.dvl_lock for s in during),
                        "nav/status reported DVL lock during the outage")
        self.assertTrue(all(s.time_since_dvl_lock > 4.0 for s in during[1:]),
                        "time_since_dvl_lock did not grow during the outage")
        e_outage = rec.max_error(t_out0, t_out1 + 10.0)
        self.assertIsNotNone(e_outage)
        self.assertTrue(math.isfinite(e_outage), "non-finite estimate during the DVL outage")
        rospy.loginfo("error before outage %.2f m, max during/after %.2f m", e_before, e_outage)
        self.assertLess(e_outage - e_before, max_outage_growth,
                        "error grew %.2f m over the 60 s outage" % (e_outage - e_before))
        self.wait_until(lambda: rec.status is not None and rec.status.dvl_lock, 30.0,
                        "DVL lock after the outage")

        # Crash the filter's process; roslaunch respawns its manager and its loader, and the
        # filter resumes from its checkpoint.
        self.wait_until(lambda: rospy.get_time() >= t_start + restart_at, restart_at,
                        "the restart time")
        with rec.lock:
            gaps_before = len(rec.gaps)
        t_kill = rospy.get_time()
        survivors = {n: node_pid(n) for n in ("/driver_manager", "/control_manager")}
        pid = sigkill_node_process("/nav_filter")
        rospy.loginfo("SIGKILL to nav_filter (pid %d)", pid)
        self.wait_until(lambda: len(rec.gaps) > gaps_before, 120.0,
                        "nav/odom from the respawned filter")
        t_back = rospy.get_time()
        for topic, gaps in others.items():
            gap = gaps.largest_gap(t_kill - 5.0, t_back)
            rospy.loginfo("%s: largest gap %.2f s across the filter's crash", topic, gap)
            self.assertLess(gap, max_other_gap,
                            "%s stopped for %.2f s when the filter crashed" % (topic, gap))
        for node, before in survivors.items():
            self.assertEqual(node_pid(node), before, "%s was restarted by the crash" % node)
        self.assertNotEqual(node_pid("/nav_filter"), pid, "nav_filter was not respawned")
        with rec.lock:
            before, truth_before, after, truth_after = rec.gaps[gaps_before]
        self.assertIsNotNone(truth_before)
        self.assertIsNotNone(truth_after)
        nav_motion = (after[1] - before[1], after[2] - before[2])
        true_motion = (truth_after[1] - truth_before[1], truth_after[2] - truth_before[2])
        jump = math.hypot(nav_motion[0] - true_motion[0], nav_motion[1] - true_motion[1])
        rospy.loginfo("restart: %.1f s without the filter, jump %.3f m", after[0] - before[0],
                      jump)
        self.assertLess(jump, max_restart_jump, "position jumped %.3f m over the restart" % jump)

        # Home.
        self.wait_until(lambda: rec.done, 1200.0, "scripted_path/done")
        rospy.sleep(5.0)
        e_final = rec.error_now()
        e_max = rec.max_error(t_start, rospy.get_time())
        with rec.lock:
            t_max = max((e for e in rec.errors if e[0] >= t_start), key=lambda e: e[1])[0]
        rospy.loginfo("return error %.2f m, max error %.2f m at %.0f s (mission start %.0f s)",
                      e_final, e_max, t_max, t_start)
        self.assertTrue(math.isfinite(e_max))
        self.assertLess(e_max, max_error)
        self.assertLess(e_final, max_return_error)
        with rec.lock:
            status = rec.status
        self.assertGreater(status.usbl_fixes_accepted, 0)
        self.assertGreater(status.distance_travelled, 100.0)


if __name__ == "__main__":
    rospy.init_node("test_sim_navigation")
    rostest.rosrun("endurance_system_tests", "sim_navigation", SimNavigationTest, sys.argv)
