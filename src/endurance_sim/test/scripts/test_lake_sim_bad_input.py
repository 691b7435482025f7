#!/usr/bin/env python3
"""Bad input makes lake_sim exit non-zero at start with a message naming the file or parameter,
the field and the expected form."""
import os
import subprocess
import unittest

import roslib.packages
import rospy
import rostest


class BadInputTest(unittest.TestCase):
    def setUp(self):
        self.config = rospy.get_param('~config_dir')
        self.data = rospy.get_param('~data_dir')
        self.node = roslib.packages.find_node('endurance_sim', 'lake_sim')[0]

    def run_node(self, name, world, extra=()):
        args = [self.node, '__name:=' + name, '_world_file:=' + world,
                '_vehicle_file:=' + os.path.join(self.config, 'vehicle.yaml')] + list(extra)
        p = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=60)
        return p.returncode, p.stdout.decode('utf-8', 'replace')

    def good_world(self):
        return os.path.join(self.config, 'lake', 'west_lake_bonney.yaml')

    def test_missing_world_file(self):
        rc, out = self.run_node('bad_missing', '/nonexistent/lake.yaml')
        self.assertNotEqual(rc, 0)
        self.assertIn('/nonexistent/lake.yaml', out)
        self.assertIn('cannot open', out)

    def test_missing_field(self):
        rc, out = self.run_node('bad_field', os.path.join(self.data, 'world_missing_draft.yaml'))
        self.assertNotEqual(rc, 0)
        self.assertIn('world_missing_draft.yaml', out)
        self.assertIn("'ice.mean_draft'", out)
        self.assertIn('expected a number in [0.1, 20] m', out)

    def test_malformed_world(self):
        rc, out = self.run_node('bad_yaml', os.path.join(self.data, 'world_malformed.yaml'))
        self.assertNotEqual(rc, 0)
        self.assertIn('world_malformed.yaml', out)
        self.assertIn('not valid YAML', out)

    def test_parameter_out_of_range(self):
        rc, out = self.run_node('bad_param', self.good_world(), ['_real_time_factor:=-3.0'])
        self.assertNotEqual(rc, 0)
        self.assertIn('bad_param/real_time_factor', out)
        self.assertIn('[0, 100]', out)

    def test_initial_pose_in_the_ice(self):
        rc, out = self.run_node('bad_pose', self.good_world(),
                                ['_initial_pose/x:=20.0', '_initial_pose/z:=-1.0'])
        self.assertNotEqual(rc, 0)
        self.assertIn('initial_pose/z', out)
        self.assertIn('below the ice underside', out)


if __name__ == '__main__':
    rospy.init_node('test_lake_sim_bad_input')
    rostest.rosrun('endurance_sim', 'lake_sim_bad_input', BadInputTest)
