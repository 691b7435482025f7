#include "endurance_sim/water_column.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>

#include "endurance_sim/config_error.h"

namespace endurance_sim {

namespace {

struct Column {
  const char* name;
  double WaterProperties::*field;
  double min;
  double max;
  const char* unit;
};

// Columns every water-column file must have, with the physically credible range of each.
const std::array<Column, 10> kColumns = {{
    {"depth_m", &WaterProperties::depth, 0.0, 2000.0, "m"},
    {"temperature_C", &WaterProperties::temperature, -10.0, 40.0, "degC"},
    {"salinity_PSU", &WaterProperties::salinity, 0.0, 300.0, "PSU"},
    {"conductivity_S_m", &WaterProperties::conductivity, 0.0, 30.0, "S/m"},
    {"ph", &WaterProperties::ph, 0.0, 14.0, ""},
    {"orp_mV", &WaterProperties::orp, -1000.0, 1000.0, "mV"},
    {"chlorophyll_ug_L", &WaterProperties::chlorophyll, 0.0, 1000.0, "ug/L"},
    {"turbidity_NTU", &WaterProperties::turbidity, 0.0, 4000.0, "NTU"},
    {"cdom_ppb", &WaterProperties::cdom, 0.0, 10000.0, "ppb"},
    {"par_umol_m2_s", &WaterProperties::par, 0.0, 5000.0, "umol/m^2/s"},
}};

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? std::string() : cell.substr(b, e - b + 1));
  }
  return out;
}

}  // namespace

WaterColumn WaterColumn::load(const std::string& path, double gravity) {
  std::ifstream in(path);
  if (!in) {
    throw ConfigError(path + ": cannot open water-column file (expected a CSV file)");
  }
  std::string expected_header;
  for (const Column& c : kColumns) {
    expected_header += (expected_header.empty() ? "" : ",") + std::string(c.name);
  }
  std::string line;
  int line_no = 0;
  std::vector<int> index_of(kColumns.size(), -1);
  bool have_header = false;
  std::vector<WaterProperties> rows;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#' || line.find_first_not_of(" \t\r") == std::string::npos) {
      continue;
    }
    const std::vector<std::string> cells = splitCsv(line);
    if (!have_header) {
      for (std::size_t k = 0; k < kColumns.size(); ++k) {
        const auto it = std::find(cells.begin(), cells.end(), kColumns[k].name);
        if (it == cells.end()) {
          throw ConfigError(path + ": header (line " + std::to_string(line_no) + "): column '" +
                            kColumns[k].name + "' is missing; expected " + expected_header);
        }
        index_of[k] = static_cast<int>(it - cells.begin());
      }
      have_header = true;
      continue;
    }
    WaterProperties row;
    for (std::size_t k = 0; k < kColumns.size(); ++k) {
      const Column& col = kColumns[k];
      const std::string where = path + ": line " + std::to_string(line_no) + ", column '" +
                                col.name + "': expected a number in [" + std::to_string(col.min) +
                                ", " + std::to_string(col.max) + "] " + col.unit;
      if (index_of[k] >= static_cast<int>(cells.size())) {
        throw ConfigError(where + ", the row has only " + std::to_string(cells.size()) +
                          " columns");
      }
      const std::string& text = cells[static_cast<std::size_t>(index_of[k])];
      double v = 0.0;
      try {
        std::size_t used = 0;
        v = std::stod(text, &used);
        if (used != text.size()) {
          throw std::invalid_argument(text);
        }
      } catch (const std::exception&) {
        throw ConfigError(where + ", got '" + text + "'");
      }
      if (!std::isfinite(v) || v < col.min || v > col.max) {
        throw ConfigError(where + ", got '" + text + "'");
      }
      row.*col.field = v;
    }
    if (!rows.empty() && row.depth <= rows.back().depth) {
      throw ConfigError(path + ": line " + std::to_string(line_no) +
                        ", column 'depth_m': expected depths strictly increasing, got " +
                        std::to_string(row.depth) + " after " + std::to_string(rows.back().depth));
    }
    rows.push_back(row);
  }
  if (!have_header) {
    throw ConfigError(path + ": no header line; expected " + expected_header);
  }
  if (rows.size() < 2) {
    throw ConfigError(path + ": expected at least 2 rows of data, got " +
                      std::to_string(rows.size()));
  }
  // Derived columns: density, sound speed and the hydrostatic pressure integrated downwards
  // (trapezoid), starting at the water line in the melt hole.
  double pressure =
      kAtmosphere + density(rows[0].temperature, rows[0].salinity) * gravity * rows[0].depth;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    WaterProperties& r = rows[i];
    r.density = density(r.temperature, r.salinity);
    r.sound_speed = soundSpeed(r.temperature, r.salinity, r.depth);
    if (i > 0) {
      pressure += 0.5 * (r.density + rows[i - 1].density) * gravity * (r.depth - rows[i - 1].depth);
    }
    r.pressure = pressure;
  }
  return WaterColumn(std::move(rows), gravity);
}

WaterColumn::WaterColumn(std::vector<WaterProperties> rows, double gravity)
    : rows_(std::move(rows)), gravity_(gravity) {}

WaterProperties WaterColumn::at(double depth) const {
  if (!(depth > rows_.front().depth)) {
    WaterProperties p = rows_.front();
    const double dz = std::isfinite(depth) ? depth - p.depth : 0.0;
    p.pressure = std::max(kAtmosphere, p.pressure + p.density * gravity_ * dz);
    p.depth = std::isfinite(depth) ? depth : p.depth;
    return p;
  }
  if (depth >= rows_.back().depth) {
    WaterProperties p = rows_.back();
    p.pressure += p.density * gravity_ * (depth - p.depth);
    p.depth = depth;
    return p;
  }
  const auto hi = std::upper_bound(rows_.begin(), rows_.end(), depth,
                                   [](double d, const WaterProperties& r) { return d < r.depth; });
  const auto lo = hi - 1;
  const double t = (depth - lo->depth) / (hi->depth - lo->depth);
  WaterProperties p;
  for (const Column& c : kColumns) {
    p.*c.field = (1 - t) * (*lo).*c.field + t * (*hi).*c.field;
  }
  p.depth = depth;
  p.density = (1 - t) * lo->density + t * hi->density;
  p.pressure = (1 - t) * lo->pressure + t * hi->pressure;
  p.sound_speed = (1 - t) * lo->sound_speed + t * hi->sound_speed;
  return p;
}

double WaterColumn::density(double t, double s) {
  // Pure water (SMOW) and the salinity terms of the one-atmosphere EOS-80 equation of state.
  const double rho_w = 999.842594 + 6.793952e-2 * t - 9.095290e-3 * t * t +
                       1.001685e-4 * t * t * t - 1.120083e-6 * t * t * t * t +
                       6.536332e-9 * t * t * t * t * t;
  const double a = 8.24493e-1 - 4.0899e-3 * t + 7.6438e-5 * t * t - 8.2467e-7 * t * t * t +
                   5.3875e-9 * t * t * t * t;
  const double b = -5.72466e-3 + 1.0227e-4 * t - 1.6546e-6 * t * t;
  const double c = 4.8314e-4;
  return rho_w + a * s + b * s * std::sqrt(s) + c * s * s;
}

double WaterColumn::soundSpeed(double t, double s, double depth) {
  return 1449.2 + 4.6 * t - 0.055 * t * t + 0.00029 * t * t * t + (1.34 - 0.010 * t) * (s - 35.0) +
         0.016 * depth;
}

}  // namespace endurance_sim
