#!/usr/bin/env python3
"""Generate the West-Lake-Bonney-like lake data files deterministically.

Writes, next to the world file config/lake/west_lake_bonney.yaml:
  * west_lake_bonney_bathymetry.asc  ESRI ASCII grid of water depth [m] (positive down) in `map`
  * west_lake_bonney_water.csv       water-column depth profiles (T, S, C, pH, ORP, chl, ...)

The halocline's shape and its small-scale noise are taken from a real Sea-Bird SBE 9 cast
(data/small.cnv.bz2, see data/PROVENANCE.md): its practical salinity (PSS-78, computed here from
conductivity, temperature and pressure) is normalised across its halocline and mapped onto the
lake's halocline at 12 m, and the cast's residual around a running mean is added as noise.

Only the Python 3 standard library is used, and no random numbers, so the output is identical on
every machine. Usage:  generate_lake.py [--cnv data/small.cnv.bz2] [--out-dir ../../config/lake]
"""

import argparse
import bz2
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
PKG = os.path.dirname(HERE)

# ---------------------------------------------------------------- lake geometry [m], map frame (ENU)
GRID_X_MIN, GRID_X_MAX = -1500.0, 1500.0
GRID_Y_MIN, GRID_Y_MAX = -750.0, 750.0
CELL = 10.0
BASIN_CENTRE = (150.0, 40.0)  # deepest part of the basin
SEMI_AXIS_EAST = 1330.0  # superellipse semi-axes of the shoreline
SEMI_AXIS_WEST = 2500.0  # long to the west: the glacier face cuts the basin in deep water
SEMI_AXIS_Y = 700.0
SHAPE_EXPONENT = 4.0  # superellipse exponent: a rounded rectangle
MAX_DEPTH = 40.0
SHELF_DEPTH = 6.5  # margins shallower than 7 m
SHELF_WIDTH = 120.0  # [m] width of the shallow shelf
BASIN_SLOPE_END = 520.0  # [m] from shore where the basin reaches its full depth
GLACIER_X = -1250.0  # mean x of the Taylor Glacier face (kept in sync with the world YAML)

# ---------------------------------------------------------------- water column
HALOCLINE_DEPTH = 12.0  # [m]
PROFILE_MAX_DEPTH = 45.0
PROFILE_STEP = 0.1
SEAWATER_PSU = 35.0


def smoothstep(e0, e1, x):
    t = min(max((x - e0) / (e1 - e0), 0.0), 1.0)
    return t * t * (3.0 - 2.0 * t)


def shore_distance(x, y):
    """Approximate distance to the shoreline [m] (negative on land)."""
    dx = x - BASIN_CENTRE[0]
    dy = y - BASIN_CENTRE[1]
    ax = SEMI_AXIS_EAST if dx >= 0.0 else SEMI_AXIS_WEST
    u = abs(dx) / ax
    v = abs(dy) / SEMI_AXIS_Y
    r = (u**SHAPE_EXPONENT + v**SHAPE_EXPONENT) ** (1.0 / SHAPE_EXPONENT)
    return (1.0 - r) * SEMI_AXIS_Y


def depth(x, y):
    d = shore_distance(x, y)
    if d <= 0.0:
        return 0.0
    shelf = SHELF_DEPTH * smoothstep(0.0, SHELF_WIDTH, d)
    basin = (MAX_DEPTH - 1.4 - SHELF_DEPTH) * smoothstep(SHELF_WIDTH + 20.0, BASIN_SLOPE_END, d)
    # Gentle bottom relief (sand waves, moraine hummocks), only in the deep basin.
    relief = (0.9 * math.sin(x / 97.0 + 0.3) * math.cos(y / 71.0 - 0.8) +
              0.5 * math.sin((x + 2.0 * y) / 41.0 + 1.1))
    relief *= smoothstep(SHELF_WIDTH, BASIN_SLOPE_END, d)
    return max(0.0, min(MAX_DEPTH, shelf + basin + relief))


def write_grid(path):
    ncols = int(round((GRID_X_MAX - GRID_X_MIN) / CELL)) + 1
    nrows = int(round((GRID_Y_MAX - GRID_Y_MIN) / CELL)) + 1
    with open(path, "w") as f:
        f.write("ncols %d\n" % ncols)
        f.write("nrows %d\n" % nrows)
        f.write("xllcenter %.1f\n" % GRID_X_MIN)
        f.write("yllcenter %.1f\n" % GRID_Y_MIN)
        f.write("cellsize %.1f\n" % CELL)
        f.write("NODATA_value -9999\n")
        # ESRI order: first row is the northernmost.
        for r in range(nrows):
            y = GRID_Y_MAX - r * CELL
            f.write(" ".join("%.2f" % depth(GRID_X_MIN + c * CELL, y) for c in range(ncols)))
            f.write("\n")
    return ncols, nrows


# ---------------------------------------------------------------- PSS-78 practical salinity
_A = (0.0080, -0.1692, 25.3851, 14.0941, -7.0261, 2.7081)
_B = (0.0005, -0.0056, -0.0066, -0.0375, 0.0636, -0.0144)
_C = (0.6766097, 2.00564e-2, 1.104259e-4, -6.9698e-7, 1.0031e-9)
_D = (3.426e-2, 4.464e-4, 4.215e-1, -3.107e-3)
_E = (2.070e-5, -6.370e-10, 3.989e-15)
C35 = 4.2914  # [S/m] conductivity of standard seawater S=35, T=15 degC, p=0


def salinity_pss78(c, t90, p):
    """Practical salinity from conductivity [S/m], temperature [degC ITS-90], pressure [dbar]."""
    t = t90 * 1.00024
    r = c / C35
    rt_ = sum(_C[i] * t**i for i in range(5))
    rp = 1.0 + p * (_E[0] + _E[1] * p + _E[2] * p * p) / (
        1.0 + _D[0] * t + _D[1] * t * t + (_D[2] + _D[3] * t) * r)
    rt = max(r / (rp * rt_), 0.0)
    dt = t - 15.0
    s = sum(_A[i] * rt ** (i / 2.0) for i in range(6))
    s += dt / (1.0 + 0.0162 * dt) * sum(_B[i] * rt ** (i / 2.0) for i in range(6))
    return s


def conductivity_from_salinity(s, t90, p):
    """Inverse of PSS-78 by bisection (monotonic in C); extrapolated above 42 PSU [S/m]."""
    lo, hi = 0.0, 40.0
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        if salinity_pss78(mid, t90, p) < s:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


# ---------------------------------------------------------------- the SBE 9 cast
def read_cnv(path):
    """Return the downcast as a list of (pressure [dbar], salinity [PSU]) sorted by pressure."""
    names = {}
    data = []
    with bz2.open(path, "rt", errors="replace") as f:
        header = True
        for line in f:
            if header:
                if line.startswith("# name "):
                    idx, rest = line[len("# name "):].split("=", 1)
                    names[rest.split(":")[0].strip()] = int(idx)
                if line.startswith("*END*"):
                    header = False
                continue
            # Sea-Bird .cnv: fixed 11-character columns (values may touch each other).
            n = len(line.rstrip("\n")) // 11
            data.append([float(line[i * 11:(i + 1) * 11]) for i in range(n)])
    ip, it, ic = names["prDM"], names["t090C"], names["c0S/m"]
    # Downcast: from the last scan near the surface (after the soak) to the deepest scan.
    imax = max(range(len(data)), key=lambda k: data[k][ip])
    start = max(k for k in range(imax) if data[k][ip] < 1.5)
    cast = [(row[ip], salinity_pss78(row[ic], row[it], row[ip])) for row in data[start:imax + 1]]
    # Bin to 0.1 dbar so that the profile is evenly spaced.
    bins = {}
    for p, s in cast:
        bins.setdefault(int(round(p / PROFILE_STEP)), []).append(s)
    return [(k * PROFILE_STEP, sum(v) / len(v)) for k, v in sorted(bins.items())]


def running_mean(values, half):
    out = []
    for i in range(len(values)):
        w = values[max(0, i - half):i + half + 1]
        out.append(sum(w) / len(w))
    return out


def interp(xs, ys, x):
    if x <= xs[0]:
        return ys[0]
    if x >= xs[-1]:
        return ys[-1]
    lo, hi = 0, len(xs) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if xs[mid] <= x:
            lo = mid
        else:
            hi = mid
    t = (x - xs[lo]) / (xs[hi] - xs[lo])
    return ys[lo] + t * (ys[hi] - ys[lo])


def halocline_shape(cast):
    """Normalised halocline shape f(dp) in [0, 1] around the cast's halocline, and its noise."""
    ps = [p for p, _ in cast]
    ss = [s for _, s in cast]
    smooth = running_mean(ss, 5)
    grads = [(smooth[i + 1] - smooth[i - 1]) / (ps[i + 1] - ps[i - 1]) for i in range(1, len(ps) - 1)]
    ic = 1 + max(range(len(grads)), key=lambda k: grads[k])
    pc = ps[ic]
    above = [s for p, s in zip(ps, smooth) if pc - 3.0 <= p <= pc - 1.5]
    below = [s for p, s in zip(ps, smooth) if pc + 1.5 <= p <= pc + 3.0]
    s_above = sum(above) / len(above)
    s_below = sum(below) / len(below)
    jump = s_below - s_above
    shape = [min(max((s - s_above) / jump, 0.0), 1.0) for s in smooth]
    # Small-scale structure: the cast's departure from a 1 dbar running mean, relative to the jump.
    noise = [(s - m) / jump for s, m in zip(ss, running_mean(ss, 5))]
    return pc, [p - pc for p in ps], shape, noise, jump


def write_profiles(path, cast):
    pc, dps, shape, noise, jump = halocline_shape(cast)
    n = int(round(PROFILE_MAX_DEPTH / PROFILE_STEP)) + 1
    span = dps[-1] - dps[0]
    rows = []
    for k in range(n):
        z = k * PROFILE_STEP
        dp = z - HALOCLINE_DEPTH
        f = interp(dps, shape, dp) if dps[0] <= dp <= dps[-1] else (0.0 if dp < 0 else 1.0)
        # Noise cycled over the cast's depth range so the whole column has real-looking structure.
        nz = interp(dps, noise, dps[0] + math.fmod(dp - dps[0], span) % span)
        s_fresh = 0.4 + 0.05 * z  # fresh lens, a little salt from the ice melt [PSU]
        deep = max(z - HALOCLINE_DEPTH, 0.0) / (40.0 - HALOCLINE_DEPTH)
        s_deep = 42.0 + (4.15 * SEAWATER_PSU - 42.0) * min(deep, 1.0) ** 0.8  # ~4x seawater at 40 m
        s_contrast = s_deep - s_fresh
        # Noise is largest in the gradient (as in the cast) and small in the mixed layers.
        gradient_weight = 0.15 + 0.85 * 4.0 * f * (1.0 - f)
        s = s_fresh + s_contrast * f + 0.35 * s_contrast * nz * gradient_weight
        s = max(s, 0.0)
        # West Lake Bonney: cold under the ice, a warm layer at the chemocline, brine below 0 degC.
        t = (0.2 + 1.3 * smoothstep(3.0, 13.5, z) - 5.6 * smoothstep(13.5, 40.0, z) +
             0.02 * nz * s_contrast * gradient_weight)
        ph = 8.1 - 1.6 * f - 0.3 * smoothstep(20.0, 40.0, z)
        orp = 330.0 - 220.0 * f - 120.0 * smoothstep(18.0, 30.0, z)  # [mV], anoxic brine
        chl = 0.15 + 1.8 * math.exp(-((z - 13.0) / 2.2) ** 2)  # [ug/L] deep chlorophyll maximum
        turb = 0.3 + 1.2 * f + 0.8 * math.exp(-((z - 12.5) / 1.2) ** 2)  # [NTU]
        cdom = 2.0 + 20.0 * f + 15.0 * smoothstep(15.0, 40.0, z)  # [ppb QSE]
        par = 18.0 * math.exp(-0.12 * max(z - 3.2, 0.0))  # [umol photons / m^2 / s] under 3 m ice
        p_dbar = z * 1.02  # rough, for the conductivity only
        c = conductivity_from_salinity(s, t, p_dbar)
        rows.append((z, t, s, c, ph, orp, chl, turb, cdom, par))
    with open(path, "w") as f:
        f.write("# West-Lake-Bonney-like water column, generated by "
                "src/endurance_sim/scripts/generate_lake.py\n")
        f.write("# halocline shape and noise from a real SBE 9 cast: halocline centre %.1f dbar, "
                "salinity jump %.3f PSU (mapped to %.1f m here)\n" % (pc, jump, HALOCLINE_DEPTH))
        f.write("depth_m,temperature_C,salinity_PSU,conductivity_S_m,ph,orp_mV,chlorophyll_ug_L,"
                "turbidity_NTU,cdom_ppb,par_umol_m2_s\n")
        for r in rows:
            f.write("%.1f,%.4f,%.4f,%.5f,%.3f,%.1f,%.3f,%.3f,%.2f,%.4f\n" % r)
    return len(rows)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cnv", default=os.path.join(PKG, "data", "small.cnv.bz2"))
    ap.add_argument("--out-dir", default=os.path.join(PKG, "..", "..", "config", "lake"))
    args = ap.parse_args()
    os.makedirs(args.out_dir, exist_ok=True)
    cast = read_cnv(args.cnv)
    ncols, nrows = write_grid(os.path.join(args.out_dir, "west_lake_bonney_bathymetry.asc"))
    n = write_profiles(os.path.join(args.out_dir, "west_lake_bonney_water.csv"), cast)
    print("grid %d x %d, profile %d rows, cast %d bins" % (ncols, nrows, n, len(cast)))


if __name__ == "__main__":
    main()
