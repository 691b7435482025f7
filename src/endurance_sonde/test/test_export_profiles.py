#!/usr/bin/env python3
"""Writes a bag with two casts of sonde samples (plus goals and odometry), runs export_profiles on
it and reads the CSV and NetCDF files back: counts equal the bag's, values match field by field,
the CF attributes are there."""
import csv
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import rosbag
import rospy
from endurance_msgs.msg import ProfileActionGoal, SondeSample
from nav_msgs.msg import Odometry
from netCDF4 import Dataset

FIELDS = ["conductivity", "temperature", "pressure", "ph", "orp", "chlorophyll", "turbidity",
          "cdom", "ambient_light", "salinity"]
EXPORTER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts",
                        "export_profiles")


def make_sample(seq, t, depth):
    s = SondeSample()
    s.header.stamp = rospy.Time.from_sec(t)
    s.header.frame_id = "sonde_link"
    s.arrival_time = rospy.Time.from_sec(t + 0.01)
    s.sequence = seq
    s.depth = depth
    s.conductivity = 0.05 + 0.01 * depth
    s.temperature = 0.5 + 0.1 * depth
    s.pressure = 9810.0 * depth
    s.ph = 8.0 - 0.01 * depth
    s.orp = 0.2
    s.chlorophyll = 1.0 + math.sin(depth)
    s.turbidity = 0.3
    s.cdom = 2.0
    s.ambient_light = 20.0 * math.exp(-0.15 * depth)
    s.salinity = float("nan") if seq % 7 == 0 else 0.1 * depth  # NaN must survive
    return s


class TestExportProfiles(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="export_profiles_")
        self.bag_path = os.path.join(self.dir, "mission.bag")
        self.expected = []
        with rosbag.Bag(self.bag_path, "w") as bag:
            seq = 0
            for cast, (t0, x, y) in enumerate([(1000.0, 10.0, -5.0), (2000.0, 250.0, 40.0)]):
                odom = Odometry()
                odom.header.stamp = rospy.Time.from_sec(t0 - 5.0)
                odom.pose.pose.position.x = x
                odom.pose.pose.position.y = y
                odom.pose.pose.position.z = -4.0
                bag.write("nav/odom", odom, odom.header.stamp)
                goal = ProfileActionGoal()
                goal.header.stamp = rospy.Time.from_sec(t0)
                bag.write("profile/goal", goal, goal.header.stamp)
                n = 150 + 40 * cast
                for k in range(n):
                    t = t0 + 1.0 + 0.1 * k
                    depth = 4.3 + 0.025 * (k if k < n // 2 else n - k)
                    s = make_sample(seq, t, depth)
                    seq += 1
                    bag.write("sonde/sample", s, rospy.Time.from_sec(t + 0.01))
                    self.expected.append((cast + 1, s))
        self.out = os.path.join(self.dir, "out")

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def run_exporter(self):
        result = subprocess.run([sys.executable, EXPORTER, "--bag", self.bag_path, "--out",
                                 self.out], capture_output=True, text=True)
        self.assertEqual(result.returncode, 0, result.stderr)

    def test_counts_and_values_match(self):
        self.run_exporter()
        total = 0
        for cast in (1, 2):
            with open(os.path.join(self.out, "cast_%03d.csv" % cast)) as f:
                rows = list(csv.DictReader(f))
            expected = [s for c, s in self.expected if c == cast]
            self.assertEqual(len(rows), len(expected))
            total += len(rows)
            with Dataset(os.path.join(self.out, "cast_%03d.nc" % cast)) as nc:
                self.assertEqual(nc.Conventions, "CF-1.8")
                self.assertEqual(nc.featureType, "profile")
                self.assertEqual(nc.variables["profile"].cf_role, "profile_id")
                self.assertEqual(nc.variables["depth"].positive, "down")
                self.assertEqual(nc.variables["depth"].units, "m")
                self.assertEqual(nc.variables["temperature"].units, "degree_Celsius")
                self.assertEqual(nc.variables["temperature"].instrument, "instrument_sonde")
                self.assertEqual(len(nc.dimensions["obs"]), len(rows))
                self.assertAlmostEqual(float(nc.variables["x"][...]), 10.0 if cast == 1 else 250.0)
                times = nc.variables["time"][:]
                depths = nc.variables["depth"][:]
                for i, (r, s) in enumerate(zip(rows, expected)):
                    # CSV == bag
                    self.assertEqual(float(r["depth"]), s.depth)
                    self.assertEqual(float(r["time"]), s.header.stamp.to_sec())
                    # NetCDF == CSV
                    self.assertEqual(float(times[i]), float(r["time"]))
                    self.assertEqual(float(depths[i]), float(r["depth"]))
                    for name in FIELDS:
                        value = float(nc.variables[name][i])
                        csv_value = float(r[name])
                        if math.isnan(csv_value):
                            self.assertTrue(math.isnan(value), name)
                        else:
                            self.assertEqual(value, csv_value, name)
        self.assertEqual(total, len(self.expected))
        with Dataset(os.path.join(self.out, "mission.nc")) as nc:
            self.assertEqual(nc.featureType, "profile")
            self.assertEqual(len(nc.dimensions["obs"]), len(self.expected))
            self.assertEqual(list(nc.variables["row_size"][:]), [150, 190])
            self.assertEqual(nc.variables["row_size"].sample_dimension, "obs")
        with open(os.path.join(self.out, "mission.csv")) as f:
            self.assertEqual(len(list(csv.DictReader(f))), len(self.expected))

    def test_ncdump_reads_it(self):
        self.run_exporter()
        if shutil.which("ncdump") is None:
            self.skipTest("ncdump not installed")
        out = subprocess.run(["ncdump", "-h", os.path.join(self.out, "cast_001.nc")],
                             capture_output=True, text=True)
        self.assertEqual(out.returncode, 0)
        self.assertIn(':featureType = "profile"', out.stdout)

    def test_missing_bag_is_a_clear_error(self):
        result = subprocess.run([sys.executable, EXPORTER, "--bag", os.path.join(self.dir, "no.bag"),
                                 "--out", self.out], capture_output=True, text=True)
        self.assertNotEqual(result.returncode, 0)
        self.assertIn("--bag", result.stderr)
        self.assertNotIn("Traceback", result.stderr)


if __name__ == "__main__":
    import rosunit
    rosunit.unitrun("endurance_sonde", "test_export_profiles", TestExportProfiles)
