// What the operator panel (endurance_mission/MissionPanel) shows of an endurance_msgs/MissionState,
// and which operator requests it offers in which state. ROS-free and Qt-free: the panel copies the
// message into PanelState and sets its widgets from the PanelView, so the text a test checks is
// the text on the screen.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace endurance_mission {
namespace panel {

/// The fields of endurance_msgs/MissionState the panel shows (units as in the message).
struct PanelState {
  std::string plan_name;
  std::string state;
  std::string previous_state;
  std::string reason;
  double time_in_state = 0.0;  // [s]
  double elapsed = 0.0;        // [s]
  unsigned point_index = 0;    // 0-based
  unsigned points_total = 0;
  unsigned casts_done = 0;
  unsigned points_skipped = 0;
  std::string ice_pick;
  std::string nav_mode;
  double horizontal_sigma = 0.0;    // [m]
  double distance_travelled = 0.0;  // [m]
  double battery_wh = 0.0;
  double energy_used_wh = 0.0;
  double energy_left_wh = 0.0;
  double energy_reserve_wh = 0.0;
  std::vector<std::string> notes;
};

/// The operator's requests, one std_srvs/Trigger service each under the panel's namespace.
enum class Request { START, PAUSE, RESUME, ABORT, SKIP_POINT, RESTART_SEARCH };
constexpr Request kRequests[] = {Request::START, Request::PAUSE,      Request::RESUME,
                                 Request::ABORT, Request::SKIP_POINT, Request::RESTART_SEARCH};
const char* serviceName(Request r);  // "mission/start", ...
const char* buttonLabel(Request r);  // "Start", ...

/// Whether the panel offers `r` in `state` (the executive's state name). It mirrors the states in
/// which the executive accepts the request; the executive stays the authority and answers why it
/// refused one. Abort to home is always offered, and with no (or a stale) state every request is:
/// the panel does not know better than the executive.
bool offered(Request r, const std::string& state, bool state_fresh);

struct PanelView {
  bool have_state = false;        // a MissionState has been received
  bool stale = false;             // none for longer than the stale limit (or never)
  std::string age;                // "state 0.4 s old" / "no state for 12 s" / "no state received"
  std::string state;              // "TRANSIT"
  std::string reason;             // why the executive entered it
  std::string timing;             // "in state 12 s (from DESCEND_FROM_HOLE), mission 0:03:25"
  std::string navigation;         // "AIDED, drift 1.2 m (1 sigma)"
  std::string energy;             // "612 of 800 Wh left (used 188, reserve 120)"
  double energy_fraction = 0.0;   // energy_left / battery, in [0, 1]
  double reserve_fraction = 0.0;  // energy_reserve / battery, in [0, 1]
  bool below_reserve = false;
  std::string progress;            // "point 3 of 8, 2 casts done, 1 skipped, 1234 m travelled"
  std::string ice_pick;            // "IDLE"
  std::vector<std::string> notes;  // the latest `max_notes`, newest last
};

/// `state` is the last message (empty before the first), `age_s` how long ago it arrived.
PanelView makeView(const std::optional<PanelState>& state, double age_s, double stale_after_s,
                   std::size_t max_notes = 5);

/// All of the view as lines of text ("state: TRANSIT", "reason: ...", ...), as the panel shows it.
std::string describe(const PanelView& v);

/// "0:03:25" for 205 s; negative or non-finite durations give "-".
std::string formatDuration(double s);

}  // namespace panel
}  // namespace endurance_mission
