#!/usr/bin/env python3
"""The post-mission report on a simulated mission's excerpt (test/data/mission_excerpt.bag, see
PROVENANCE.md): every figure and table written and non-empty; the summary's numbers equal what
nav_replay and export_profiles give on the same bag; the USBL fit recovers the simulator's error
model within 20 %; a bag cut in the middle still gives a report that says it is truncated and how
to repair it; a bag without some topics gives a report that names what is missing."""
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.realpath(__file__))
BAG = os.path.join(HERE, "data", "mission_excerpt.bag")
MAP = os.path.join(HERE, "data", "map")
REPORT = os.path.realpath(os.path.join(HERE, "..", "scripts", "report"))
FIGURES = ["map.png", "nav_dr_vs_aided.png", "usbl_horizontal.png", "usbl_vertical.png",
           "profiles.png", "bottom_image.png", "docking.png", "bathymetry.png", "map_points.png"]
TABLES = ["report.html", "numbers.csv", "summary.csv", "usbl_errors.csv", "profiles.csv",
          "track.csv", "nav_replay/summary.json"]


def run(cmd, timeout=300):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                       timeout=timeout)
    return p.returncode, p.stdout + p.stderr


def tool(package, name):
    from catkin.find_in_workspaces import find_in_workspaces
    found = find_in_workspaces(["libexec"], project=package, path=name, first_match_only=True)
    assert found, "%s/%s not built" % (package, name)
    return found[0]


def summary_of(out):
    with open(os.path.join(out, "summary.csv")) as f:
        return {r["name"]: r["value"] for r in csv.DictReader(f)}


def numbers_of(out):
    with open(os.path.join(out, "numbers.csv")) as f:
        return {(r["section"], r["name"]): r["value"] for r in csv.DictReader(f)}


class Report(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="report_test_")
        cls.out = os.path.join(cls.tmp, "full")
        cls.rc, cls.log = run([sys.executable, REPORT, "--bag", BAG, "--out", cls.out,
                               "--map", MAP])
        print(cls.log)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_every_figure_and_table(self):
        self.assertEqual(self.rc, 0, self.log)
        for name in FIGURES:
            path = os.path.join(self.out, name)
            self.assertTrue(os.path.isfile(path), "%s not written:\n%s" % (name, self.log))
            with open(path, "rb") as f:
                head = f.read(8)
            self.assertEqual(head, b"\x89PNG\r\n\x1a\n", name)
            self.assertGreater(os.path.getsize(path), 10000, "%s is nearly empty" % name)
        for name in TABLES:
            path = os.path.join(self.out, name)
            self.assertTrue(os.path.isfile(path) and os.path.getsize(path) > 50, name)
        with open(os.path.join(self.out, "report.html")) as f:
            page = f.read()
        for name in FIGURES:
            self.assertIn("src='%s'" % name, page)
        self.assertNotIn("truncated", page)
        s = summary_of(self.out)
        for key in ("distance", "duration", "casts", "bins_filled", "faults_seen",
                    "return_error_aided", "return_error_dr"):
            self.assertIn(key, s)
        self.assertEqual(s["final_state"], "DONE")
        self.assertGreater(int(s["bins_filled"]), 0)

    def test_numbers_equal_nav_replay(self):
        self.assertEqual(self.rc, 0, self.log)
        with open(os.path.join(self.out, "nav_replay", "command.txt")) as f:
            options = f.read().split()
        own = os.path.join(self.tmp, "nav_replay_own")
        rc, log = run([tool("endurance_nav", "nav_replay"), "--bag", BAG, "--out", own] + options)
        self.assertEqual(rc, 0, log)
        with open(os.path.join(own, "summary.json")) as f:
            nav = json.load(f)
        s = summary_of(self.out)
        self.assertTrue(nav["have_ground_truth"])
        for mine, theirs in (("distance", "distance_travelled_m"),
                             ("return_error_dr", "return_error_dr_m"),
                             ("return_error_aided", "return_error_aided_m"),
                             ("fixes_accepted", "fixes_accepted"),
                             ("fixes_rejected", "fixes_rejected"),
                             ("final_distance_from_hole_dr", "final_distance_from_hole_dr_m")):
            self.assertAlmostEqual(float(s[mine]), float(nav[theirs]), places=6, msg=mine)

    def test_numbers_equal_export_profiles(self):
        self.assertEqual(self.rc, 0, self.log)
        own = os.path.join(self.tmp, "profiles_own")
        rc, log = run([sys.executable, os.path.join(HERE, "..", "..", "endurance_sonde",
                                                    "scripts", "export_profiles"),
                       "--bag", BAG, "--out", own])
        self.assertEqual(rc, 0, log)
        casts = sorted(f for f in os.listdir(own) if f.startswith("cast_") and f.endswith(".csv"))
        s = summary_of(self.out)
        n = numbers_of(self.out)
        self.assertEqual(int(s["casts"]), len(casts))
        self.assertGreaterEqual(len(casts), 4)
        total = 0
        for i, name in enumerate(casts, start=1):
            with open(os.path.join(own, name)) as f:
                rows = list(csv.DictReader(f))
            total += len(rows)
            self.assertEqual(int(n[("casts", "cast_%d_samples" % i)]), len(rows), name)
            self.assertAlmostEqual(float(n[("casts", "cast_%d_max_depth" % i)]),
                                   max(float(r["depth"]) for r in rows), places=2)
        self.assertEqual(int(s["sonde_samples"]), total)
        with open(os.path.join(self.out, "profiles.csv")) as f:
            self.assertEqual(len(list(csv.DictReader(f))), total)
        from netCDF4 import Dataset
        with Dataset(os.path.join(own, "mission.nc")) as nc:
            for i, (x, y) in enumerate(zip(nc["x"][:], nc["y"][:]), start=1):
                self.assertAlmostEqual(float(n[("casts", "cast_%d_x" % i)]), float(x), places=2)
                self.assertAlmostEqual(float(n[("casts", "cast_%d_y" % i)]), float(y), places=2)

    def test_usbl_fit_recovers_the_simulators_model(self):
        # config/sim_sensors.yaml: horizontal 1-sigma per axis 0.9 m + 0.019 x range.
        n = numbers_of(self.out)
        a, b = float(n[("usbl", "fit_sigma0")]), float(n[("usbl", "fit_sigma_per_m")])
        self.assertGreater(int(n[("usbl", "fixes_compared")]), 100)
        self.assertLess(abs(a - 0.9), 0.2 * 0.9, "sigma0 %.3f m" % a)
        self.assertLess(abs(b - 0.019), 0.2 * 0.019, "per m %.5f" % b)

    def test_bag_cut_in_the_middle(self):
        cut = os.path.join(self.tmp, "cut.bag")
        shutil.copyfile(BAG, cut)
        with open(cut, "r+b") as f:
            f.truncate(os.path.getsize(BAG) // 2)
        out = os.path.join(self.tmp, "cut")
        rc, log = run([sys.executable, REPORT, "--bag", cut, "--out", out, "--no-nav-replay"])
        self.assertNotIn("Traceback", log)
        self.assertEqual(rc, 0, log)
        with open(os.path.join(out, "report.html")) as f:
            page = f.read()
        self.assertIn("truncated", page)
        self.assertIn("rosbag reindex", page)
        self.assertTrue(os.path.getsize(os.path.join(out, "map.png")) > 10000)
        self.assertFalse(os.path.exists(os.path.join(out, ".reindexed.bag")))
        s = summary_of(out)
        self.assertLess(float(s["duration"]), float(summary_of(self.out)["duration"]))

    def thin(self, name, dropped):
        """The report on a copy of the excerpt without `dropped`: (its page, its dir)."""
        import rosbag
        thin = os.path.join(self.tmp, name + ".bag")
        with rosbag.Bag(BAG) as src, rosbag.Bag(thin, "w") as dst:
            keep = [t for t in src.get_type_and_topic_info().topics if t not in dropped]
            for topic, msg, t in src.read_messages(topics=keep, raw=True):
                dst.write(topic, msg, t, raw=True)
        out = os.path.join(self.tmp, name)
        rc, log = run([sys.executable, REPORT, "--bag", thin, "--out", out, "--no-nav-replay"])
        self.assertNotIn("Traceback", log)
        self.assertEqual(rc, 0, log)
        with open(os.path.join(out, "report.html")) as f:
            return f.read(), out

    def test_bag_without_some_topics(self):
        dropped = ("/usbl/fix", "/sonde/sample", "/sonde/camera/image_raw", "/dock/feedback")
        page, out = self.thin("thin", dropped)
        for topic in dropped:
            self.assertIn("no %s in the bag" % topic, page)
        for name in ("usbl_horizontal.png", "usbl_vertical.png", "profiles.png",
                     "bottom_image.png"):
            self.assertFalse(os.path.exists(os.path.join(out, name)), name)
        for name in ("map.png", "docking.png"):
            self.assertTrue(os.path.getsize(os.path.join(out, name)) > 10000, name)
        self.assertEqual(summary_of(out)["final_state"], "DONE")

    def test_bag_without_ground_truth(self):
        # The USBL errors are then taken against the navigation estimate, and the page says so.
        page, out = self.thin("no_truth", ("/sim/ground_truth",))
        self.assertIn("no /sim/ground_truth in the bag", page)
        self.assertIn("USBL errors against the navigation estimate (/nav/odom)", page)
        n = numbers_of(out)
        self.assertGreater(int(n[("usbl", "fixes_compared")]), 100)
        with open(os.path.join(out, "numbers.csv")) as f:
            self.assertIn("fixes against the navigation estimate", f.read())
        for name in ("usbl_horizontal.png", "usbl_vertical.png", "map.png", "docking.png"):
            self.assertTrue(os.path.getsize(os.path.join(out, name)) > 10000, name)

    def test_index_reader_equals_rosbag(self):
        # The report's own reader of the bag's index gives rosbag's messages, times and order.
        import importlib.machinery
        import importlib.util
        import rosbag
        loader = importlib.machinery.SourceFileLoader("report_module", REPORT)
        spec = importlib.util.spec_from_loader("report_module", loader)
        report = importlib.util.module_from_spec(spec)
        loader.exec_module(report)
        topics = {"/usbl/fix", "/mission/state", "/diagnostics", "/sonde/sample", "/nav/odom"}
        fast = report.IndexedBag(BAG)
        mine = [(topic, data, t.to_sec()) for topic, _, _, data, t in fast.read(topics, {})]
        with rosbag.Bag(BAG) as bag:
            theirs = [(topic, raw[1], t.to_sec()) for topic, raw, t in
                      bag.read_messages(topics=sorted(topics), raw=True)]
            info = {k: (v.msg_type, v.message_count)
                    for k, v in bag.get_type_and_topic_info().topics.items()}
            self.assertAlmostEqual(fast.get_start_time(), bag.get_start_time(), places=6)
            # rosbag's end time is its last chunk's (this bag had pictures appended, their chunk
            # ends before the mission did); the reader's is the latest chunk end of all.
            self.assertAlmostEqual(fast.get_end_time(),
                                   max(c.end_time.to_sec() for c in bag._chunks), places=6)
        self.assertEqual(fast.topic_info(), info)
        self.assertEqual(len(mine), len(theirs))
        # Per topic the same messages in the same order (between topics, messages of the same
        # time may come in another order).
        for topic in sorted(topics):
            a = [(bytes(m[1]), round(m[2], 6)) for m in mine if m[0] == topic]
            b = [(bytes(m[1]), round(m[2], 6)) for m in theirs if m[0] == topic]
            self.assertEqual(len(a), len(b), topic)
            self.assertGreater(len(a), 0, topic)
            differ = sum(1 for x, y in zip(a, b) if x != y)
            self.assertEqual(differ, 0, "%s: %d of %d messages differ" % (topic, differ, len(a)))
        times = [m[2] for m in mine]
        self.assertEqual(times, sorted(times), "not in time order")

    def test_unreadable_input(self):
        junk = os.path.join(self.tmp, "junk.bag")
        with open(junk, "wb") as f:
            f.write(b"not a bag at all\n" * 100)
        out = os.path.join(self.tmp, "junk")
        rc, log = run([sys.executable, REPORT, "--bag", junk, "--out", out])
        self.assertNotIn("Traceback", log)
        self.assertNotEqual(rc, 0)
        with open(os.path.join(out, "report.html")) as f:
            self.assertIn("cannot be read", f.read())
        rc, log = run([sys.executable, REPORT, "--bag", junk + ".absent", "--out", out])
        self.assertEqual(rc, 2)
        self.assertIn("not a readable file", log)


if __name__ == "__main__":
    import rosunit
    rosunit.unitrun("endurance_mission", "report", Report)
