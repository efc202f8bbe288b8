#!/usr/bin/env python3
"""Skid loss of one fixed curve sampled at 10, 100 and 1000 nodes under per-node carve rules
(src/ski/README.md, Carve model, Discretisation): the curve of
tests/ski/turn_carve_test.cpp (curvature kc + (kmax - kc) sin^2(pi s / S) over S = 12 m, a 3 m
straight before and after, kc = 1/15 1/m, kmax = 0.2 1/m, skid_mu 0.35), re-implemented here
in plain Python, and four ways of turning a node's deflection into skid:

  menger  the engine's: carving allowance kc * delta / kappa_Menger (the node's Menger cell)
  half    kc * (|AB| + |BC|) / 2 (the polyline's half-arms)
  min     kc * min(|AB|, |BC|)
  segment the Menger curvature of every node, linear along each segment, (kappa - kc)+
          integrated exactly (a rule that needs the previous node's curvature)

Prints the relative error of each against skid_mu (kmax - kc) S / 2, in percent; then the
engine's rule on the smooth curve of the same test (a clothoid of CLOTHOID m into an arc at kc of
ARC m, the skid, the arc, the clothoid, sampled at one spacing S / n). Figures only.
"""
import math

KC, KMAX, S, TH0, MUS = 1 / 15, 0.2, 12.0, -0.8, 0.35


def integrate(kappa, length, cells, sub, pre):
    """The curve of curvature kappa(s) over `length`, a node every length / cells (positions by
    the midpoint rule, `sub` steps a cell), with straights of `pre` m before and after."""
    ds = length / (cells * sub)
    px = py = s = 0.0
    th = TH0
    x, y = [-pre * math.sin(TH0), 0.0], [-pre * math.cos(TH0), 0.0]
    for _ in range(cells):
        for _ in range(sub):
            k = kappa(s + ds / 2)
            thm = th + k * ds / 2
            px += math.sin(thm) * ds
            py += math.cos(thm) * ds
            th += k * ds
            s += ds
        x.append(px)
        y.append(py)
    x.append(px + pre * math.sin(th))
    y.append(py + pre * math.cos(th))
    return x, y


def curve(n, pre=3.0):
    return integrate(lambda s: KC + (KMAX - KC) * math.sin(math.pi * s / S) ** 2, S, n,
                     200000 // n, pre)


def node(x, y, r):
    d0 = (x[r] - x[r - 1], y[r] - y[r - 1])
    d1 = (x[r + 1] - x[r], y[r + 1] - y[r])
    l0, l1 = math.hypot(*d0), math.hypot(*d1)
    sn = (d0[0] * d1[1] - d0[1] * d1[0]) / (l0 * l1)
    cs = (d0[0] * d1[0] + d0[1] * d1[1]) / (l0 * l1)
    delta = 2 * math.atan(abs(sn) / (1 + cs))
    chord = math.hypot(x[r + 1] - x[r - 1], y[r + 1] - y[r - 1])
    return delta, 2 * abs(sn) / chord, l0, l1


def loss(x, y, rule):
    if rule == "segment":
        ks = [0.0] + [node(x, y, r)[1] for r in range(1, len(x) - 1)] + [0.0]
        tot = 0.0
        for r in range(len(x) - 1):
            l = math.hypot(x[r + 1] - x[r], y[r + 1] - y[r])
            a, b = ks[r] - KC, ks[r + 1] - KC
            if a >= 0 and b >= 0:
                tot += l * (a + b) / 2
            elif a > 0:
                tot += l * a * a / (a - b) / 2
            elif b > 0:
                tot += l * b * b / (b - a) / 2
        return MUS * tot
    tot = 0.0
    for r in range(1, len(x) - 1):
        delta, kappa, l0, l1 = node(x, y, r)
        cell = {"menger": delta / kappa if kappa > 0 else 0.0, "half": (l0 + l1) / 2,
                "min": min(l0, l1)}[rule]
        tot += MUS * max(delta - KC * cell, 0.0)
    return tot


exact = MUS * (KMAX - KC) * S / 2
curves = {n: curve(n) for n in (10, 100, 1000)}
print("rule      error % at 10 / 100 / 1000 nodes")
for rule in ("menger", "half", "min", "segment"):
    print(f"{rule:8s}", " ".join(f"{100 * (loss(*curves[n], rule) / exact - 1):+.5f}"
                                 for n in (10, 100, 1000)))


def smooth_curve(n, clothoid, arc, pre=3.0):
    """The smooth curve, cells of about S / n, positions by the midpoint rule."""
    length = 2 * clothoid + 2 * arc + S
    m = round(length / (S / n))

    def kappa(s):
        if s < clothoid:
            return KC * s / clothoid
        s -= clothoid
        if s < arc:
            return KC
        s -= arc
        if s < S:
            return KC + (KMAX - KC) * math.sin(math.pi * s / S) ** 2
        s -= S
        if s < arc:
            return KC
        s -= arc
        return KC * max(0.0, 1 - s / clothoid)

    return integrate(kappa, length, m, max(1, 400000 // m), pre)


print("smooth curve (clothoid m, arc m): menger error % at 10 / 100 / 1000 nodes")
for clothoid, arc in ((6.0, 2.4), (5.5, 1.7), (6.0, 0.0)):
    print(f"{clothoid:4.1f} {arc:4.1f}", " ".join(
        f"{100 * (loss(*smooth_curve(n, clothoid, arc), 'menger') / exact - 1):+.5f}"
        for n in (10, 100, 1000)))
