#include "endurance_mission/rviz/panel_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace endurance_mission {
namespace panel {

namespace {

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, v);
  return buf;
}

double fraction(double part, double whole) {
  if (!(whole > 0.0) || !std::isfinite(part)) return 0.0;
  return std::clamp(part / whole, 0.0, 1.0);
}

bool oneOf(const std::string& s, std::initializer_list<const char*> names) {
  return std::any_of(names.begin(), names.end(), [&](const char* n) { return s == n; });
}

}  // namespace

const char* serviceName(Request r) {
  switch (r) {
    case Request::START:
      return "mission/start";
    case Request::PAUSE:
      return "mission/pause";
    case Request::RESUME:
      return "mission/resume";
    case Request::ABORT:
      return "mission/abort";
    case Request::SKIP_POINT:
      return "mission/skip_point";
    case Request::RESTART_SEARCH:
      return "mission/restart_search";
  }
  return "";
}

const char* buttonLabel(Request r) {
  switch (r) {
    case Request::START:
      return "Start";
    case Request::PAUSE:
      return "Pause";
    case Request::RESUME:
      return "Resume";
    case Request::ABORT:
      return "Abort to home";
    case Request::SKIP_POINT:
      return "Skip point";
    case Request::RESTART_SEARCH:
      return "Restart search";
  }
  return "";
}

bool offered(Request r, const std::string& state, bool state_fresh) {
  if (r == Request::ABORT || !state_fresh) return true;
  switch (r) {
    case Request::START:
      return state == "IDLE";
    case Request::PAUSE:
      return oneOf(state, {"TRANSIT", "RETURN", "ICE_PICK"});
    case Request::RESUME:
      return state == "PAUSED";
    case Request::SKIP_POINT:
      return oneOf(state, {"TRANSIT", "ICE_PICK", "PROFILE"});
    // a failed docking ascent leaves the executive in HOLD
    case Request::RESTART_SEARCH:
      return state == "HOLD";
    case Request::ABORT:
      return true;
  }
  return true;
}

std::string formatDuration(double s) {
  if (!std::isfinite(s) || s < 0.0) return "-";
  const long total = static_cast<long>(std::floor(s));
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%ld:%02ld:%02ld", total / 3600, (total / 60) % 60, total % 60);
  return buf;
}

PanelView makeView(const std::optional<PanelState>& state, double age_s, double stale_after_s,
                   std::size_t max_notes) {
  PanelView v;
  v.have_state = state.has_value();
  v.stale = !v.have_state || !(age_s <= stale_after_s);
  if (!v.have_state) {
    v.age = "no state received";
    v.state = "-";
    return v;
  }
  const PanelState& s = *state;
  v.age = v.stale ? fmt("no state for %.0f s", age_s) : fmt("state %.1f s old", age_s);
  v.state = s.state.empty() ? "-" : s.state;
  v.reason = s.reason;
  v.timing = "in state " + fmt("%.0f s", s.time_in_state);
  if (!s.previous_state.empty()) v.timing += " (from " + s.previous_state + ")";
  v.timing += ", mission " + formatDuration(s.elapsed);
  if (!s.plan_name.empty()) v.timing += ", plan " + s.plan_name;
  v.navigation = (s.nav_mode.empty() ? std::string("NONE") : s.nav_mode) + ", drift " +
                 fmt("%.1f m (1 sigma)", s.horizontal_sigma);
  v.energy_fraction = fraction(s.energy_left_wh, s.battery_wh);
  v.reserve_fraction = fraction(s.energy_reserve_wh, s.battery_wh);
  v.below_reserve = s.energy_left_wh < s.energy_reserve_wh;
  v.energy = fmt("%.0f", s.energy_left_wh) + " of " + fmt("%.0f Wh left", s.battery_wh) +
             " (used " + fmt("%.0f", s.energy_used_wh) + ", reserve " +
             fmt("%.0f)", s.energy_reserve_wh);
  if (v.below_reserve) v.energy += " BELOW RESERVE";
  std::ostringstream p;
  if (s.points_total > 0) {
    p << "point " << std::min(s.point_index + 1, s.points_total) << " of " << s.points_total;
  } else {
    p << "no points";
  }
  p << ", " << s.casts_done << (s.casts_done == 1 ? " cast" : " casts") << " done, "
    << s.points_skipped << " skipped, " << fmt("%.0f m", s.distance_travelled) << " travelled";
  v.progress = p.str();
  v.ice_pick = s.ice_pick.empty() ? "IDLE" : s.ice_pick;
  const std::size_t first = s.notes.size() > max_notes ? s.notes.size() - max_notes : 0;
  v.notes.assign(s.notes.begin() + static_cast<std::ptrdiff_t>(first), s.notes.end());
  return v;
}

std::string describe(const PanelView& v) {
  std::ostringstream o;
  o << "state: " << v.state << "\n";
  o << "age: " << v.age << (v.stale ? " (stale)" : "") << "\n";
  if (!v.have_state) return o.str();
  o << "reason: " << v.reason << "\n";
  o << "timing: " << v.timing << "\n";
  o << "navigation: " << v.navigation << "\n";
  o << "energy: " << v.energy << "\n";
  o << "progress: " << v.progress << "\n";
  o << "ice pick: " << v.ice_pick << "\n";
  for (const auto& n : v.notes) o << "note: " << n << "\n";
  return o.str();
}

}  // namespace panel
}  // namespace endurance_mission
