#!/usr/bin/env python3
"""Writes the IGC defect fixtures of tests/xc_input/, each named after its defect.

The fixtures are committed; this script documents how they were made and remakes them
byte for byte (python3 tests/xc_input/make_fixtures.py). A base flight: 40 s standing on launch,
a glide east at 10 m/s sinking 1 m/s, 60 s standing at the landing; each fixture bends it.
"""
import math
import os

OUT = os.path.dirname(os.path.abspath(__file__))
R_KM = 6371.0


def b(t, lat, lon, p_alt, g_alt, valid="A", ext=""):
    """One B record; t in seconds of the day; altitudes may be negative."""
    t %= 86400
    hh, mm, ss = t // 3600, t // 60 % 60, t % 60

    def coord(v, width, pos, neg):
        hemi = pos if v >= 0 else neg
        v = abs(v)
        deg = int(v)
        mmm = int(round((v - deg) * 60000))
        if mmm >= 60000:
            deg, mmm = deg + 1, mmm - 60000
        return f"{deg:0{width}d}{mmm:05d}{hemi}"

    def alt(a):
        a = int(round(a))
        return f"-{-a:04d}" if a < 0 else f"{a:05d}"

    return (f"B{hh:02d}{mm:02d}{ss:02d}{coord(lat, 2, 'N', 'S')}{coord(lon, 3, 'E', 'W')}"
            f"{valid}{alt(p_alt)}{alt(g_alt)}{ext}")


def move(lat, lon, east_m, north_m):
    return (lat + north_m / 1000 / R_KM * 180 / math.pi,
            lon + east_m / 1000 / R_KM * 180 / math.pi / math.cos(math.radians(lat)))


def track(t0=36000, lat=46.0, lon=8.0, alt=1500.0, still0=40, glide=300, still1=60,
          speed=10.0, sink=1.0):
    """(t, lat, lon, alt) samples at 1 Hz: still, gliding east, still."""
    pts = []
    t = t0
    for _ in range(still0):
        pts.append((t, lat, lon, alt))
        t += 1
    for _ in range(glide):
        lat, lon = move(lat, lon, speed, 0)
        alt -= sink
        pts.append((t, lat, lon, alt))
        t += 1
    for _ in range(still1):
        pts.append((t, lat, lon, alt))
        t += 1
    return pts


HEADER = ["AXXX001 optiline fixture", "HFDTE160722", "HFPLTPILOTINCHARGE:Test Pilot",
          "HFGTYGLIDERTYPE:Test Glider", "HFGIDGLIDERID:D-1234"]


def brecs(pts, **kw):
    return [b(t, la, lo, a, a + 50, **kw) for (t, la, lo, a) in pts]


def write(name, lines, eol="\r\n", raw=None):
    path = os.path.join(OUT, name)
    data = raw if raw is not None else (eol.join(lines) + eol).encode("latin-1")
    with open(path, "wb") as f:
        f.write(data)


def main():
    os.makedirs(OUT, exist_ok=True)
    base = track()

    # CRLF, LF and lone CR endings mixed in one file.
    lines = HEADER + brecs(base)
    eols = ["\r\n", "\n", "\r"]
    write("crlf-mixed.igc", None,
          raw="".join(l + eols[i % 3] for i, l in enumerate(lines)).encode("latin-1"))

    # Fixes from 23:58:00 over midnight into the next day.
    write("midnight-rollover.igc", HEADER + brecs(track(t0=86400 - 120)))

    # A fix 10 s back in the afternoon: dropped.
    bb = brecs(base)
    bb.insert(200, b(base[190][0], base[190][1], base[190][2], base[190][3], base[190][3] + 50))
    write("backward-jump.igc", HEADER + bb)

    # Late evening to early morning, but 300 km away: not a rollover, the morning fixes dropped.
    ev = track(t0=86400 - 600, still1=10)
    la, lo, a = ev[-1][1], ev[-1][2], ev[-1][3]
    morning = [(600 + k, la + 2.7, lo, a) for k in range(30)]
    write("false-rollover.igc", HEADER + brecs(ev + morning))

    # Every fix written three times, the copies with a moved position: the first is kept.
    bb = []
    for (t, la, lo, a) in base:
        bb.append(b(t, la, lo, a, a + 50))
        bb.append(b(t, la + 0.001, lo, a, a + 50))
        bb.append(b(t, la, lo, a, a + 50))
    write("dup-fixes.igc", HEADER + bb)

    # V (2-D / no GNSS) fixes every 25th record.
    bb = [b(t, la, lo, a, a + 50, valid="V" if i % 25 == 0 else "A")
          for i, (t, la, lo, a) in enumerate(base)]
    write("v-fixes.igc", HEADER + bb)

    # Ten 0/0 fixes before the first GNSS position, and one in flight.
    bb = [b(base[0][0] - 10 + i, 0.0, 0.0, 0, 0) for i in range(10)] + brecs(base)
    bb[150] = b(base[140][0], 0.0, 0.0, 0, 0)
    write("zero-zero.igc", HEADER + bb)

    # A one-fix spike 50 km north at fix 150 and a 3-fix spike 20 km south at fixes 250-252.
    bb = brecs(base)
    t, la, lo, a = base[150]
    bb[150] = b(t, la + 0.45, lo, a, a + 50)
    for k in range(250, 253):
        t, la, lo, a = base[k]
        bb[k] = b(t, la - 0.18, lo, a, a + 50)
    write("spike.igc", HEADER + bb)

    # I record with FXA, SIU, LAD, LOD: two extra decimals of minutes for lat and lon.
    ext_header = HEADER + ["I043638FXA3940SIU4142LAD4344LOD"]
    bb = []
    for i, (t, la, lo, a) in enumerate(base):
        rec = b(t, la, lo, a, a + 50)
        bb.append(rec + f"{(i % 50):03d}{(i % 12):02d}{(i * 7) % 100:02d}{(i * 3) % 100:02d}")
    write("lad-lod.igc", ext_header + bb)

    # Below sea level (the Dead Sea): altitudes written -0123.
    write("negative-alt.igc",
          HEADER + brecs(track(lat=31.5, lon=35.4, alt=-100.0, sink=0.3, speed=8.0)))

    # Two flights 10 minutes apart; the second goes farther (the default).
    first = track(glide=200)
    t_end = first[-1][0] + 600
    la, lo, a = first[-1][1], first[-1][2], first[-1][3]
    second = track(t0=t_end, lat=la, lon=lo, alt=a + 2000, glide=600)
    gap = [(first[-1][0] + k, la, lo, a) for k in range(1, 600)]
    write("two-flights.igc", HEADER + brecs(first + gap + second))

    # Headers only.
    write("no-b-records.igc", HEADER + ["LXXX no fixes were recorded"])

    # Four usable fixes.
    write("too-few-fixes.igc", HEADER + brecs(base[:4]) + [b(base[4][0], 0, 0, 0, 0, valid="V")])

    # Pilot and glider in Windows-1252 (ü = 0xFC, é = 0xE9, € = 0x80, Š = 0x8A).
    hdr = ["AXXX001 optiline fixture", "HFDTEDATE:160722,02", "HFPLTPILOTINCHARGE:J\xfcrgen M\xfcller",
           "HFGTYGLIDERTYPE:Ozone \x8aiva \x80 \xe9dition", "HFCIDCOMPETITIONID:<b>42</b>"]
    write("windows-1252-header.igc", hdr + brecs(base))

    # Unknown records and over-long lines among the fixes.
    bb = brecs(base)
    bb.insert(5, "XUNKNOWN RECORD")
    bb.insert(9, "b1000104600000N00800000EA0150001550")
    bb.insert(20, "L" + "x" * 2000)
    bb.insert(30, bb[29] + "9" * 1200)
    write("unknown-records.igc", HEADER + bb)

    # Not an IGC file: JSON and binary content under an .igc name.
    write("not-igc-json.igc", None, raw=b'{"type": "FeatureCollection", "features": []}\n')
    write("binary.igc", None, raw=bytes(range(256)) * 4)

    # G record lines: reported present but never verified.
    write("g-record.igc", HEADER + brecs(base) + ["G1234567890ABCDEF", "G0FEDCBA987654321"])

    # Hike and fly: 15 minutes walking uphill at 1.2 m/s and 0.15 m/s, then the glide.
    hike = []
    t, la, lo, a = 35000, 46.0, 7.95, 1365.0
    for _ in range(900):
        la, lo = move(la, lo, 1.2, 0.3)
        a += 0.15
        hike.append((t, la, lo, a))
        t += 1
    write("hike-and-fly.igc", HEADER + brecs(hike + track(t0=t, lat=la, lon=lo, alt=a)))

    # Top landing: glide, 5 minutes standing on a hill, second glide.
    g1 = track(still1=300, glide=240)
    la, lo, a = g1[-1][1], g1[-1][2], g1[-1][3]
    g2 = track(t0=g1[-1][0] + 1, lat=la, lon=lo, alt=a, still0=5, glide=400)
    write("top-landing.igc", HEADER + brecs(g1 + g2))

    # A flight, then a 20-minute car ride at 20 m/s on the level road home.
    fl = track(glide=400, still1=120)
    la, lo, a = fl[-1][1], fl[-1][2], fl[-1][3]
    car = []
    t = fl[-1][0] + 1
    for k in range(1200):
        la, lo = move(la, lo, 20 * math.cos(k / 300), 20 * math.sin(k / 300))
        car.append((t, la, lo, a + (k % 3 == 0)))
        t += 1
    car += [(t + k, la, lo, a) for k in range(60)]
    write("car-ride.igc", HEADER + brecs(fl + car))

    # Signal lost for 10 minutes in flight.
    g = track(glide=900, sink=0.5)
    write("signal-loss.igc", HEADER + brecs(g[:400] + g[700:]))

    # The first two fixes are a stale position 300 km away (the logger's last flight).
    bb = [b(base[0][0] - 2, 44.0, 5.0, 900, 950), b(base[0][0] - 1, 44.0, 5.0, 900, 950)]
    write("stale-first-fixes.igc", HEADER + bb + brecs(base))


if __name__ == "__main__":
    main()
