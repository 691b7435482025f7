// One std_srvs/Trigger call as the operator panel makes it (blocking: the panel runs it through
// AsyncRequests, never on the GUI thread).
#pragma once

#include <string>

#include "endurance_mission/rviz/async_requests.h"

namespace endurance_mission {
namespace panel {

/// Calls `service` (resolved in `ns`; "" is the node's namespace), waiting up to `wait_s` for it
/// to be advertised.
Outcome callTrigger(const std::string& ns, const std::string& service, double wait_s);

}  // namespace panel
}  // namespace endurance_mission
