#include "endurance_nav/water_density.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace endurance_nav {
namespace {

constexpr double kTableStep = 0.02;  // [m] fine enough that linear interpolation error is < 1 mm

void checkCommon(double gravity, double surface_pressure, double max_depth) {
  if (!(gravity > 9.7 && gravity < 9.9)) {
    throw std::invalid_argument("water column: gravity must be in (9.7, 9.9) m/s^2, got " +
                                std::to_string(gravity));
  }
  if (!(surface_pressure > 50000.0 && surface_pressure < 150000.0)) {
    throw std::invalid_argument(
        "water column: surface_pressure must be in (50000, 150000) Pa, got " +
        std::to_string(surface_pressure));
  }
  if (!(max_depth > 1.0 && max_depth <= 2000.0)) {
    throw std::invalid_argument("water column: max_depth must be in (1, 2000] m, got " +
                                std::to_string(max_depth));
  }
}

template <typename Point, typename Value>
double interpolateProfile(const std::vector<Point>& profile, double depth, Value value) {
  if (depth <= profile.front().depth) return value(profile.front());
  if (depth >= profile.back().depth) return value(profile.back());
  auto upper = std::lower_bound(profile.begin(), profile.end(), depth,
                                [](const Point& p, double d) { return p.depth < d; });
  auto lower = upper - 1;
  const double f = (depth - lower->depth) / (upper->depth - lower->depth);
  return value(*lower) + f * (value(*upper) - value(*lower));
}

template <typename Point>
void checkDepths(const std::vector<Point>& profile, const char* name) {
  if (profile.empty()) {
    throw std::invalid_argument(std::string("water column: ") + name + " must not be empty");
  }
  for (std::size_t i = 0; i < profile.size(); ++i) {
    if (!std::isfinite(profile[i].depth) || profile[i].depth < 0.0) {
      throw std::invalid_argument(std::string("water column: ") + name + "[" + std::to_string(i) +
                                  "].depth must be finite and >= 0");
    }
    if (i > 0 && !(profile[i].depth > profile[i - 1].depth)) {
      throw std::invalid_argument(std::string("water column: ") + name + "[" + std::to_string(i) +
                                  "].depth must be strictly greater than the previous depth");
    }
  }
}

}  // namespace

bool readTemperatureSalinityCsv(const std::string& path,
                                std::vector<TemperatureSalinityPoint>* profile,
                                std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = "water column: cannot open '" + path + "'";
    return false;
  }
  std::string line;
  int depth_col = -1, t_col = -1, s_col = -1;
  int line_number = 0;
  profile->clear();
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (depth_col < 0) {
      for (std::size_t i = 0; i < cells.size(); ++i) {
        if (cells[i] == "depth_m") depth_col = static_cast<int>(i);
        if (cells[i] == "temperature_C") t_col = static_cast<int>(i);
        if (cells[i] == "salinity_PSU") s_col = static_cast<int>(i);
      }
      if (depth_col < 0 || t_col < 0 || s_col < 0) {
        *error = "water column: '" + path +
                 "' needs the columns depth_m, temperature_C and salinity_PSU in its header";
        return false;
      }
      continue;
    }
    const auto need = static_cast<std::size_t>(std::max({depth_col, t_col, s_col}));
    if (cells.size() <= need) {
      *error = "water column: '" + path + "' line " + std::to_string(line_number) +
               " has too few columns";
      return false;
    }
    try {
      profile->push_back({std::stod(cells[static_cast<std::size_t>(depth_col)]),
                          std::stod(cells[static_cast<std::size_t>(t_col)]),
                          std::stod(cells[static_cast<std::size_t>(s_col)])});
    } catch (const std::exception&) {
      *error = "water column: '" + path + "' line " + std::to_string(line_number) +
               " has a value that is not a number";
      return false;
    }
  }
  if (profile->empty()) {
    *error = "water column: '" + path + "' has no data rows";
    return false;
  }
  return true;
}

double densityUnesco(double s, double t, double p_dbar) {
  // Fofonoff & Millard (1983), UNESCO tech. pap. mar. sci. 44, eqs. for rho(S,T,0) and K(S,T,p).
  const double t2 = t * t, t3 = t2 * t, t4 = t3 * t, t5 = t4 * t;
  const double s15 = s * std::sqrt(std::max(s, 0.0));
  const double rho_w = 999.842594 + 6.793952e-2 * t - 9.095290e-3 * t2 + 1.001685e-4 * t3 -
                       1.120083e-6 * t4 + 6.536332e-9 * t5;
  const double rho0 =
      rho_w + s * (0.824493 - 4.0899e-3 * t + 7.6438e-5 * t2 - 8.2467e-7 * t3 + 5.3875e-9 * t4) +
      s15 * (-5.72466e-3 + 1.0227e-4 * t - 1.6546e-6 * t2) + 4.8314e-4 * s * s;
  const double p = p_dbar / 10.0;  // [bar], the unit of the secant bulk modulus fit
  const double kw = 19652.21 + 148.4206 * t - 2.327105 * t2 + 1.360477e-2 * t3 - 5.155288e-5 * t4;
  const double aw = 3.239908 + 1.43713e-3 * t + 1.16092e-4 * t2 - 5.77905e-7 * t3;
  const double bw = 8.50935e-5 - 6.12293e-6 * t + 5.2787e-8 * t2;
  const double k0 = kw + s * (54.6746 - 0.603459 * t + 1.09987e-2 * t2 - 6.1670e-5 * t3) +
                    s15 * (7.944e-2 + 1.6483e-2 * t - 5.3009e-4 * t2);
  const double a = aw + s * (2.2838e-3 - 1.0981e-5 * t - 1.6078e-6 * t2) + 1.91075e-4 * s15;
  const double b = bw + s * (-9.9348e-7 + 2.0816e-8 * t + 9.1697e-10 * t2);
  const double k = k0 + a * p + b * p * p;
  return rho0 / (1.0 - p / k);
}

WaterColumn::WaterColumn(double density, double gravity, double surface_pressure, double max_depth)
    : gravity_(gravity), surface_pressure_(surface_pressure), step_(kTableStep) {
  checkCommon(gravity, surface_pressure, max_depth);
  if (!(density >= 900.0 && density <= 1400.0)) {
    throw std::invalid_argument("water column: density must be in [900, 1400] kg/m^3, got " +
                                std::to_string(density));
  }
  const auto n = static_cast<std::size_t>(std::ceil(max_depth / step_)) + 1;
  buildTable(std::vector<double>(n, density));
}

WaterColumn WaterColumn::fromDensityProfile(const std::vector<DensityPoint>& profile,
                                            double gravity, double surface_pressure,
                                            double max_depth) {
  checkDepths(profile, "density_profile");
  for (std::size_t i = 0; i < profile.size(); ++i) {
    if (!(profile[i].density >= 900.0 && profile[i].density <= 1400.0)) {
      throw std::invalid_argument("water column: density_profile[" + std::to_string(i) +
                                  "].density must be in [900, 1400] kg/m^3");
    }
  }
  WaterColumn column(1000.0, gravity, surface_pressure, max_depth);
  std::vector<double> rho(column.density_.size());
  for (std::size_t i = 0; i < rho.size(); ++i) {
    rho[i] = interpolateProfile(profile, static_cast<double>(i) * column.step_,
                                [](const DensityPoint& p) { return p.density; });
  }
  column.buildTable(rho);
  return column;
}

WaterColumn WaterColumn::fromTemperatureSalinity(
    const std::vector<TemperatureSalinityPoint>& profile, double gravity, double surface_pressure,
    double max_depth, bool extrapolate_salinity) {
  const double max_salinity = extrapolate_salinity ? 250.0 : 42.0;
  // Hypersaline brines stay liquid well below -2 degC (West Lake Bonney's bottom water is near
  // -4 degC at ~145 PSU); with extrapolation allowed, temperatures down to -10 degC are accepted.
  const double min_temperature = extrapolate_salinity ? -10.0 : -3.0;
  checkDepths(profile, "ts_profile");
  for (std::size_t i = 0; i < profile.size(); ++i) {
    if (!(profile[i].temperature >= min_temperature && profile[i].temperature <= 40.0)) {
      throw std::invalid_argument("water column: ts_profile[" + std::to_string(i) +
                                  "].temperature must be in [" +
                                  std::to_string(static_cast<int>(min_temperature)) + ", 40] degC");
    }
    if (!(profile[i].salinity >= 0.0 && profile[i].salinity <= max_salinity)) {
      throw std::invalid_argument("water column: ts_profile[" + std::to_string(i) +
                                  "].salinity must be in [0, " + std::to_string(max_salinity) +
                                  "] PSU (EOS-80 range is 42; enable salinity extrapolation or "
                                  "use a density profile for brines)");
    }
  }
  WaterColumn column(1000.0, gravity, surface_pressure, max_depth);
  const std::size_t n = column.density_.size();
  std::vector<double> rho(n);
  // The EOS-80 pressure term needs the sea pressure at each node, which depends on the density
  // above it: march down, estimating the node pressure with the density of the node above.
  double sea_pressure = 0.0;  // [Pa]
  for (std::size_t i = 0; i < n; ++i) {
    const double depth = static_cast<double>(i) * column.step_;
    const double t = interpolateProfile(
        profile, depth, [](const TemperatureSalinityPoint& p) { return p.temperature; });
    const double s = interpolateProfile(
        profile, depth, [](const TemperatureSalinityPoint& p) { return p.salinity; });
    if (i > 0) sea_pressure += rho[i - 1] * gravity * column.step_;
    rho[i] = densityUnesco(s, t, sea_pressure / 1.0e4);
  }
  column.buildTable(rho);
  return column;
}

void WaterColumn::buildTable(const std::vector<double>& density_at_node) {
  density_ = density_at_node;
  pressure_.assign(density_.size(), surface_pressure_);
  for (std::size_t i = 1; i < density_.size(); ++i) {
    // Trapezoidal integration of dp = rho g dz, exact for the piecewise-linear density.
    pressure_[i] = pressure_[i - 1] + 0.5 * (density_[i - 1] + density_[i]) * gravity_ * step_;
  }
}

double WaterColumn::densityAt(double depth) const {
  if (depth <= 0.0) return density_.front();
  const double x = depth / step_;
  const auto i = static_cast<std::size_t>(x);
  if (i + 1 >= density_.size()) return density_.back();
  const double f = x - static_cast<double>(i);
  return density_[i] + f * (density_[i + 1] - density_[i]);
}

double WaterColumn::pressureAtDepth(double depth) const {
  if (depth <= 0.0) return surface_pressure_ + depth * density_.front() * gravity_;
  const double x = depth / step_;
  const auto i = static_cast<std::size_t>(x);
  if (i + 1 >= pressure_.size()) {
    const double d_end = static_cast<double>(pressure_.size() - 1) * step_;
    return pressure_.back() + (depth - d_end) * density_.back() * gravity_;
  }
  const double f = x - static_cast<double>(i);
  // Exact integral of the linear density over the partial step.
  const double rho_f = density_[i] + 0.5 * f * (density_[i + 1] - density_[i]);
  return pressure_[i] + rho_f * gravity_ * f * step_;
}

double WaterColumn::depthFromPressure(double absolute_pressure) const {
  if (absolute_pressure <= surface_pressure_) {
    return (absolute_pressure - surface_pressure_) / (density_.front() * gravity_);
  }
  if (absolute_pressure >= pressure_.back()) {
    const double d_end = static_cast<double>(pressure_.size() - 1) * step_;
    return d_end + (absolute_pressure - pressure_.back()) / (density_.back() * gravity_);
  }
  const auto upper = std::upper_bound(pressure_.begin(), pressure_.end(), absolute_pressure);
  const auto i = static_cast<std::size_t>(upper - pressure_.begin()) - 1;
  // Solve pressure_[i] + g*(rho_i*h + 0.5*drho/step*h^2) = p for h in [0, step].
  const double dp = absolute_pressure - pressure_[i];
  const double a = 0.5 * (density_[i + 1] - density_[i]) / step_ * gravity_;
  const double b = density_[i] * gravity_;
  double h = dp / b;
  if (std::abs(a) > 1e-12) {
    const double disc = b * b + 4.0 * a * dp;
    h = (-b + std::sqrt(std::max(disc, 0.0))) / (2.0 * a);
  }
  return static_cast<double>(i) * step_ + h;
}

}  // namespace endurance_nav
