#!/usr/bin/env python3
"""Parse-checks every top-level launch file (launch/*.launch) the way roslaunch_add_file_check does
(roslaunch.rlutil.check_roslaunch: XML, includes, arguments, packages and node types exist, test
dependencies allowed), one test case per file. roslaunch_add_file_check itself needs the files to
sit inside a package directory, and the repository's launch/ directory is not one."""
import glob
import os
import unittest

import roslaunch.rlutil
import rosunit

HERE = os.path.dirname(os.path.realpath(__file__))
LAUNCH_DIR = os.path.normpath(os.path.join(HERE, '..', '..', '..', 'launch'))


class LaunchFiles(unittest.TestCase):
    def test_launch_dir_has_files(self):
        self.assertTrue(glob.glob(os.path.join(LAUNCH_DIR, '*.launch')), LAUNCH_DIR)


def _make(path):
    def test(self):
        error = roslaunch.rlutil.check_roslaunch(path, use_test_depends=True)
        self.assertIsNone(error, '%s: %s' % (path, error))
    return test


for _path in sorted(glob.glob(os.path.join(LAUNCH_DIR, '*.launch'))):
    _name = 'test_' + os.path.basename(_path).replace('.', '_')
    setattr(LaunchFiles, _name, _make(_path))

if __name__ == '__main__':
    rosunit.unitrun('endurance_system_tests', 'launch_files', LaunchFiles)
