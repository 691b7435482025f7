#!/usr/bin/env python3
"""rviz/mission_overview.rviz under Xvfb (software GL) with its Mission panel
(endurance_mission/MissionPanel), three times: before any MissionState, while fake_mission_state.py
publishes a live one at 2 Hz, and after that node has stopped. The panel publishes the text it
shows on ~mission_panel/displayed; the test checks that text against the messages on mission/state
(state, reason, numbers, a mission time that keeps up with the published one, then "no state for
N s"), that rviz loaded the panel without a plugin error, and that the panel's pixels change with
what it shows (screenshots with ImageMagick's `import`)."""
import os
import re
import shutil
import signal
import subprocess
import tempfile
import threading
import time
import unittest

import numpy as np
import rospy
import rosunit
from endurance_msgs.msg import MissionState
from std_msgs.msg import String

from test_rviz_screenshot import HEIGHT, WIDTH, find_view, read_ppm

RVIZ_NAME = 'rviz_mission_panel'
ELAPSED = re.compile(r'mission (\d+):(\d\d):(\d\d)')


class Latest:
    """The latest message of a topic, and a way to wait for one that satisfies a condition."""

    def __init__(self, topic, cls):
        self.cond = threading.Condition()
        self.msgs = []
        self.sub = rospy.Subscriber(topic, cls, self._cb, queue_size=50)

    def _cb(self, msg):
        with self.cond:
            self.msgs.append((time.monotonic(), msg))
            self.cond.notify_all()

    def last(self):
        with self.cond:
            return self.msgs[-1][1] if self.msgs else None

    def wait_for(self, pred, timeout):
        end = time.monotonic() + timeout
        with self.cond:
            while True:
                if self.msgs and pred(self.msgs[-1][1]):
                    return self.msgs[-1][1]
                left = end - time.monotonic()
                if left <= 0:
                    return None
                self.cond.wait(left)

    def since(self, t0):
        with self.cond:
            return [m for t, m in self.msgs if t >= t0]


def elapsed_shown(text):
    m = ELAPSED.search(text)
    if not m:
        return None
    return int(m.group(1)) * 3600 + int(m.group(2)) * 60 + int(m.group(3))


def lines(text):
    return dict(l.split(': ', 1) for l in text.splitlines() if ': ' in l and
                not l.startswith('note: '))


class MissionPanelScreenshot(unittest.TestCase):
    def shot(self, env, name):
        path = os.path.join(self.shot_dir, name)
        subprocess.check_call(['import', '-window', 'root', path], env=env)
        with tempfile.TemporaryDirectory() as tmp:
            ppm = os.path.join(tmp, 'shot.ppm')
            subprocess.check_call(['convert', path, ppm])
            return read_ppm(ppm)

    def test_panel_shows_the_live_state(self):
        config = rospy.get_param('~rviz_config')
        self.shot_dir = rospy.get_param('~screenshot_dir')
        self.assertTrue(os.path.exists(config), config)
        for tool in ('Xvfb', 'import', 'convert'):
            self.assertIsNotNone(shutil.which(tool), '%s not installed' % tool)
        os.makedirs(self.shot_dir, exist_ok=True)
        displayed = Latest('/%s/mission_panel/displayed' % RVIZ_NAME, String)
        published = Latest('mission/state', MissionState)

        # Xvfb picks a free display itself and writes its number to the pipe once it serves it
        # (other tests and builds share the machine).
        rfd, wfd = os.pipe()
        xvfb = subprocess.Popen(['Xvfb', '-displayfd', str(wfd), '-screen', '0',
                                 '%dx%dx24' % (WIDTH, HEIGHT), '-nolisten', 'tcp'],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                pass_fds=(wfd,))
        os.close(wfd)
        with os.fdopen(rfd) as f:
            number = f.readline().strip()
        self.assertTrue(number.isdigit(), 'Xvfb did not start')
        env = dict(os.environ, DISPLAY=':' + number, LIBGL_ALWAYS_SOFTWARE='1')
        rviz = fake = None
        log = open(os.path.join(self.shot_dir, 'mission_overview_rviz.log'), 'w+')
        try:
            rviz = subprocess.Popen(['rosrun', 'rviz', 'rviz', '-d', config,
                                     '__name:=' + RVIZ_NAME], env=env,
                                    stdout=log, stderr=subprocess.STDOUT)

            # 1. No executive yet: the panel says so.
            text = displayed.wait_for(lambda m: True, 90.0)
            self.assertIsNotNone(text, 'the Mission panel published nothing: not loaded?')
            self.assertIn('age: no state received (stale)', text.data)
            time.sleep(4.0)  # let the view render
            self.assertIsNone(rviz.poll(), 'rviz exited early')
            no_state = self.shot(env, 'mission_overview_no_state.png')

            # 2. A live MissionState at 2 Hz.
            fake = subprocess.Popen(['rosrun', 'endurance_system_tests', 'fake_mission_state.py',
                                     '__name:=fake_mission_state'])
            text = displayed.wait_for(lambda m: 'state: TRANSIT' in m.data, 30.0)
            self.assertIsNotNone(text, 'no state shown; last: %r' % (displayed.last(),))
            t_live = time.monotonic()
            time.sleep(4.0)
            live = self.shot(env, 'mission_overview.png')
            shown = displayed.last().data
            last_pub = published.last()
            self.assertIsNotNone(last_pub)
            f = lines(shown)
            self.assertEqual(f['state'], 'TRANSIT')
            self.assertEqual(f['reason'], last_pub.reason)
            self.assertRegex(f['age'], r'^state \d+\.\d s old$')
            recent = published.since(t_live)
            self.assertIn(f['navigation'], ['AIDED, drift %.1f m (1 sigma)' % m.horizontal_sigma
                                            for m in recent])
            self.assertIn(f['energy'].split(' of ')[0],
                          ['%.0f' % m.energy_left_wh for m in recent])
            self.assertIn('of 800 Wh left', f['energy'])
            self.assertIn('reserve 120', f['energy'])
            self.assertTrue(f['progress'].startswith('point 3 of 8, 2 casts done, 1 skipped'),
                            f['progress'])
            self.assertIn('from PROFILE', f['timing'])
            self.assertEqual(f['ice pick'], 'IDLE')
            for n in last_pub.notes:
                self.assertIn('note: ' + n, shown)
            # live: the mission time shown keeps up with the one published, and moved meanwhile
            shown_elapsed = [elapsed_shown(m.data) for m in displayed.since(t_live)]
            shown_elapsed = [e for e in shown_elapsed if e is not None]
            self.assertGreaterEqual(len(shown_elapsed), 2)
            self.assertGreaterEqual(shown_elapsed[-1] - shown_elapsed[0], 2,
                                    'the mission time shown did not advance: %s' % shown_elapsed)
            self.assertLessEqual(abs(elapsed_shown(shown) - last_pub.elapsed), 2.0,
                                 '%s against %.1f published' % (shown, last_pub.elapsed))

            # 3. The publisher stops: the panel says how long it has had no state.
            fake.send_signal(signal.SIGINT)
            fake.wait(15)
            fake = None
            text = displayed.wait_for(lambda m: 'no state for' in m.data, 15.0)
            self.assertIsNotNone(text, 'stale state not said; last: %r' % (displayed.last(),))
            self.assertIn('(stale)', text.data)
            self.assertIn('state: TRANSIT', text.data)  # the last state known stays, greyed out
            time.sleep(1.0)
            stale = self.shot(env, 'mission_overview_stale.png')
            self.assertIsNone(rviz.poll(), 'rviz exited early')
        finally:
            for p in (fake, rviz):
                if p is not None:
                    p.terminate()
                    try:
                        p.wait(10)
                    except subprocess.TimeoutExpired:
                        p.kill()
            xvfb.terminate()
        log.seek(0)
        rviz_log = log.read()
        log.close()
        for bad in ('PluginlibFactory', 'Failed to load library', 'MissionPanel failed'):
            self.assertNotIn(bad, rviz_log, rviz_log[-3000:])

        # The panel's pixels (the window left of the 3D view) follow what it shows.
        view = find_view(live)
        self.assertIsNotNone(view, 'no 3D view found in the screenshot')
        x0 = view[0]
        self.assertGreater(x0, 150, 'no dock left of the 3D view: %s' % (view,))

        def changed(a, b):
            d = np.abs(a[:, :x0].astype(int) - b[:, :x0].astype(int)).max(axis=2)
            return int((d > 40).sum())

        live_vs_none, live_vs_stale = changed(live, no_state), changed(live, stale)
        rospy.loginfo('panel pixels changed: live vs no state %d, live vs stale %d', live_vs_none,
                      live_vs_stale)
        self.assertGreater(live_vs_none, 1500, 'the panel looks the same with and without state')
        self.assertGreater(live_vs_stale, 300, 'the panel does not grey out a stale state')


if __name__ == '__main__':
    rospy.init_node('test_mission_panel_screenshot')
    rosunit.unitrun('endurance_system_tests', 'mission_panel_screenshot', MissionPanelScreenshot)
