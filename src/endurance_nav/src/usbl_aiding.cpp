// USBL aiding, steps 3 and 5 to 7 of docs/usbl_aiding.md: the configuration, the gate, fixes held
// for the consistency window and decided, bearing sectors, re-acquisition, checkpoints.
#include "endurance_nav/usbl_aiding.h"

#include <endurance_common/params.h>

#include <boost/math/distributions/chi_squared.hpp>

#include "usbl_aiding_internal.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace endurance_nav {

using endurance_common::checkRange;
using usbl_detail::mahalanobis2;
using usbl_detail::symmetricEigen;

namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

const char* verdictName(FixVerdict verdict) {
  switch (verdict) {
    case FixVerdict::kAccepted:
      return "accepted";
    case FixVerdict::kPending:
      return "pending";
    case FixVerdict::kRejectedGate:
      return "rejected_gate";
    case FixVerdict::kRejectedBias:
      return "rejected_bias";
    case FixVerdict::kRejectedZone:
      return "rejected_zone";
    case FixVerdict::kRejectedOld:
      return "rejected_old";
    case FixVerdict::kRejectedInvalid:
      return "rejected_invalid";
  }
  return "unknown";
}

void UsblConfig::validate() const {
  if (!transponder_position.allFinite()) {
    throw std::invalid_argument("usbl aiding: transponder_position must be finite");
  }
  for (std::size_t i = 0; i < transponders.size(); ++i) {
    const std::string name = "usbl aiding: transponders[" + std::to_string(i) + "]";
    if (transponders[i].id.empty()) throw std::invalid_argument(name + " needs an id");
    if (!transponders[i].position.allFinite()) {
      throw std::invalid_argument(name + " position must be finite");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (transponders[j].id == transponders[i].id) {
        throw std::invalid_argument(name + " repeats the id '" + transponders[i].id + "'");
      }
    }
  }
  if (!lever_arm.allFinite() || lever_arm.norm() > 10.0) {
    throw std::invalid_argument("usbl aiding: lever_arm must be finite and within 10 m");
  }
  if (!mounting.coeffs().allFinite() || std::abs(mounting.norm() - 1.0) > 1e-3) {
    throw std::invalid_argument("usbl aiding: mounting must be a unit quaternion");
  }
  checkRange("usbl sigma_constant", sigma_constant, 0.01, 100.0, "m");
  checkRange("usbl sigma_per_range", sigma_per_range, 0.0, 1.0);
  checkRange("usbl min_range", min_range, 0.0, 100.0, "m");
  checkRange("usbl max_range", max_range, min_range + 1.0, 20000.0, "m");
  checkRange("usbl heading_error_sigma", heading_error_sigma, 0.0, 0.5, "rad");
  checkRange("usbl heading_error_walk", heading_error_walk, 0.0, 0.01, "rad/sqrt(s)");
  checkRange("usbl heading_error_min_lever", heading_error_min_lever, 0.0, 100000.0, "m");
  checkRange("usbl scale_error_sigma", scale_error_sigma, 0.0, 0.1);
  checkRange("usbl scale_error_walk", scale_error_walk, 0.0, 0.001, "1/sqrt(s)");
  checkRange("usbl gate_chi2", gate_chi2, 1.0, 1000.0);
  checkRange("usbl gate_cap_sigma", gate_cap_sigma, 0.1, 1000.0, "m");
  checkRange("usbl bias_chi2", bias_chi2, 1.0, 1000.0);
  checkRange("usbl window_size", window_size, 1, 100);
  checkRange("usbl window_time", window_time, 1.0, 3600.0, "s");
  checkRange("usbl confirm_count", confirm_count, 0, 50);
  checkRange("usbl hold_timeout", hold_timeout, 0.0, 600.0, "s");
  checkRange("usbl max_fix_age", max_fix_age, 0.1, 3600.0, "s");
  checkRange("usbl sector_count", sector_count, 1, 360);
  checkRange("usbl sector_distrust_count", sector_distrust_count, 1, 1000);
  checkRange("usbl sector_memory", sector_memory, 0.0, 36000.0, "s");
  checkRange("usbl reacquire_count", reacquire_count, 2, 1000);
  for (std::size_t i = 0; i < no_trust_zones.size(); ++i) {
    if (no_trust_zones[i].vertices.size() < 3) {
      throw std::invalid_argument("usbl aiding: no_trust_zones[" + std::to_string(i) +
                                  "] needs at least 3 vertices");
    }
    for (const auto& v : no_trust_zones[i].vertices) {
      if (!v.allFinite()) {
        throw std::invalid_argument("usbl aiding: no_trust_zones[" + std::to_string(i) +
                                    "] has a non-finite vertex");
      }
    }
  }
  for (std::size_t i = 0; i < reflectors.size(); ++i) {
    if (!reflectors[i].a.allFinite() || !reflectors[i].b.allFinite() ||
        !(reflectors[i].clearance >= 0.0 && reflectors[i].clearance <= 10000.0)) {
      throw std::invalid_argument("usbl aiding: reflectors[" + std::to_string(i) +
                                  "] needs finite end points and clearance in [0, 10000] m");
    }
  }
}

UsblAiding::UsblAiding(const UsblConfig& config) : config_(config) {
  config_.validate();
  // The scatter of reacquire_count fixes about their mean: chi-square with 2 (n - 1) dof, 99.9 %.
  reacquire_scatter_chi2_ =
      boost::math::quantile(boost::math::chi_squared(2.0 * (config_.reacquire_count - 1)), 0.999);
  if (config_.transponders.empty()) {
    if (!config_.require_transponder_id) {
      transponders_.push_back({std::string(), config_.transponder_position});
    }
  } else {
    transponders_ = config_.transponders;
  }
  const std::size_t sectors = static_cast<std::size_t>(config_.sector_count) *
                              std::max<std::size_t>(1, transponders_.size());
  sector_bias_stamps_.resize(sectors);
  sector_distrust_until_.assign(sectors, -1e300);
}

int UsblAiding::transponderOf(const std::string& id) {
  if (config_.transponders.empty() && id.empty() && !transponders_.empty()) return 0;  // no id
  for (std::size_t i = 0; i < transponders_.size(); ++i) {
    Transponder& t = transponders_[i];
    // The one transponder of a configuration without a list takes the first id it hears, so a
    // second transponder the configuration does not know is not placed at its position.
    if (t.id.empty() && config_.transponders.empty()) t.id = id;
    if (t.id == id) return static_cast<int>(i);
  }
  return -1;
}

void UsblAiding::reset(const Eigen::Vector2d& offset, const Eigen::Matrix2d& covariance,
                       const OdomSnapshot& at) {
  x_ = State::Zero();
  x_.head<2>() = offset;
  p_ = Covariance::Zero();
  p_.topLeftCorner<2, 2>() = covariance;
  p_(2, 2) = config_.heading_error_sigma * config_.heading_error_sigma;
  p_(3, 3) = config_.scale_error_sigma * config_.scale_error_sigma;
  odom_origin_ = at.position.head<2>();
  ref_stamp_ = at.stamp;
  ref_odom_covariance_ = at.covariance_xy;
  candidates_.clear();
  recent_rejections_.clear();
}

std::size_t UsblAiding::pendingCount() const {
  return static_cast<std::size_t>(std::count_if(candidates_.begin(), candidates_.end(),
                                                [](const Candidate& c) { return !c.decided; }));
}

int UsblAiding::sectorOf(double bearing, int transponder) const {
  double b = std::fmod(bearing + 2.0 * kPi, 2.0 * kPi);
  const int s = static_cast<int>(b / (2.0 * kPi) * config_.sector_count);
  return transponder * config_.sector_count + std::clamp(s, 0, config_.sector_count - 1);
}

bool UsblAiding::sectorDistrusted(int sector, double stamp) const {
  return stamp < sector_distrust_until_[static_cast<std::size_t>(sector)];
}

std::vector<FixReport> UsblAiding::addFix(const UsblFix& fix, const OdomSnapshot& at_fix,
                                          const OdomSnapshot& now) {
  std::vector<FixReport> out;
  FixReport report;
  report.stamp = fix.stamp;
  report.transponder = fix.transponder;
  if (!std::isfinite(fix.stamp) || now.stamp - fix.stamp > config_.max_fix_age) {
    report.verdict = FixVerdict::kRejectedOld;
    out.push_back(report);
    return out;
  }
  const int transponder = transponderOf(fix.transponder);
  if (transponder < 0) {
    report.verdict = FixVerdict::kRejectedInvalid;  // not one of ours
    out.push_back(report);
    return out;
  }
  const FixGeometry g =
      computeFixGeometry(config_, fix, at_fix.attitude, at_fix.position.z(),
                         transponders_[static_cast<std::size_t>(transponder)].position);
  report.range = g.range;
  report.sigma = g.sigma;
  if (!g.valid) {
    report.verdict = FixVerdict::kRejectedInvalid;
    out.push_back(report);
    return out;
  }
  report.position = g.vehicle_xy;
  report.bearing = g.bearing;
  const Eigen::Vector2d odom_xy = at_fix.position.head<2>();
  const Eigen::Vector2d d = odom_xy - odom_origin_;
  const Eigen::Vector2d t_rel =
      transponders_[static_cast<std::size_t>(transponder)].position.head<2>() - odom_origin_;
  const Jacobian h = fixJacobian(x_, d, t_rel, config_.heading_error_min_lever);
  const Eigen::Vector2d z = g.vehicle_xy - odom_xy;
  const Eigen::Matrix2d r = Eigen::Matrix2d::Identity() * g.sigma * g.sigma;
  const Covariance prior = propagatedCovariance(at_fix.covariance_xy, fix.stamp);
  report.innovation = z - predictFix(x_, d, t_rel);
  report.gate_statistic = mahalanobis2(
      report.innovation, capCovariance(h * prior * h.transpose(), config_.gate_cap_sigma) + r);

  Candidate c;
  c.report = report;
  c.offset_measurement = z;
  c.d = d;
  c.transponder_xy = t_rel;
  c.noise = r;
  c.odom_covariance = at_fix.covariance_xy;
  c.prior_state = x_;
  c.prior_covariance = prior;
  c.arrival = now.stamp;
  c.transponder = transponder;

  if (inMask(odom_xy + offset(odom_xy))) {
    c.report.verdict = FixVerdict::kRejectedZone;
    out.push_back(c.report);
  } else if (sectorDistrusted(sectorOf(g.bearing, transponder), fix.stamp)) {
    c.report.verdict = FixVerdict::kRejectedBias;
    out.push_back(c.report);
  } else if (!(report.gate_statistic <= config_.gate_chi2)) {
    c.report.verdict = FixVerdict::kRejectedGate;
    c.decided = true;
    out.push_back(c.report);
    recent_rejections_.push_back(c);
    tryReacquire(&out);
  } else {
    auto pos = std::upper_bound(
        candidates_.begin(), candidates_.end(), fix.stamp,
        [](double stamp, const Candidate& other) { return stamp < other.report.stamp; });
    candidates_.insert(pos, c);
  }
  auto decided = decideReady(now);
  out.insert(out.end(), decided.begin(), decided.end());
  return out;
}

std::vector<FixReport> UsblAiding::flush(const OdomSnapshot& now) { return decideReady(now); }

std::vector<FixReport> UsblAiding::decideReady(const OdomSnapshot& now) {
  std::vector<FixReport> out;
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    if (candidates_[i].decided) continue;
    const auto later = static_cast<int>(candidates_.size() - 1 - i);
    const bool timed_out = now.stamp - candidates_[i].arrival >= config_.hold_timeout;
    if (later >= config_.confirm_count || timed_out) decide(i, &out);
  }
  // Forget decided fixes that can no longer be in any window.
  const double newest = candidates_.empty() ? now.stamp : candidates_.back().report.stamp;
  while (!candidates_.empty() && candidates_.front().decided &&
         candidates_.front().report.stamp < newest - 2.0 * config_.window_time) {
    candidates_.pop_front();
  }
  return out;
}

void UsblAiding::decide(std::size_t index, std::vector<FixReport>* out) {
  Candidate& c = candidates_[index];
  // The window: gated fixes closest in time to this one.
  std::vector<std::size_t> members;
  for (std::size_t j = 0; j < candidates_.size(); ++j) {
    if (std::abs(candidates_[j].report.stamp - c.report.stamp) <= config_.window_time) {
      members.push_back(j);
    }
  }
  std::sort(members.begin(), members.end(), [&](std::size_t a, std::size_t b) {
    return std::abs(candidates_[a].report.stamp - c.report.stamp) <
           std::abs(candidates_[b].report.stamp - c.report.stamp);
  });
  if (members.size() > static_cast<std::size_t>(config_.window_size)) {
    members.resize(static_cast<std::size_t>(config_.window_size));
  }
  // Innovations against the estimate from before the window, so fixes already fused from this
  // same run cannot vouch for each other.
  std::size_t earliest = index;
  for (std::size_t j : members) {
    if (candidates_[j].report.stamp < candidates_[earliest].report.stamp) earliest = j;
  }
  const Candidate& anchor = candidates_[earliest];
  Eigen::Matrix2d info = Eigen::Matrix2d::Zero();
  Eigen::Vector2d info_nu = Eigen::Vector2d::Zero();
  for (std::size_t j : members) {
    const Candidate& m = candidates_[j];
    const Eigen::Matrix2d w = m.noise.inverse();
    info += w;
    info_nu += w * (m.offset_measurement - predictFix(anchor.prior_state, m.d, m.transponder_xy));
  }
  const Eigen::Matrix2d r_bar = info.inverse();
  const Eigen::Vector2d nu_bar = r_bar * info_nu;
  const Jacobian h_anchor = fixJacobian(anchor.prior_state, anchor.d, anchor.transponder_xy,
                                           config_.heading_error_min_lever);
  const double bias_stat =
      mahalanobis2(nu_bar, capCovariance(h_anchor * anchor.prior_covariance * h_anchor.transpose(),
                                         config_.gate_cap_sigma) +
                               r_bar);
  c.decided = true;
  if (!(bias_stat <= config_.bias_chi2)) {
    c.report.verdict = FixVerdict::kRejectedBias;
    const auto sector = static_cast<std::size_t>(sectorOf(c.report.bearing, c.transponder));
    auto& stamps = sector_bias_stamps_[sector];
    stamps.push_back(c.report.stamp);
    while (!stamps.empty() && stamps.front() < c.report.stamp - config_.sector_memory) {
      stamps.pop_front();
    }
    if (static_cast<int>(stamps.size()) >= config_.sector_distrust_count) {
      sector_distrust_until_[sector] = c.report.stamp + config_.sector_memory;
    }
    out->push_back(c.report);
    recent_rejections_.push_back(c);
    tryReacquire(out);
    return;
  }
  c.report.verdict = FixVerdict::kAccepted;
  recent_rejections_.clear();
  fuse(c);
  out->push_back(c.report);
}

void UsblAiding::tryReacquire(std::vector<FixReport>* out) {
  const auto n = static_cast<std::size_t>(config_.reacquire_count);
  while (recent_rejections_.size() > n) recent_rejections_.pop_front();
  if (recent_rejections_.size() < n) return;
  const Candidate& newest = recent_rejections_.back();
  const Jacobian h_newest = fixJacobian(x_, newest.d, newest.transponder_xy,
                                           config_.heading_error_min_lever);
  const Eigen::Matrix2d p = h_newest *
                            propagatedCovariance(newest.odom_covariance, newest.report.stamp) *
                            h_newest.transpose();
  // Only when the cap is what keeps the fixes out: otherwise the gate spoke with full knowledge.
  if (symmetricEigen(p).eigenvalues()(1) <= config_.gate_cap_sigma * config_.gate_cap_sigma) return;
  Eigen::Matrix2d info = Eigen::Matrix2d::Zero();
  Eigen::Vector2d info_nu = Eigen::Vector2d::Zero();
  for (const auto& c : recent_rejections_) {
    if (c.report.stamp < newest.report.stamp - config_.window_time * 4.0) return;
    const Eigen::Matrix2d w = c.noise.inverse();
    info += w;
    info_nu += w * (c.offset_measurement - predictFix(x_, c.d, c.transponder_xy));
  }
  const Eigen::Matrix2d r_bar = info.inverse();
  const Eigen::Vector2d nu_bar = r_bar * info_nu;
  double scatter = 0.0;
  for (const auto& c : recent_rejections_) {
    scatter += mahalanobis2(c.offset_measurement - predictFix(x_, c.d, c.transponder_xy) - nu_bar,
                            c.noise);
  }
  if (scatter > reacquire_scatter_chi2_) return;
  if (!(mahalanobis2(nu_bar, p + r_bar) <= config_.gate_chi2)) return;
  for (auto& c : recent_rejections_) {
    fuse(c);
    c.report.verdict = FixVerdict::kAccepted;
    c.report.reacquired = true;
    out->push_back(c.report);
  }
  recent_rejections_.clear();
}

UsblAiding::Persisted UsblAiding::persisted() const {
  return Persisted{x_, p_, ref_stamp_, ref_odom_covariance_, odom_origin_, last_accepted_stamp_};
}

void UsblAiding::restorePersisted(const Persisted& persisted) {
  x_ = persisted.state;
  p_ = persisted.covariance;
  ref_stamp_ = persisted.ref_stamp;
  ref_odom_covariance_ = persisted.ref_odom_covariance;
  odom_origin_ = persisted.odom_origin;
  last_accepted_stamp_ = persisted.last_accepted_stamp;
  candidates_.clear();
  recent_rejections_.clear();
}

}  // namespace endurance_nav
