// Core-level Monte-Carlo of the navigation figures.
//
// This runs the ROS-free NavFilter on synthetic sensor streams (SyntheticMission: truth trajectory
// plus the error models of the seed: DVL 0.3 % scale factor and white noise, AHRS heading bias,
// walk and noise, accelerometer bias, USBL 0.9 m + 0.019 x range per axis with latency, multipath
// mirror images near the glacier face and constant offsets in the shallow margins). It is NOT the
// system-level acceptance run: that one (endurance_system_tests/bench_nav_missions) drives
// missions through endurance_sim's dynamics, the device emulators and the drivers' parsers and
// prints the names; these core figures carry the prefix nav_core_. Geometry here is a
// simplified West-Lake-Bonney: transponder near the hole at 8 m, glacier face as a north-south line
// 700 m west of the hole (so 1.8 km missions can run along it), margins beyond |y| = 600 m.
//
// Prints:
//   BENCH nav_core_dr_cep50_pct_distance <v> %      median DR return-to-hole error / distance,
//                                               20 seeds of 1-2.5 km out-and-back/lawnmower
//   BENCH nav_core_aided_return_cep50_m <v> m        median aided return error, 20 seeds of 1.8 km
//   BENCH nav_core_aided_return_p95_m <v> m          95th percentile of the same
//   BENCH nav_core_glacier_aided_minus_dr_m <v> m    worst (max over 20 seeds) aided minus DR
//   return
//                                               error on 1.8 km missions along the glacier face
//   BENCH nav_core_glacier_aided_minus_dr_mean_m, nav_core_glacier_aided_minus_dr_nomask_m: the
//   mean, and the worst case with the geometry mask switched off (bias detector and gate alone).
#include "endurance_nav/nav_filter.h"
#include "endurance_nav/synthetic_mission.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <vector>

namespace {

using endurance_nav::NavFilter;
using endurance_nav::NavFilterConfig;
using endurance_nav::NoTrustPolygon;
using endurance_nav::Reflector;
using endurance_nav::SyntheticConfig;
using endurance_nav::SyntheticEvent;
using endurance_nav::SyntheticMission;

constexpr double kPi = 3.14159265358979323846;
constexpr int kSeeds = 20;
constexpr double kGlacierX = -700.0;  // [m]

Reflector glacierFace() {
  Reflector r;
  r.a = Eigen::Vector2d(kGlacierX, -750.0);
  r.b = Eigen::Vector2d(kGlacierX, 750.0);
  r.clearance = 30.0;
  return r;
}

SyntheticConfig lakeConfig(std::uint64_t seed) {
  SyntheticConfig sc;
  sc.seed = seed;
  sc.imu_rate = 50.0;
  sc.usbl.transponder_position = Eigen::Vector3d(6.0, 4.0, -8.0);
  sc.usbl.lever_arm = Eigen::Vector3d(0.6, 0.0, 0.3);
  sc.dvl.lever_arm = Eigen::Vector3d(-0.5, 0.0, -0.4);
  sc.multipath.mirrors.push_back(glacierFace());
  sc.multipath.offset_zones.push_back(
      NoTrustPolygon{{{-2000.0, 600.0}, {2000.0, 600.0}, {2000.0, 900.0}, {-2000.0, 900.0}}});
  sc.multipath.offset_zones.push_back(
      NoTrustPolygon{{{-2000.0, -900.0}, {2000.0, -900.0}, {2000.0, -600.0}, {-2000.0, -600.0}}});
  return sc;
}

NavFilterConfig filterConfig(const SyntheticConfig& sc, bool mask) {
  NavFilterConfig fc;
  fc.usbl.transponder_position = sc.usbl.transponder_position;
  fc.usbl.lever_arm = sc.usbl.lever_arm;
  fc.dvl.lever_arm = sc.dvl.lever_arm;
  fc.depth = sc.depth_sensors;
  fc.water = sc.water;
  if (mask) fc.usbl.reflectors.push_back(glacierFace());
  fc.initial_position = Eigen::Vector3d(0.0, 0.0, -sc.depth);
  return fc;
}

/// Out-and-back (length <= 1400 m) or lawnmower from the hole, heading `theta`, about `length`.
std::vector<Eigen::Vector2d> mission(double length, double theta, bool lawnmower) {
  const Eigen::Rotation2Dd rot(theta);
  std::vector<Eigen::Vector2d> local{{0.0, 0.0}};
  if (!lawnmower) {
    // Out and back; beyond 2 x 650 m a dog-leg (hole -> (r, -w) -> (r, w) -> hole) keeps the
    // farthest point near the seed's 650-700 m.
    const double r = std::min(length / 2.0, 650.0);
    double w = 0.0;
    if (length > 2.0 * r + 1.0) {
      double lo = 0.0, hi = length;
      for (int i = 0; i < 60; ++i) {
        w = 0.5 * (lo + hi);
        (2.0 * std::hypot(r, w) + 2.0 * w > length ? hi : lo) = w;
      }
      local.emplace_back(r, -w);
      local.emplace_back(r, w);
    } else {
      local.emplace_back(r, 0.0);
    }
  } else {
    const double d0 = 150.0, leg = 300.0, spacing = 60.0;
    double used = 0.0;
    double u = d0;
    local.emplace_back(u, -leg / 2.0);
    used += std::hypot(u, leg / 2.0);
    bool up = true;
    while (true) {
      const double w = up ? leg / 2.0 : -leg / 2.0;
      const Eigen::Vector2d next(u, w);
      const double back = std::hypot(u, w);
      if (used + leg + back > length) break;
      local.push_back(next);
      used += leg;
      if (used + spacing + std::hypot(u + spacing, w) > length || u + spacing > 650.0) break;
      u += spacing;
      local.emplace_back(u, w);
      used += spacing;
      up = !up;
    }
    // Use the remaining length on a partial leg so the mission has the requested length.
    const Eigen::Vector2d last = local.back();
    const double dir = last.y() < 0.0 ? 1.0 : -1.0;
    double lo = 0.0, hi = leg;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      const double total = used + mid + std::hypot(last.x(), last.y() + dir * mid);
      (total > length ? hi : lo) = mid;
    }
    if (lo > 1.0) local.emplace_back(last.x(), last.y() + dir * lo);
  }
  local.emplace_back(0.0, 0.0);
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : local) out.push_back(rot * p);
  return out;
}

struct Outcome {
  double distance = 0.0;
  std::vector<double> errors;  // [m] final horizontal error per filter
  std::vector<endurance_nav::NavStatus> status;
  int multipath_fixes = 0;
  int fixes = 0;
};

/// Runs one synthetic mission through several filters; filter i uses USBL when use_usbl[i].
Outcome run(const SyntheticConfig& sc, const std::vector<NavFilterConfig>& configs,
            const std::vector<bool>& use_usbl) {
  SyntheticMission m(sc);
  std::vector<NavFilter> filters;
  for (const auto& c : configs) filters.emplace_back(c);
  SyntheticEvent e;
  Outcome o;
  while (m.next(&e)) {
    if (e.type == SyntheticEvent::Type::kUsbl) {
      ++o.fixes;
      o.multipath_fixes += e.multipath ? 1 : 0;
    }
    for (std::size_t i = 0; i < filters.size(); ++i) {
      switch (e.type) {
        case SyntheticEvent::Type::kImu:
          filters[i].addImu(e.imu);
          break;
        case SyntheticEvent::Type::kDvl:
          filters[i].addDvl(e.dvl);
          break;
        case SyntheticEvent::Type::kPressure:
          filters[i].addPressure(e.pressure);
          break;
        case SyntheticEvent::Type::kUsbl:
          if (use_usbl[i]) filters[i].addUsbl(e.usbl);
          break;
      }
    }
  }
  o.distance = m.truth().distance;
  for (auto& f : filters) {
    o.errors.push_back((f.state().position - m.truth().position).head<2>().norm());
    o.status.push_back(f.state().status);
  }
  return o;
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(pos);
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (pos - static_cast<double>(i)) * (v[i + 1] - v[i]);
}

}  // namespace

int main() {
  std::mt19937_64 rng(20261212);
  std::uniform_real_distribution<double> uni(0.0, 1.0);

  // 1. Dead reckoning over 1-2.5 km missions.
  std::vector<double> dr_pct;
  for (int s = 0; s < kSeeds; ++s) {
    const bool lawnmower = s % 2 == 0;
    const double length = lawnmower ? 1500.0 + 1000.0 * uni(rng) : 1000.0 + 400.0 * uni(rng);
    SyntheticConfig sc = lakeConfig(1000 + static_cast<std::uint64_t>(s));
    sc.waypoints = mission(length, 2.0 * kPi * uni(rng), lawnmower);
    sc.usbl_period = 0.0;
    const Outcome o = run(sc, {filterConfig(sc, true)}, {false});
    dr_pct.push_back(100.0 * o.errors[0] / o.distance);
    std::printf("# dr seed %d distance %.0f m error %.2f m (%.3f %%)\n", s, o.distance, o.errors[0],
                dr_pct.back());
  }

  // 2. USBL-aided return on 1.8 km missions.
  std::vector<double> aided;
  for (int s = 0; s < kSeeds; ++s) {
    SyntheticConfig sc = lakeConfig(2000 + static_cast<std::uint64_t>(s));
    sc.waypoints = mission(1800.0, 2.0 * kPi * uni(rng), s % 2 == 0);
    const Outcome o = run(sc, {filterConfig(sc, true), filterConfig(sc, true)}, {true, false});
    aided.push_back(o.errors[0]);
    std::printf("# aided seed %d distance %.0f m aided %.2f m dr %.2f m\n", s, o.distance,
                o.errors[0], o.errors[1]);
  }

  // 3. Along the glacier face with multipath: aided (mask), aided (no mask), DR.
  std::vector<double> diff, diff_nomask;
  for (int s = 0; s < kSeeds; ++s) {
    SyntheticConfig sc = lakeConfig(3000 + static_cast<std::uint64_t>(s));
    const double standoff = 10.0 + 40.0 * uni(rng);  // [m] from the face
    const double x = kGlacierX + standoff;
    const double y0 = -250.0 + 100.0 * uni(rng);
    sc.waypoints = {{0.0, 0.0}, {x, y0}, {x, y0 + 400.0}, {0.0, 0.0}};
    const Outcome o =
        run(sc, {filterConfig(sc, true), filterConfig(sc, false), filterConfig(sc, true)},
            {true, true, false});
    diff.push_back(o.errors[0] - o.errors[2]);
    diff_nomask.push_back(o.errors[1] - o.errors[2]);
    std::printf(
        "# glacier seed %d distance %.0f m aided %.2f m aided_nomask %.2f m dr %.2f m; fixes %d "
        "multipath %d; mask: accepted %u gate %u bias %u zone %u; no mask: accepted %u gate %u "
        "bias %u\n",
        s, o.distance, o.errors[0], o.errors[1], o.errors[2], o.fixes, o.multipath_fixes,
        o.status[0].fixes_accepted, o.status[0].fixes_rejected_gate,
        o.status[0].fixes_rejected_bias, o.status[0].fixes_rejected_zone,
        o.status[1].fixes_accepted, o.status[1].fixes_rejected_gate,
        o.status[1].fixes_rejected_bias);
  }

  std::printf("BENCH nav_core_dr_cep50_pct_distance %.4f %%\n", percentile(dr_pct, 0.5));
  std::printf("BENCH nav_core_aided_return_cep50_m %.3f m\n", percentile(aided, 0.5));
  std::printf("BENCH nav_core_aided_return_p95_m %.3f m\n", percentile(aided, 0.95));
  std::printf("BENCH nav_core_glacier_aided_minus_dr_m %.3f m\n",
              *std::max_element(diff.begin(), diff.end()));
  std::printf("BENCH nav_core_glacier_aided_minus_dr_mean_m %.3f m\n",
              std::accumulate(diff.begin(), diff.end(), 0.0) / static_cast<double>(diff.size()));
  std::printf("BENCH nav_core_glacier_aided_minus_dr_nomask_m %.3f m\n",
              *std::max_element(diff_nomask.begin(), diff_nomask.end()));
  return 0;
}
