#!/usr/bin/env python3
"""Publishes a live endurance_msgs/MissionState on mission/state at ~rate Hz (2 by default) without
the executive or the simulator: a vehicle in TRANSIT to point 3 of 8 whose mission time, distance
and energy use grow as it runs. For the operator panel's tests and for trying the panel alone
(`rosrun endurance_system_tests fake_mission_state.py` beside `rviz -d rviz/mission_overview.rviz`)."""
import rospy
from endurance_msgs.msg import MissionState

BATTERY_WH = 800.0
RESERVE_WH = 120.0


def state_at(t):
    """The message `t` s after the node started."""
    m = MissionState()
    m.plan_name = 'west_lobe'
    m.state = 'TRANSIT'
    m.previous_state = 'PROFILE'
    m.reason = 'cast 2 done: to point 3'
    m.time_in_state = 30.0 + t
    m.elapsed = 1800.0 + t
    m.point_index = 2
    m.points_total = 8
    m.casts_done = 2
    m.points_skipped = 1
    m.target.x, m.target.y, m.target.z = -220.0, 40.0, -6.0
    m.ice_pick = 'IDLE'
    m.nav_mode = 'AIDED'
    m.horizontal_sigma = 1.5 + 0.01 * t
    m.distance_travelled = 900.0 + 0.5 * t
    m.battery_wh = BATTERY_WH
    m.energy_used_wh = 250.0 + 0.1 * t
    m.energy_left_wh = BATTERY_WH - m.energy_used_wh
    m.energy_reserve_wh = RESERVE_WH
    m.notes = ['point 1 skipped: no rest against the ice within 180 s',
               'USBL B02 fixes rejected for 40 s (multipath near the glacier face)']
    return m


def main():
    rospy.init_node('fake_mission_state')
    rate = rospy.get_param('~rate', 2.0)
    pub = rospy.Publisher('mission/state', MissionState, queue_size=10)
    t0 = rospy.get_time()
    r = rospy.Rate(rate)
    while not rospy.is_shutdown():
        m = state_at(rospy.get_time() - t0)
        m.header.stamp = rospy.Time.now()
        pub.publish(m)
        try:
            r.sleep()
        except rospy.ROSInterruptException:
            break


if __name__ == '__main__':
    main()
