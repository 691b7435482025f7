#include "endurance_mission/envelope_params.h"

#include <string>

namespace endurance_mission {

using endurance_common::ParamError;
using endurance_common::Range;

Envelope readEnvelope(endurance_common::ParamReader& params) {
  Envelope e;
  e.min_transit_depth =
      params.number("min_transit_depth", e.min_transit_depth, Range::closed(0.0, 50.0), "m");
  e.max_transit_depth =
      params.number("max_transit_depth", e.max_transit_depth, Range::aboveTo(0.0, 100.0), "m");
  if (!(e.max_transit_depth > e.min_transit_depth)) {
    const std::string f = params.field("max_transit_depth");
    throw ParamError(f, f + " = " + endurance_common::formatNumber(e.max_transit_depth) +
                            " m must be greater than " + params.field("min_transit_depth") + " = " +
                            endurance_common::formatNumber(e.min_transit_depth) + " m");
  }
  e.max_transit_speed =
      params.number("max_transit_speed", e.max_transit_speed, Range::aboveTo(0.0, 2.0), "m/s");
  e.shore_keep_out =
      params.number("shore_keep_out", e.shore_keep_out, Range::closed(0.0, 1000.0), "m");
  e.glacier_keep_out =
      params.number("glacier_keep_out", e.glacier_keep_out, Range::closed(0.0, 1000.0), "m");
  e.cast_clearance =
      params.number("cast_clearance", e.cast_clearance, Range::closed(0.0, 20.0), "m");
  e.hole_zone_radius =
      params.number("hole_zone_radius", e.hole_zone_radius, Range::closed(0.0, 200.0), "m");
  return e;
}

}  // namespace endurance_mission
