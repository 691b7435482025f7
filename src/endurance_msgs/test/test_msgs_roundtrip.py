#!/usr/bin/env python3
"""Round-trips every endurance_msgs message through its wire format and checks the contract that
other packages rely on: fixed-size beam arrays, constants, and field values surviving serialisation."""
import io
import math
import unittest

import rosunit
from endurance_msgs import msg as m


def roundtrip(message):
    buf = io.BytesIO()
    message.serialize(buf)
    out = type(message)()
    out.deserialize(buf.getvalue())
    return out


class MsgsRoundtrip(unittest.TestCase):
    def test_dvl_fields(self):
        d = m.Dvl()
        d.bottom_lock = True
        d.velocity.x = 0.25
        d.range = [10.0, 10.5, float('nan'), 9.5]
        d.beam_valid = [True, True, False, True]
        d.num_good_beams = 3
        d.three_beam_solution = True
        d.velocity_mode = m.Dvl.VELOCITY_MODE_BOTTOM
        out = roundtrip(d)
        self.assertAlmostEqual(out.velocity.x, 0.25)
        self.assertEqual(list(out.beam_valid), [True, True, False, True])
        self.assertTrue(math.isnan(out.range[2]))
        self.assertEqual(out.num_good_beams, 3)
        self.assertEqual(len(out.beam_unit_vec), 4)
        self.assertEqual(out.velocity_mode, 1)

    def test_usbl_fix(self):
        f = m.UsblFix(transponder_id='B42', range=134.5, status=m.UsblFix.STATUS_OK)
        f.position.x = 134.5
        out = roundtrip(f)
        self.assertEqual(out.transponder_id, 'B42')
        self.assertAlmostEqual(out.range, 134.5)

    def test_raw_data_bytes(self):
        r = m.RawData(device='dvl', protocol='pd0', direction=m.RawData.DIRECTION_IN,
                      data=bytes([0x7f, 0x7f, 0x00, 0xff]))
        out = roundtrip(r)
        self.assertEqual(bytes(out.data), bytes([0x7f, 0x7f, 0x00, 0xff]))

    def test_every_message_serialises(self):
        names = ['BinnedProfile', 'ContactState', 'Dvl', 'IcePickState', 'LightTarget',
                 'MissionState', 'NavStatus', 'ProfileBin', 'RawData', 'SondeSample', 'SpoolerCommand', 'SpoolerState',
                 'ThrusterCommand', 'UsblFix', 'VelocitySetpoint', 'ProfileAction', 'DockAction']
        for name in names:
            cls = getattr(m, name)
            out = roundtrip(cls())
            self.assertIsInstance(out, cls, name)

    def test_profile_defaults_documented(self):
        goal = m.ProfileGoal(target_height=1.0, bin_size=0.1, bottom_images=True)
        out = roundtrip(goal)
        self.assertAlmostEqual(out.target_height, 1.0)
        self.assertTrue(out.bottom_images)


if __name__ == '__main__':
    rosunit.unitrun('endurance_msgs', 'msgs_roundtrip', MsgsRoundtrip)
