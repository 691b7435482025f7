#!/usr/bin/env python3
"""Writes the report test's mission excerpt from a run folder's mission.bag (see PROVENANCE.md).

usage: make_excerpt.py IN.bag OUT.bag

Keeps what the report reads, every message of the low-rate topics, and decimates the high-rate
ones (at most one message per `PERIOD` seconds of bag time; every diagnostic array holding a
status that is not OK is kept); drops the drivers' raw bytes, tf, rosout and the commands.
bz2-compressed."""
import sys

import rosbag

# topic -> minimum spacing [s] between kept messages (0: keep all)
PERIOD = {
    "/imu/data": 0.1, "/dvl/data": 0.0, "/depth/fwd/pressure": 0.5, "/depth/aft/pressure": 0.5,
    "/usbl/fix": 0.0, "/sim/ground_truth": 0.5, "/nav/odom": 0.5, "/mission/state": 0.0,
    "/sonde/sample": 0.0, "/profile/goal": 0.0, "/profile/result": 0.0, "/profile/binned": 0.0,
    "/dock/goal": 0.0, "/dock/result": 0.0, "/dock/feedback": 0.0, "/diagnostics": 10.0,
    "/watchdog/event": 0.0, "/sonde/camera/image_raw": 0.0, "/sonar/scan": 10.0,
    "/tf_static": 0.0,
}


def main(src_path, dst_path):
    last = {}
    kept = {}
    with rosbag.Bag(src_path) as src, rosbag.Bag(dst_path, "w", compression="bz2") as dst:
        topics = [t for t in src.get_type_and_topic_info().topics if t in PERIOD]
        images = 0
        for topic, msg, t in src.read_messages(topics=topics):
            s = t.to_sec()
            if topic == "/sonde/camera/image_raw":
                images += 1
                if images % 11 != 1:  # one picture per ~cast
                    continue
            elif topic == "/diagnostics" and any(x.level != 0 for x in msg.status):
                pass  # every diagnostic that is not OK
            elif PERIOD[topic] > 0 and s - last.get(topic, -1e18) < PERIOD[topic]:
                continue
            last[topic] = s
            kept[topic] = kept.get(topic, 0) + 1
            dst.write(topic, msg, t)
    for topic in sorted(kept):
        print("%-28s %d" % (topic, kept[topic]))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
