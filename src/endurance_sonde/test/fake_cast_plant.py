#!/usr/bin/env python3
"""Minimal stand-in for the spooler, sonde, altimeter, navigation and DVL drivers and for the
mission's ice-pick state, for the profiler node test: integrates the winch command into a payout
(first-order lag), hangs the sonde straight below the vehicle, and publishes what the drivers and
the mission would.

The vehicle's ice-pick is commanded on `fake/vehicle` (std_msgs/String, latched by the test):
  resting  SETTLED on mission/ice_pick (the default)
  rising   RISING (not resting: floating up)
  contact  CONTACT (touching the ice, not yet still)
  silent   no mission/ice_pick at all (nav/odom goes on)
  late     SETTLED, but stamped `late_age` seconds in the past
mission/ice_pick is published with nav/odom, at 20 Hz."""
import math

import rospy
from endurance_msgs.msg import Dvl, IcePickState, SondeSample, SpoolerCommand, SpoolerState
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Range
from std_msgs.msg import Float64, String

# mode -> (state, reason)
ICE_PICK = {
    "resting": (IcePickState.SETTLED, "touching the ice and still for 5 s"),
    "late": (IcePickState.SETTLED, "touching the ice and still for 5 s"),
    "rising": (IcePickState.RISING, "vertical thrusters idle: floating up"),
    "contact": (IcePickState.CONTACT, "stopped rising at the ice's draft, not yet still"),
}
STATE_NAMES = {IcePickState.IDLE: "IDLE", IcePickState.RISING: "RISING",
               IcePickState.CONTACT: "CONTACT", IcePickState.SETTLED: "SETTLED",
               IcePickState.FAILED: "FAILED"}


class FakePlant:
    def __init__(self):
        self.bottom = rospy.get_param("~bottom_depth", 10.0)
        self.vehicle_depth = rospy.get_param("~vehicle_depth", 4.0)
        # Offsets below the vehicle's depth reference, as in config/profiler.yaml (the URDF's).
        self.spooler_offset = rospy.get_param("~spooler_offset", 0.8)
        self.dvl_offset = rospy.get_param("~dvl_offset", 0.86)
        self.altimeter_offset = rospy.get_param("~altimeter_offset", 0.3)
        self.late_age = rospy.get_param("~late_age", 3.0)  # [s]
        self.vehicle = "resting"
        self.state_since = rospy.Time.now()
        self.payout = 0.0
        self.rate = 0.0
        self.command_rate = 0.0
        self.seq = 0
        self.state_pub = rospy.Publisher("spooler/state", SpoolerState, queue_size=10)
        self.alt_pub = rospy.Publisher("sonde/altimeter", Range, queue_size=10)
        self.sample_pub = rospy.Publisher("sonde/sample", SondeSample, queue_size=10)
        self.odom_pub = rospy.Publisher("nav/odom", Odometry, queue_size=10)
        self.ice_pick_pub = rospy.Publisher("mission/ice_pick", IcePickState, queue_size=10)
        self.dvl_pub = rospy.Publisher("dvl/data", Dvl, queue_size=10)
        self.truth_pub = rospy.Publisher("fake/payout", Float64, queue_size=10)
        rospy.Subscriber("spooler/command", SpoolerCommand, self.on_command)
        rospy.Subscriber("fake/vehicle", String, self.on_vehicle)
        self.last = rospy.get_time()
        rospy.Timer(rospy.Duration(0.05), self.on_state)
        rospy.Timer(rospy.Duration(0.1), self.on_sensors)

    def on_command(self, msg):
        self.command_rate = msg.payout_rate if msg.command == SpoolerCommand.VELOCITY else 0.0

    def on_vehicle(self, msg):
        if msg.data not in ICE_PICK and msg.data != "silent":
            rospy.logerr("fake/vehicle: unknown mode '%s'", msg.data)
            return
        if ICE_PICK.get(msg.data, (None,))[0] != ICE_PICK.get(self.vehicle, (None,))[0]:
            self.state_since = rospy.Time.now()
        self.vehicle = msg.data

    def publish_ice_pick(self, now):
        if self.vehicle == "silent":
            return
        state, reason = ICE_PICK[self.vehicle]
        m = IcePickState()
        m.header.stamp = now - rospy.Duration(self.late_age) if self.vehicle == "late" else now
        m.header.frame_id = "base_link"
        m.state = state
        m.state_name = STATE_NAMES[state]
        m.reason = reason
        m.time_in_state = (now - self.state_since).to_sec()
        m.depth = self.vehicle_depth
        m.bump_seen = state in (IcePickState.CONTACT, IcePickState.SETTLED)
        self.ice_pick_pub.publish(m)

    def sonde_depth(self):
        return self.vehicle_depth + self.spooler_offset + self.payout

    def on_state(self, event):
        try:
            self.publish_state()
        except rospy.ROSException:  # shutting down
            pass

    def on_sensors(self, event):
        try:
            self.publish_sensors()
        except rospy.ROSException:  # shutting down
            pass

    def publish_state(self):
        now = rospy.get_time()
        dt = max(0.0, min(0.2, now - self.last))
        self.last = now
        self.rate += (self.command_rate - self.rate) * min(1.0, dt / 0.1)
        self.payout += self.rate * dt
        s = SpoolerState()
        s.header.stamp = rospy.Time.now()
        s.header.frame_id = "spooler_link"
        s.mode = SpoolerState.MODE_VELOCITY
        s.payout = self.payout
        s.payout_rate = self.rate
        s.motor_current = 30.0 * 0.07 / (0.1 * 20.0)  # holding a 30 N sonde
        s.stowed = self.payout < 0.02
        self.state_pub.publish(s)
        self.truth_pub.publish(Float64(self.payout))
        o = Odometry()
        o.header.stamp = rospy.Time.now()
        o.header.frame_id = "map"
        o.child_frame_id = "base_link"
        o.pose.pose.position.x = 12.0
        o.pose.pose.position.y = -3.0
        o.pose.pose.position.z = -self.vehicle_depth
        o.pose.pose.orientation.w = 1.0
        self.odom_pub.publish(o)
        self.publish_ice_pick(o.header.stamp)

    def publish_sensors(self):
        now = rospy.Time.now()
        r = Range()
        r.header.stamp = now
        r.header.frame_id = "sonde_altimeter_link"
        r.radiation_type = Range.ULTRASOUND
        r.field_of_view = math.radians(6.0)
        r.min_range = 0.1
        r.max_range = 50.0
        r.range = self.bottom - self.sonde_depth() - self.altimeter_offset
        self.alt_pub.publish(r)
        s = SondeSample()
        s.header.stamp = now
        s.header.frame_id = "sonde_link"
        s.arrival_time = now
        s.sequence = self.seq
        self.seq += 1
        s.depth = self.sonde_depth()
        s.temperature = 0.5 + 0.1 * s.depth
        s.conductivity = 0.05
        s.pressure = 9810.0 * s.depth
        s.ph = 8.0
        s.orp = 0.2
        s.chlorophyll = 1.0
        s.turbidity = 0.3
        s.cdom = 2.0
        s.ambient_light = 10.0
        s.salinity = float("nan")
        self.sample_pub.publish(s)
        d = Dvl()
        d.header.stamp = now
        d.header.frame_id = "dvl_link"
        d.bottom_lock = True
        # The DVL sees a slightly deeper spot.
        d.altitude = self.bottom - self.vehicle_depth - self.dvl_offset + 0.2
        self.dvl_pub.publish(d)


if __name__ == "__main__":
    rospy.init_node("fake_cast_plant")
    FakePlant()
    rospy.spin()
