// Navigation over randomized simulated missions, end to end in one process (MissionHarness:
// dynamics, the emulators' protocol bytes, the drivers' parsers, the filter, guidance, control),
// the acceptance of the navigation issue. Prints:
//   BENCH nav_dr_cep50_pct_distance <v> %    median DR-only return-to-hole error / distance
//                                            over the paper's kind of mission mix: 20 grid
//                                            profiling missions of 1-2.5 km (4-8 points of a
//                                            100 m grid, a rest under the ice at each) and 20
//                                            out-and-backs of 1-2.5 km on random bearings
//   BENCH nav_aided_return_cep50_m <v> m     median aided return error, 20 missions of 1.8 km
//   BENCH nav_aided_return_p95_m <v> m       95th percentile of the same
//   BENCH nav_glacier_aided_minus_dr_m <v> m worst (aided - DR) return error over 6 missions
//                                            to within 60 m of the glacier face (multipath)
//   BENCH nav_aided_max_error_p50_m <v> m    median over the aided and glacier missions of the
//                                            largest aided error (at the far end)
//   BENCH nav_glacier_multipath_cost_m <v> m worst (aided with - aided without the emulator's
//                                            multipath) return error over the glacier missions,
//                                            each run twice on the same random draws: what the
//                                            multipath that reaches the filter costs at the hole
//   BENCH nav_glacier_multipath_cost_max_error_m <v> m  the same for the largest aided error
//   BENCH nav_aided_return_nees_mean <v>     mean over the aided and glacier missions of the
//                                            final error's NEES under the filter's own reported
//                                            covariance (2 for a consistent filter)
//   BENCH nav_one_transponder_*              the same aided, glacier, far-end and NEES figures
//                                            with only the transponder at the hole (the seed's
//                                            deployment)
//   BENCH nav_aided_beats_dr_pct <v> %       missions (every kind) whose aided return error is
//                                            at most their DR-only twin's
//   BENCH nav_aided_minus_dr_max_error_m <v> m  worst over every mission of the aided estimate's
//                                            largest error minus the DR-only twin's
//   BENCH usbl_fit_sigma0_m / usbl_fit_sigma_per_m  the USBL's horizontal 1-sigma per axis fitted
//                                            as a + b x range to the emulator's fixes against the
//                                            truth at their time of validity (the out-and-back
//                                            missions; 50 m range bins, weighted least squares):
//                                            seed figure 2(b) as a check of the simulator
//   BENCH nav_missions_sim_hours <v> h       simulated time behind these figures
// Usage: bench_nav_missions [--missions N] [--threads T] [--seed S] [--calibration] [--dr-only]
// (defaults 20 and 2; --seed runs only that seed's missions; BENCH_NAV_TRACE=1 prints their error
// traces; --calibration draws other missions and seeds, the set the simulated lake's dead
// reckoning was calibrated on, so the figures printed by default are measured on missions the
// calibration never saw; --dr-only runs only the dead-reckoning mix)
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "endurance_system_tests/mission_harness.h"

using endurance_system_tests::MissionHarness;
using endurance_system_tests::MissionResult;
using endurance_system_tests::MissionSpec;

namespace {

struct Job {
  // dr, aided, glacier; + "1": the same with one transponder; glacier_clean: glacier without
  // the USBL multipath
  std::string kind;
  MissionSpec spec;
  MissionResult result;
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double idx = p * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(idx));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (idx - static_cast<double>(lo));
}

// An out-and-back of `range` [m] from the hole on a random bearing that keeps 8 m of water and
// 150 m from the glacier face all the way (the margins' and the face's multipath stay out).
bool randomOutAndBack(const MissionHarness& h, double range, std::mt19937& rng, MissionSpec* spec) {
  std::uniform_real_distribution<double> bearing(-M_PI, M_PI);
  for (int attempt = 0; attempt < 500; ++attempt) {
    const double b = bearing(rng);
    const Eigen::Vector2d far(range * std::cos(b), range * std::sin(b));
    if (h.legInWater({0.0, 0.0}, far, 8.0, 150.0)) {
      spec->plan = endurance_mission::outAndBack(range, b, 5.0, 0.5);
      return true;
    }
  }
  return false;
}

// A grid profiling mission as the paper's: from the hole to 4-8 points of a 100 m grid (nearest
// first), a rest under the ice at each, and back; 1-2.5 km in all, every leg in 8 m of water and
// 150 m from the glacier face.
bool randomGridMission(const MissionHarness& h, std::mt19937& rng, MissionSpec* spec) {
  std::uniform_int_distribution<int> count(4, 8), cell(-6, 6);
  for (int attempt = 0; attempt < 2000; ++attempt) {
    const int n = count(rng);
    std::vector<Eigen::Vector2d> points;
    for (int k = 0; k < 4 * n && static_cast<int>(points.size()) < n; ++k) {
      const Eigen::Vector2d p(100.0 * cell(rng), 100.0 * cell(rng));
      bool fresh = p.norm() > 1.0;
      for (const auto& q : points) fresh = fresh && (q - p).norm() > 1.0;
      if (fresh && h.legInWater(p, p, 8.0, 150.0)) points.push_back(p);
    }
    if (static_cast<int>(points.size()) < n) continue;
    std::vector<endurance_mission::Waypoint> plan;
    Eigen::Vector2d at(0.0, 0.0);
    double length = 0.0;
    bool ok = true;
    while (!points.empty() && ok) {
      auto next = std::min_element(points.begin(), points.end(), [&](const auto& a, const auto& b) {
        return (a - at).norm() < (b - at).norm();
      });
      ok = h.legInWater(at, *next, 8.0, 150.0);
      length += (*next - at).norm();
      at = *next;
      plan.push_back({at.x(), at.y(), 5.0, 0.5});
      points.erase(next);
    }
    ok = ok && h.legInWater(at, {0.0, 0.0}, 8.0, 150.0);
    length += at.norm();
    if (!ok || length < 1000.0 || length > 2500.0) continue;
    plan.push_back({0.0, 0.0, 5.0, 0.5});
    spec->plan = plan;
    spec->rest_time = 300.0;
    return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  int missions = 20, threads = 2;
  long only_seed = -1;  // --seed N: run only the missions of that seed (for traces)
  bool calibration = false;
  bool dr_only = false;  // --dr-only: only the missions of nav_dr_cep50_pct_distance
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--missions") && i + 1 < argc) {
      missions = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) {
      threads = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc) {
      only_seed = std::atol(argv[++i]);
    } else if (!std::strcmp(argv[i], "--calibration")) {
      calibration = true;
    } else if (!std::strcmp(argv[i], "--dr-only")) {
      dr_only = true;
    } else {
      std::fprintf(stderr, "usage: bench_nav_missions [--missions N] [--threads T] [--seed S] [--calibration] [--dr-only]\n");
      return 2;
    }
  }
  if (missions < 1 || missions > 1000 || threads < 1 || threads > 64) {
    std::fprintf(stderr,
                 "bench_nav_missions: --missions must be in [1, 1000], --threads [1, 64]\n");
    return 2;
  }
  try {
    const MissionHarness harness(CONFIG_DIR, NAV_FILTER_YAML);
    std::mt19937 rng(calibration ? 20081201 : 20261212);
    const unsigned seed_base = calibration ? 50000 : 0;
    std::vector<Job> jobs;
    std::uniform_real_distribution<double> dr_range(500.0, 1250.0);  // 1-2.5 km missions
    for (int i = 0; i < missions; ++i) {
      Job j{"dr", {}, {}};
      j.spec.seed = seed_base + 1000 + i;
      if (randomOutAndBack(harness, dr_range(rng), rng, &j.spec)) jobs.push_back(j);
      Job a{"aided", {}, {}};
      a.spec.seed = seed_base + 2000 + i;
      if (randomOutAndBack(harness, 900.0, rng, &a.spec)) jobs.push_back(a);
      Job grid{"grid", {}, {}};
      grid.spec.seed = seed_base + 4000 + i;
      if (randomGridMission(harness, rng, &grid.spec)) jobs.push_back(grid);
    }
    // Along the glacier face: west from the hole to 60 m off the face, then back.
    const int glacier_missions = std::max(1, missions * 3 / 10);
    for (int i = 0; i < glacier_missions; ++i) {
      Job g{"glacier", {}, {}};
      g.spec.seed = seed_base + 3000 + i;
      const double y = -300.0 + 600.0 * (i + 0.5) / glacier_missions;  // spread along the face
      Eigen::Vector2d far(0.0, y);
      for (double x = 0.0; x > -1400.0; x -= 5.0) {
        if (harness.world().glacierSignedDistance(x, y) < 60.0) break;
        far.x() = x;
      }
      g.spec.plan = {{far.x(), far.y(), 5.0, 0.5}, {0.0, 0.0, 5.0, 0.5}};
      jobs.push_back(g);
    }
    // The aided and glacier missions again with only the transponder at the hole, and the
    // glacier missions again without the USBL multipath.
    const std::size_t planned = jobs.size();
    for (std::size_t k = 0; k < planned; ++k) {
      if (jobs[k].kind == "dr" || jobs[k].kind == "grid") continue;
      Job one = jobs[k];
      one.kind += "1";
      one.spec.transponders = 1;
      jobs.push_back(one);
      if (jobs[k].kind == "glacier") {
        Job clean = jobs[k];
        clean.kind = "glacier_clean";
        clean.spec.usbl_multipath = false;
        jobs.push_back(clean);
      }
    }
    if (dr_only) {
      jobs.erase(std::remove_if(jobs.begin(), jobs.end(),
                                [](const Job& j) { return j.kind != "dr" && j.kind != "grid"; }),
                 jobs.end());
    }
    if (only_seed >= 0) {
      jobs.erase(std::remove_if(jobs.begin(), jobs.end(),
                                [&](const Job& j) { return j.spec.seed != only_seed; }),
                 jobs.end());
    }
    std::atomic<std::size_t> next{0};
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) {
      pool.emplace_back([&]() {
        for (std::size_t k = next++; k < jobs.size(); k = next++) {
          jobs[k].result = harness.run(jobs[k].spec);
        }
      });
    }
    for (auto& t : pool) t.join();

    std::vector<double> dr_pct_out_and_back, dr_pct_grid;
    std::vector<double> dr_pct, aided_err, aided_err1, max_err, max_err1, nees_aided, nees_aided1;
    // Multipath cost: each glacier mission against its clean twin (same seed).
    double mp_cost = -1e9, mp_cost_max = -1e9;
    for (const Job& g : jobs) {
      if (g.kind != "glacier" || !g.result.completed) continue;
      for (const Job& c : jobs) {
        if (c.kind == "glacier_clean" && c.spec.seed == g.spec.seed && c.result.completed) {
          mp_cost = std::max(mp_cost, g.result.return_error_aided - c.result.return_error_aided);
          mp_cost_max = std::max(mp_cost_max, g.result.max_error_aided - c.result.max_error_aided);
        }
      }
    }
    double glacier_worst = -1e9, glacier_worst1 = -1e9, sim_seconds = 0.0;
    unsigned incomplete = 0;
    for (const Job& j : jobs) {
      const MissionResult& r = j.result;
      sim_seconds += r.duration;
      if (!r.completed) {
        ++incomplete;
        continue;
      }
      if (j.kind == "dr" || j.kind == "grid") {
        dr_pct.push_back(100.0 * r.return_error_dr / r.distance);
        (j.kind == "dr" ? dr_pct_out_and_back : dr_pct_grid)
            .push_back(100.0 * r.return_error_dr / r.distance);
      }
      if (j.kind == "aided") aided_err.push_back(r.return_error_aided);
      if (j.kind == "aided1") aided_err1.push_back(r.return_error_aided);
      if (j.kind == "glacier") {
        glacier_worst = std::max(glacier_worst, r.return_error_aided - r.return_error_dr);
      }
      if (j.kind == "glacier1") {
        glacier_worst1 = std::max(glacier_worst1, r.return_error_aided - r.return_error_dr);
      }
      if (j.kind == "aided" || j.kind == "glacier") {
        max_err.push_back(r.max_error_aided);
        nees_aided.push_back(r.return_nees_aided);
      }
      if (j.kind == "aided1" || j.kind == "glacier1") {
        max_err1.push_back(r.max_error_aided);
        nees_aided1.push_back(r.return_nees_aided);
      }
      std::fprintf(
          stderr,
          "%-8s seed %u: %.0f m in %.0f s, return error aided %.2f m, DR %.2f m, max "
          "aided %.2f m, fixes %u/%u, heading error %.2f deg, scale error %.3f %%, NEES aided "
          "%.1f\n",
          j.kind.c_str(), j.spec.seed, r.distance, r.duration, r.return_error_aided,
          r.return_error_dr, r.max_error_aided, r.fixes_accepted, r.fixes_rejected,
          r.heading_error * 180.0 / M_PI, 100.0 * r.scale_error, r.return_nees_aided);
      if (std::getenv("BENCH_NAV_TRACE") != nullptr) {
        for (const auto& e : r.trace) {
          std::fprintf(stderr, "  trace %u %.0f %.1f %.1f %.2f %.2f\n", j.spec.seed, e[0], e[1],
                       e[2], e[3], e[4]);
        }
      }
    }
    if (incomplete > 0) {
      std::fprintf(stderr, "bench_nav_missions: %u missions did not complete\n", incomplete);
    }
    std::fprintf(stderr, "DR CEP50: out-and-backs %.4f %% (%zu), grid missions %.4f %% (%zu)\n",
                 percentile(dr_pct_out_and_back, 0.5), dr_pct_out_and_back.size(),
                 percentile(dr_pct_grid, 0.5), dr_pct_grid.size());
    std::printf("BENCH nav_dr_cep50_pct_distance %.4f %%\n", percentile(dr_pct, 0.5));
    std::printf("BENCH nav_aided_return_cep50_m %.3f m\n", percentile(aided_err, 0.5));
    std::printf("BENCH nav_aided_return_p95_m %.3f m\n", percentile(aided_err, 0.95));
    std::printf("BENCH nav_glacier_aided_minus_dr_m %.3f m\n", glacier_worst);
    std::printf("BENCH nav_aided_max_error_p50_m %.2f m\n", percentile(max_err, 0.5));
    std::printf("BENCH nav_glacier_multipath_cost_m %.3f m\n", mp_cost);
    std::printf("BENCH nav_glacier_multipath_cost_max_error_m %.3f m\n", mp_cost_max);
    const auto mean = [](const std::vector<double>& v) {
      double sum = 0.0;
      for (double x : v) sum += x;
      return v.empty() ? std::nan("") : sum / static_cast<double>(v.size());
    };
    std::printf("BENCH nav_aided_return_nees_mean %.2f chi2_2dof\n", mean(nees_aided));
    std::printf("BENCH nav_one_transponder_aided_return_cep50_m %.3f m\n",
                percentile(aided_err1, 0.5));
    std::printf("BENCH nav_one_transponder_aided_return_p95_m %.3f m\n",
                percentile(aided_err1, 0.95));
    std::printf("BENCH nav_one_transponder_glacier_aided_minus_dr_m %.3f m\n", glacier_worst1);
    std::printf("BENCH nav_one_transponder_aided_max_error_p50_m %.2f m\n",
                percentile(max_err1, 0.5));
    std::printf("BENCH nav_one_transponder_aided_return_nees_mean %.2f chi2_2dof\n",
                mean(nees_aided1));
    // Aided against DR-only on every mission: the return, and the largest error on the way.
    unsigned beats = 0, compared = 0;
    double minus_dr_max = -1e9;
    const Job* worst_max = nullptr;
    for (const Job& j : jobs) {
      if (!j.result.completed) continue;
      ++compared;
      beats += j.result.return_error_aided <= j.result.return_error_dr ? 1u : 0u;
      const double d = j.result.max_error_aided - j.result.max_error_dr;
      if (d > minus_dr_max) {
        minus_dr_max = d;
        worst_max = &j;
      }
    }
    if (worst_max != nullptr) {
      std::fprintf(stderr, "largest (aided - DR) max error: %s seed %u, %.2f - %.2f m\n",
                   worst_max->kind.c_str(), worst_max->spec.seed,
                   worst_max->result.max_error_aided, worst_max->result.max_error_dr);
    }
    std::printf("BENCH nav_aided_beats_dr_pct %.1f %%\n",
                compared > 0 ? 100.0 * beats / compared : std::nan(""));
    std::printf("BENCH nav_aided_minus_dr_max_error_m %.3f m\n", minus_dr_max);
    // Seed figure 2(b): sigma(range) = a + b range from the fixes against the truth.
    const double bin = 50.0;
    std::vector<double> bin_n(64, 0.0), bin_r(64, 0.0), bin_e2(64, 0.0);
    std::size_t fixes = 0;
    for (const Job& j : jobs) {
      if (j.kind != "dr" && j.kind != "aided") continue;
      for (const auto& e : j.result.usbl_errors) {
        const auto k = static_cast<std::size_t>(e[0] / bin);
        if (k >= bin_n.size()) continue;
        bin_n[k] += 1.0;
        bin_r[k] += e[0];
        bin_e2[k] += 0.5 * (e[1] * e[1] + e[2] * e[2]);
        ++fixes;
      }
    }
    double sw = 0, swr = 0, sws = 0, swrr = 0, swrs = 0;
    for (std::size_t k = 0; k < bin_n.size(); ++k) {
      if (bin_n[k] < 30.0) continue;  // too few fixes for a sigma
      const double r = bin_r[k] / bin_n[k], sigma = std::sqrt(bin_e2[k] / bin_n[k]);
      const double w = bin_n[k];
      sw += w;
      swr += w * r;
      sws += w * sigma;
      swrr += w * r * r;
      swrs += w * r * sigma;
    }
    const double det = sw * swrr - swr * swr;
    const double b = det > 0.0 ? (sw * swrs - swr * sws) / det : std::nan("");
    const double a = det > 0.0 ? (sws - b * swr) / sw : std::nan("");
    std::fprintf(stderr, "USBL fit over %zu fixes of the out-and-back missions\n", fixes);
    std::printf("BENCH usbl_fit_sigma0_m %.3f m\n", a);
    std::printf("BENCH usbl_fit_sigma_per_m %.4f m/m\n", b);
    std::printf("BENCH nav_missions_sim_hours %.1f h\n", sim_seconds / 3600.0);
    return incomplete > 0 ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_nav_missions: %s\n", e.what());
    return 1;
  }
}
