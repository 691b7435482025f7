#!/usr/bin/env python3
"""Stand-in for the mission executive's operator services (std_srvs/Trigger) in its namespace:
mission/start accepts, mission/pause refuses with the executive's kind of reason, mission/resume
answers only after 30 s (a hung executive)."""
import time

import rospy
from std_srvs.srv import Trigger, TriggerResponse


def main():
    rospy.init_node('executive_services')
    rospy.Service('mission/start', Trigger,
                  lambda _: TriggerResponse(True, 'started: descending from the melt hole'))
    rospy.Service('mission/pause', Trigger,
                  lambda _: TriggerResponse(False, 'cannot pause in PROFILE (an action is running: '
                                                   'abort to home instead)'))

    def hang(_):
        time.sleep(30.0)
        return TriggerResponse(True, 'too late')

    rospy.Service('mission/resume', Trigger, hang)
    rospy.spin()


if __name__ == '__main__':
    main()
