#include "endurance_mission/survey_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "endurance_common/params.h"
#include "endurance_common/yaml_params.h"

namespace endurance_mission {

using endurance_common::ParamError;
using endurance_common::ParamReader;
using endurance_common::ParamValue;
using endurance_common::Range;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Squared Euclidean distance transform of a sampled function in one dimension (Felzenszwalb and
// Huttenlocher, "Distance Transforms of Sampled Functions"): d[q] = min_p (q - p)^2 + f[p].
void distance1d(const std::vector<double>& f, std::vector<double>* d) {
  const int n = static_cast<int>(f.size());
  std::vector<int> v(n);
  std::vector<double> z(n + 1);
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (!std::isfinite(f[q])) continue;
    if (k < 0) {
      k = 0;
      v[0] = q;
      z[0] = -kInf;
      z[1] = kInf;
      continue;
    }
    double s = 0.0;
    while (true) {
      const int p = v[k];
      s = ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (q - p));
      if (s <= z[k] && k > 0) {
        --k;
      } else {
        break;
      }
    }
    if (s <= z[k]) {  // k == 0: q dominates everything left of it
      v[0] = q;
      z[0] = -kInf;
      z[1] = kInf;
      continue;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  d->assign(n, kInf);
  if (k < 0) return;  // no finite sample
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[j + 1] < q) ++j;
    const double dq = q - v[j];
    (*d)[q] = dq * dq + f[v[j]];
  }
}

// [cells] exact distance from every node to the nearest dry node, the ring of nodes just outside
// the grid counting as dry.
std::vector<double> marginTransform(const endurance_common::EsriGrid& g) {
  const int w = g.ncols + 2;
  const int h = g.nrows + 2;
  std::vector<double> sq(static_cast<std::size_t>(w) * h, kInf);
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const bool ring = r == 0 || c == 0 || r == h - 1 || c == w - 1;
      if (ring || !(g.node(c - 1, r - 1) > 0.0)) sq[static_cast<std::size_t>(r) * w + c] = 0.0;
    }
  }
  std::vector<double> f, d;
  for (int c = 0; c < w; ++c) {  // columns
    f.resize(h);
    for (int r = 0; r < h; ++r) f[r] = sq[static_cast<std::size_t>(r) * w + c];
    distance1d(f, &d);
    for (int r = 0; r < h; ++r) sq[static_cast<std::size_t>(r) * w + c] = d[r];
  }
  for (int r = 0; r < h; ++r) {  // rows
    f.assign(sq.begin() + static_cast<std::ptrdiff_t>(r) * w,
             sq.begin() + static_cast<std::ptrdiff_t>(r + 1) * w);
    distance1d(f, &d);
    std::copy(d.begin(), d.end(), sq.begin() + static_cast<std::ptrdiff_t>(r) * w);
  }
  std::vector<double> out(static_cast<std::size_t>(g.ncols) * g.nrows);
  for (int r = 0; r < g.nrows; ++r) {
    for (int c = 0; c < g.ncols; ++c) {
      out[static_cast<std::size_t>(r) * g.ncols + c] =
          std::sqrt(sq[static_cast<std::size_t>(r + 1) * w + (c + 1)]) * g.cell;
    }
  }
  return out;
}

std::string directoryOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

std::string resolve(const std::string& dir, const std::string& file) {
  return !file.empty() && file.front() == '/' ? file : dir + "/" + file;
}

std::string fmt(double v) { return endurance_common::formatNumber(v, 6); }

}  // namespace

SurveyMap SurveyMap::load(const std::string& world_file) {
  ParamReader r(endurance_common::loadYamlFile(world_file), world_file + ": ");
  const std::string grid_name =
      r.requiredText("bathymetry/file",
                     "an ESRI ASCII grid of water depth [m], relative to the "
                     "world file");
  const std::string grid_path = resolve(directoryOf(world_file), grid_name);
  endurance_common::EsriGrid grid;
  try {
    grid = endurance_common::readEsriGrid(grid_path);
  } catch (const endurance_common::EsriGridError& e) {
    throw ParamError(r.field("bathymetry/file"), r.field("bathymetry/file") + ": " + e.what());
  }
  const double draft = r.requiredNumber("ice/mean_draft", Range::closed(0.1, 20.0), "m");
  if (!r.has("melt_hole/centre")) {
    throw ParamError(r.field("melt_hole/centre"),
                     r.field("melt_hole/centre") + " is required ([x, y] in map, m)");
  }
  const std::vector<double> hc =
      r.numbers("melt_hole/centre", {}, 2, Range::closed(-1.0e5, 1.0e5), "m");
  const Eigen::Vector2d hole(hc[0], hc[1]);

  const std::string gv = "glacier_face/vertices";
  const ParamValue* vertices = r.raw(gv);
  const std::string want = "a list of 2 to 1000 [x, y] points in map [m], south to north";
  if (!vertices) throw ParamError(r.field(gv), r.field(gv) + " is required (" + want + ")");
  if (vertices->type() != ParamValue::Type::kList || vertices->items().size() < 2 ||
      vertices->items().size() > 1000) {
    throw ParamError(r.field(gv), r.field(gv) + " must be " + want);
  }
  std::vector<Eigen::Vector2d> glacier;
  for (std::size_t i = 0; i < vertices->items().size(); ++i) {
    const std::string field = r.field(gv) + "[" + std::to_string(i) + "]";
    const ParamValue& v = vertices->items()[i];
    if (v.type() != ParamValue::Type::kList || v.items().size() != 2 || !v.items()[0].isNumber() ||
        !v.items()[1].isNumber()) {
      throw ParamError(field, field + " must be [x, y], two numbers in m");
    }
    for (int k = 0; k < 2; ++k) {
      endurance_common::checkRange(field + "[" + std::to_string(k) + "]", v.items()[k].asDouble(),
                                   -1.0e5, 1.0e5, "m");
    }
    glacier.emplace_back(v.items()[0].asDouble(), v.items()[1].asDouble());
    if (i > 0 && (glacier[i] - glacier[i - 1]).norm() < 1e-3) {
      throw ParamError(field, field + " must be distinct from the previous vertex");
    }
  }
  SurveyMap map(std::move(grid), hole, draft, std::move(glacier));
  if (!(map.depthAt(hole) > draft)) {
    throw ParamError(r.field("melt_hole/centre"),
                     r.field("melt_hole/centre") + " = [" + fmt(hole.x()) + ", " + fmt(hole.y()) +
                         "] must lie inside the bathymetry grid in water deeper than the ice "
                         "draft (" +
                         fmt(draft) + " m); the water there is " + fmt(map.depthAt(hole)) +
                         " m deep");
  }
  return map;
}

SurveyMap::SurveyMap(endurance_common::EsriGrid grid, const Eigen::Vector2d& hole, double ice_draft,
                     std::vector<Eigen::Vector2d> glacier)
    : grid_(std::move(grid)), hole_(hole), ice_draft_(ice_draft), glacier_(std::move(glacier)) {
  margin_ = marginTransform(grid_);
}

double SurveyMap::interpolate(const std::vector<double>& field, const Eigen::Vector2d& p,
                              double outside) const {
  const double u = (p.x() - grid_.x0) / grid_.cell;
  const double v = (p.y() - grid_.y0) / grid_.cell;
  if (!(u >= 0.0 && v >= 0.0 && u <= grid_.ncols - 1 && v <= grid_.nrows - 1)) return outside;
  const int c = std::min(static_cast<int>(u), grid_.ncols - 2);
  const int r = std::min(static_cast<int>(v), grid_.nrows - 2);
  const double fu = u - c;
  const double fv = v - r;
  const auto at = [&](int cc, int rr) {
    return field[static_cast<std::size_t>(rr) * grid_.ncols + cc];
  };
  return (1 - fu) * (1 - fv) * at(c, r) + fu * (1 - fv) * at(c + 1, r) +
         (1 - fu) * fv * at(c, r + 1) + fu * fv * at(c + 1, r + 1);
}

double SurveyMap::depthAt(const Eigen::Vector2d& p) const {
  return std::max(0.0, interpolate(grid_.values, p, 0.0));
}

double SurveyMap::marginDistance(const Eigen::Vector2d& p) const {
  if (!(depthAt(p) > 0.0)) return 0.0;
  return interpolate(margin_, p, 0.0);
}

double SurveyMap::marginAtNode(int col, int row) const {
  return margin_[static_cast<std::size_t>(row) * grid_.ncols + col];
}

double SurveyMap::glacierSignedDistance(const Eigen::Vector2d& p) const {
  const std::size_t n = glacier_.size();
  if (n < 2) return kInf;
  double best = kInf;
  double sign = 1.0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Eigen::Vector2d a = glacier_[i];
    const Eigen::Vector2d ab = glacier_[i + 1] - a;
    // The end segments extend as rays so that the face divides the whole plane.
    double t = (p - a).dot(ab) / ab.squaredNorm();
    const double t_min = i == 0 ? -kInf : 0.0;
    const double t_max = i + 2 == n ? kInf : 1.0;
    t = std::min(std::max(t, t_min), t_max);
    const Eigen::Vector2d q = a + t * ab;
    const double dist = (p - q).norm();
    if (dist < best) {
      best = dist;
      // The right-hand normal of a south-to-north segment points east, into the lake.
      const Eigen::Vector2d right(ab.y(), -ab.x());
      sign = (p - q).dot(right) >= 0.0 ? 1.0 : -1.0;
    }
  }
  return sign * best;
}

double SurveyMap::glacierDistance(const Eigen::Vector2d& p) const {
  return std::max(0.0, glacierSignedDistance(p));
}

}  // namespace endurance_mission
