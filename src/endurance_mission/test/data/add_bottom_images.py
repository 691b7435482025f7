#!/usr/bin/env python3
"""Adds the sonde camera's bottom pictures to the report test's excerpt (see PROVENANCE.md), for a
recording made before the field profile held them: the simulator's own bottom camera
(endurance_sim/bottom_camera, running on a ROS master of its own) renders each picture at the
vehicle's recorded true position and heading and the sonde's recorded depth, at the times the
profiler's IMAGING phase took them (one every 0.1 m of rise, as profiler.yaml's image_spacing;
FIRST_ONLY: only the first, lowest, of each cast).

usage: add_bottom_images.py MISSION.bag EXCERPT.bag   (ROS_MASTER_URI: a master with
       bottom_camera running, e.g. `rosrun endurance_sim bottom_camera _world_file:=...`)"""
import bisect
import sys
import threading

import rosbag
import rospy
from geometry_msgs.msg import PointStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import CameraInfo, Image
from std_msgs.msg import Bool, Header


FIRST_ONLY = True  # one picture per cast (the lowest) keeps the excerpt small


def triggers(bag):
    """(time, sonde depth) of each picture: IMAGING feedback, every 0.1 m of payout in."""
    out, next_payout, state, first = [], None, None, False
    for _, m, t in bag.read_messages(topics=["/profile/feedback"]):
        f = m.feedback
        if f.state != "IMAGING":
            next_payout, state = None, f.state
            continue
        if next_payout is None:
            next_payout = f.payout
            first = True
        if f.payout <= next_payout + 0.01 and (first or not FIRST_ONLY):
            first = False
            out.append((t, f.sonde_depth))
            next_payout -= 0.1
    return out


def main(mission, excerpt):
    rospy.init_node("add_bottom_images")
    with rosbag.Bag(mission) as bag:
        shots = triggers(bag)
        truth = [(t.to_sec(), m) for _, m, t in bag.read_messages(topics=["/sim/ground_truth"])]
    stamps = [t for t, _ in truth]
    got = []
    lock = threading.Lock()

    def on_image(msg):
        with lock:
            got.append(msg)
    infos = []
    rospy.Subscriber("sonde/camera/image_raw", Image, on_image, queue_size=100)
    rospy.Subscriber("sonde/camera/camera_info", CameraInfo, infos.append, queue_size=100)
    led = rospy.Publisher("sonde/led", Bool, queue_size=1, latch=True)
    port = rospy.Publisher("sim/sonde_truth", PointStamped, queue_size=1)
    vehicle = rospy.Publisher("sim/ground_truth", Odometry, queue_size=1)
    trigger = rospy.Publisher("sonde/image_trigger", Header, queue_size=1)
    rospy.sleep(2.0)
    led.publish(Bool(data=True))
    written = []
    for t, depth in shots:
        k = min(bisect.bisect_left(stamps, t.to_sec()), len(truth) - 1)
        odom = truth[k][1]
        p = PointStamped()
        p.header.stamp = t
        p.header.frame_id = "map"
        p.point.x, p.point.y, p.point.z = (odom.pose.pose.position.x, odom.pose.pose.position.y,
                                           -depth)
        vehicle.publish(odom)
        port.publish(p)
        rospy.sleep(0.2)
        n = len(got)
        trigger.publish(Header(stamp=t, frame_id="sonde_link"))
        deadline = rospy.get_time() + 5.0
        while len(got) == n and rospy.get_time() < deadline:
            rospy.sleep(0.05)
        if len(got) > n:
            written.append((t, got[-1]))
    with rosbag.Bag(excerpt, "a", compression="bz2") as out:
        for t, img in written:
            out.write("/sonde/camera/image_raw", img, t)
    print("%d of %d bottom pictures rendered into %s" % (len(written), len(shots), excerpt))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
