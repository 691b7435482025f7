// The safety envelope (struct Envelope of mission_plan.h) read from parameters: the stack's
// config/mission_envelope.yaml, or the same keys on the parameter server. ROS-free.
#pragma once

#include "endurance_common/params.h"
#include "endurance_mission/mission_plan.h"

namespace endurance_mission {

/// Reads the envelope's keys at the root of `params` (each optional, defaulting to Envelope's
/// value, each range-checked): min_transit_depth [0, 50] m, max_transit_depth (0, 100] m and
/// greater than min_transit_depth, max_transit_speed (0, 2] m/s, shore_keep_out [0, 1000] m,
/// glacier_keep_out [0, 1000] m, cast_clearance [0, 20] m, hole_zone_radius [0, 200] m.
/// Throws endurance_common::ParamError naming the field and the range. Keys it does not know are
/// left unread: the caller warns about them (ParamReader::unreadMessage).
Envelope readEnvelope(endurance_common::ParamReader& params);

}  // namespace endurance_mission
