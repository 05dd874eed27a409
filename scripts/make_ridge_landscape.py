#!/usr/bin/env python3
"""Writes the shipped landscape models/landscapes/ridge-*.asc (docs/landscapes.md, "The
shipped landscape") from the numbers below: no downloaded data. ESRI ASCII grids of 100 x 100
cells of 20 m over W's [0, 2000] x [0, 2000] m, no CRS (a local grid in metres).

  elevation: ground rising 5 % to the north-east, a ridge 180 m high along x + y = 2900 m
             (a Gaussian 250 m wide) and a knoll 80 m high at (600, 1450) m;
  fuel:      Scott and Burgan GR2 (102) in the valley, SH2 (142) on the ridge's lower slope
             (2300 <= x + y < 2650 m), TU1 (161) above; a road (NB1, 91) one cell wide along
             y = 1310 m from x = 0 to 1500 m with a 100 m gap at x in [900, 1000) m; a lake
             (NB8, 98) centred at (1350, 650) m with radii 160 x 100 m.

And a WindNinja-like gridded wind over it, ridge-wind-speed.asc and ridge-wind-direction.asc
(docs/landscapes.md, "Wind rasters"): 20 x 20 cells of 100 m, coarser than the landscape as
WindNinja often writes them, made from the numbers below (not WindNinja's output):

  inflow:    6 m/s 20 ft above the vegetation from 225 deg (the south-west), the ridge
             scenario's wind;
  speed:     6 m/s x (1 + 0.6 on the ridge's crest + 0.4 on the knoll's top - 0.3 in the
             ridge's lee), the crest and the knoll with the elevation's Gaussians;
  direction: the flow split around the knoll, turned by up to 25 deg away from the axis
             through it, and channelled along the valley: near the ridge's foot turned by up
             to 15 deg towards the ridge's north-west run; degrees clockwise from north, the
             direction the wind blows *from* (WindNinja's *_ang.asc).

Run from the repository root: /usr/bin/python3 scripts/make_ridge_landscape.py
"""
import math
import pathlib

N = 100       # cells per side
CELL = 20.0   # [m]


def centre(i):
    return (i + 0.5) * CELL


def elevation(x, y):
    along = (x + y) / math.sqrt(2.0)  # distance along the north-east diagonal [m]
    ridge = 180.0 * math.exp(-(((x + y) - 2900.0) / math.sqrt(2.0) / 250.0) ** 2)
    knoll = 80.0 * math.exp(-((x - 600.0) ** 2 + (y - 1450.0) ** 2) / 150.0 ** 2)
    return 600.0 + 0.05 * along + ridge + knoll


def fuel(x, y):
    if ((x - 1350.0) / 160.0) ** 2 + ((y - 650.0) / 100.0) ** 2 <= 1.0:
        return 98
    if 1300.0 <= y < 1320.0 and x < 1500.0 and not (900.0 <= x < 1000.0):
        return 91
    s = x + y
    if s >= 2650.0:
        return 161
    if s >= 2300.0:
        return 142
    return 102


WIND_N = 20        # wind cells per side
WIND_CELL = 100.0  # [m]
WIND_MPS = 6.0     # the inflow 20 ft above the vegetation [m/s]
WIND_FROM = 225.0  # [deg] clockwise from north, the direction it blows from


def across_ridge(x, y):
    """Signed distance from the ridge's crest line x + y = 2900 m, positive in its lee [m]."""
    return ((x + y) - 2900.0) / math.sqrt(2.0)


def wind_speed(x, y):
    crest = math.exp(-(across_ridge(x, y) / 250.0) ** 2)
    top = math.exp(-((x - 600.0) ** 2 + (y - 1450.0) ** 2) / 150.0 ** 2)
    lee = 1.0 - crest if across_ridge(x, y) > 0.0 else 0.0
    return WIND_MPS * (1.0 + 0.6 * crest + 0.4 * top - 0.3 * lee)


def wind_from(x, y):
    # Around the knoll: the offset across the inflow through its top (positive to the
    # south-east) turns the wind away from that axis, clockwise on the south-east side.
    offset = ((x - 600.0) - (y - 1450.0)) / math.sqrt(2.0)
    near = math.exp(-((x - 600.0) ** 2 + (y - 1450.0) ** 2) / (2.0 * 220.0 ** 2))
    split = 25.0 * math.tanh(offset / 150.0) * near
    # Along the valley: in front of the ridge (its foot 300 to 700 m before the crest) the
    # flow turns towards the ridge's north-west run, counter-clockwise.
    foot = math.exp(-((across_ridge(x, y) + 500.0) / 200.0) ** 2)
    return (WIND_FROM + split - 15.0 * foot) % 360.0


def write(path, value, fmt, n=N, cell=CELL):
    lines = [f"ncols {n}", f"nrows {n}", "xllcorner 0", "yllcorner 0", f"cellsize {cell:g}",
             "NODATA_value -9999"]
    for row in range(n):  # the first text row is the northern one
        iy = n - 1 - row
        lines.append(" ".join(fmt(value((ix + 0.5) * cell, (iy + 0.5) * cell)) for ix in range(n)))
    pathlib.Path(path).write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    out = pathlib.Path("models/landscapes")
    out.mkdir(parents=True, exist_ok=True)
    write(out / "ridge-elevation.asc", elevation, lambda z: f"{z:.1f}")
    write(out / "ridge-fuel.asc", fuel, lambda f: str(f))
    write(out / "ridge-wind-speed.asc", wind_speed, lambda v: f"{v:.2f}", WIND_N, WIND_CELL)
    write(out / "ridge-wind-direction.asc", wind_from, lambda d: f"{d:.1f}", WIND_N, WIND_CELL)
