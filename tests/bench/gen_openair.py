#!/usr/bin/env python3
"""Writes a seeded synthetic national OpenAir file for bench_airspace (src/xc/AIRSPACE.md).

Usage: gen_openair.py [--count 1600] [--seed 1] [-o FILE]

The airspaces lie over a France-sized box (42-51 N, 5 W-8 E) like a national file: circles
(DC), polygons (DP), polygons with DB arcs both ways, sectors (DA); classes A-G, CTR/TMA types
in the extended format's AY records, R/P/Q areas; limits GND/SFC, ft and m AMSL, FL, UNL and a
few AGL. Nothing is downloaded: the same seed writes the same bytes."""
import argparse
import math
import random


def dms(v, pos, neg, width):
    h = pos if v >= 0 else neg
    v = abs(v)
    d = int(v)
    m = int((v - d) * 60)
    s = (v - d - m / 60) * 3600
    if s >= 59.995:
        s = 0
        m += 1
    if m == 60:
        m = 0
        d += 1
    return f"{d:0{width}d}:{m:02d}:{s:05.2f} {h}"


def coord(lat, lon):
    return dms(lat, "N", "S", 2) + " " + dms(lon, "E", "W", 3)


def offset(lat, lon, az_deg, dist_km):
    """A point dist_km from (lat, lon) along az_deg on a sphere (good enough for a generator)."""
    r = 6371.0
    a = math.radians(az_deg)
    la1, lo1 = math.radians(lat), math.radians(lon)
    d = dist_km / r
    la2 = math.asin(math.sin(la1) * math.cos(d) + math.cos(la1) * math.sin(d) * math.cos(a))
    lo2 = lo1 + math.atan2(math.sin(a) * math.sin(d) * math.cos(la1),
                           math.cos(d) - math.sin(la1) * math.sin(la2))
    return math.degrees(la2), math.degrees(lo2)


def limits(rng):
    floor = rng.choice(["GND", "SFC", "1000ft AMSL", "1500 ft", "FL 65", "2500ft", "1200m MSL",
                        "500ft AGL", "FL45", "3500 ft AMSL"])
    ceiling = rng.choice(["FL 95", "FL115", "FL195", "UNL", "6500ft AMSL", "3000m", "FL 125"])
    return floor, ceiling


def airspace(rng, k, out):
    lat = rng.uniform(42.0, 51.0)
    lon = rng.uniform(-5.0, 8.0)
    kind = rng.random()
    cls = rng.choice(["A", "C", "D", "E", "G", "R", "P", "Q"])
    typ = {"D": "CTR", "C": "TMA", "R": "RESTRICTED", "P": "PROHIBITED", "Q": "DANGER"}.get(cls)
    floor, ceiling = limits(rng)
    out.append(f"AC {cls}")
    if typ and k % 2 == 0:
        out.append(f"AY {typ}")
    out.append(f"AN BENCH {k:04d} {cls}")
    if k % 3 == 0:
        out.append(f"AF {rng.uniform(118, 136):.3f}")
    out.append(f"AL {floor}")
    out.append(f"AH {ceiling}")
    if kind < 0.4:  # circle
        out.append(f"V X={coord(lat, lon)}")
        out.append(f"DC {rng.uniform(1, 15):.1f}")
    elif kind < 0.75:  # polygon
        n = rng.randint(5, 12)
        r = rng.uniform(3, 40)
        for i in range(n):
            p = offset(lat, lon, 360 * i / n + rng.uniform(-10, 10), r * rng.uniform(0.6, 1.0))
            out.append(f"DP {coord(*p)}")
    elif kind < 0.9:  # polygon with DB arcs, clockwise and anticlockwise
        r = rng.uniform(5, 25)
        a, b = offset(lat, lon, 20, r), offset(lat, lon, 160, r)
        out.append(f"DP {coord(*offset(lat, lon, 300, r * 1.3))}")
        out.append(f"V X={coord(lat, lon)}")
        out.append(f"DB {coord(*a)}, {coord(*b)}")
        c2 = offset(lat, lon, 250, r * 0.8)
        out.append(f"DP {coord(*offset(lat, lon, 200, r * 1.2))}")
        out.append("V D=-")
        out.append(f"V X={coord(*c2)}")
        out.append(f"DB {coord(*offset(c2[0], c2[1], 200, r * 0.3))}, "
                   f"{coord(*offset(c2[0], c2[1], 300, r * 0.3))}")
    else:  # sector
        out.append(f"V X={coord(lat, lon)}")
        out.append(f"DP {coord(lat, lon)}")
        a0 = rng.randint(0, 359)
        out.append(f"DA {rng.uniform(2, 12):.1f},{a0},{(a0 + rng.randint(30, 300)) % 360}")
    out.append("")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--count", type=int, default=1600)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("-o", "--output", default="-")
    args = ap.parse_args()
    rng = random.Random(args.seed)
    out = [f"* Synthetic national OpenAir file: {args.count} airspaces, seed {args.seed}",
           "* (tests/bench/gen_openair.py; not real airspace).", ""]
    for k in range(args.count):
        airspace(rng, k, out)
    text = "\n".join(out) + "\n"
    if args.output == "-":
        print(text, end="")
    else:
        with open(args.output, "w", encoding="ascii", newline="\n") as f:
            f.write(text)


if __name__ == "__main__":
    main()
