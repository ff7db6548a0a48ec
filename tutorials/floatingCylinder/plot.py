#!/usr/bin/env python3
"""The sinking cylinder (relative density 1.2, released half immersed): the vertical
displacement and velocity of its centre of every variant run against the two numerical
references, Fekken (2004) and Moyo & Greenhow (2000), and the band between them.

Writes floatingCylinder.png (displacement and V = v/sqrt(gR) against T = t sqrt(g/R)) and
floatingCylinder-snapshots.png (the particles of the first variant found at T = 0, 2, 4, 6),
and prints the figures of merit as a Markdown table (the same definitions as
tests/regression/FloatingCylinderTest.cpp):

- the band: at each T, from the lower to the higher of the two references' displacements
  (linear between their rows; before T = 0.5, where the Moyo & Greenhow series starts, the
  Fekken series alone), widened by 5 % of R on either side;
- the criterion: the simulated displacement within the widened band at every simulated step
  with 0 < T <= 6; "outside by" is the largest distance outside it;
- the initial acceleration: the mean over the first 0.1 s, v(0.1 s) / 0.1 s, against
  (rho_b - rho_w/2) / (rho_b + rho_w/2) g = 0.412 g, the half-immersed cylinder with the added
  mass of impulsive motion, rho_w pi R^2 / 2.
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("MPS_PROJECT_DIR", "../.."), "bin", "tools"))
import mpspost  # noqa: E402

R = 1.0                    # the cylinder's radius [m]
g = 9.81
centre0 = 14.0             # its centre at rest, on the still-water level [m]
rhoBody, rhoWater = 1200.0, 1000.0
tScale = np.sqrt(g / R)    # T = t sqrt(g/R)
vScale = np.sqrt(g * R)    # V = v / sqrt(gR)
criterionEnd = 6.0         # the criterion holds up to T = 6
widening = 0.05 * R        # the band widened by 5 % of R
checkTimes = (2.0, 4.0, 6.0)
a0Theory = (rhoBody - rhoWater / 2) / (rhoBody + rhoWater / 2)   # / g

variants = [v for v in ("enhanced", "improved", "original", "fine")
            if os.path.isfile(os.path.join(v, "log.mpsFoam"))]
colours = {"enhanced": "tab:olive", "improved": "tab:blue", "original": "tab:red",
           "fine": "tab:purple"}
labels = {"enhanced": "enhanced preset", "improved": "improved MPS", "original": "original MPS",
          "fine": "enhanced preset, L0 = 0.025 m"}

def bodyState(case):
    """The cylinder's centre and velocity at every step of the run, from the function object
    sixDoFRigidBodyState (postProcessing/cylinderState/<start>/cylinder.dat: Time x y z roll
    pitch yaw Ux Uy Uz ...); a restart's rows (a later start directory) replace the rows from
    its start on. Returns t, y, vy (numpy arrays)."""
    root = os.path.join(case, "postProcessing", "cylinderState")
    starts = sorted(os.listdir(root), key=float) if os.path.isdir(root) else []
    rows = []
    for start in starts:
        table = np.loadtxt(os.path.join(root, start, "cylinder.dat"), comments="#", ndmin=2)
        if not len(table):
            continue
        rows = [r for r in rows if r[0] < table[0, 0]] + [(r[0], r[2], r[8]) for r in table]
    rows = [(0.0, centre0, 0.0)] + [r for r in rows if r[0] > 0]
    table = np.array(rows)
    return table[:, 0], table[:, 1], table[:, 2]


def reference(name, quantity):
    """One reference series, (T, value), from reference/<name>_sinking_cylinder_<quantity>.csv."""
    columns = mpspost.readCsv(os.path.join("reference", f"{name}_sinking_cylinder_{quantity}.csv"))
    keys = list(columns)
    return columns[keys[0]], columns[keys[1]]


fekkenD = reference("fekken_2004", "displacement")
moyoD = reference("moyo_greenhow_2000", "displacement")
fekkenV, moyoV = reference("fekken_2004", "velocity"), reference("moyo_greenhow_2000", "velocity")


def band(T):
    """The lower and upper reference displacement at T (not widened)."""
    f = np.interp(T, *fekkenD)
    m = np.where(T >= moyoD[0][0], np.interp(T, *moyoD), f)
    return np.minimum(f, m), np.maximum(f, m)


def outsideBand(T, d):
    """The largest distance of d outside the widened band over 0 < T <= criterionEnd [m], and
    the T where it is; the first T outside the band (None: never)."""
    inside = (T > 0) & (T <= criterionEnd + 1e-9)
    lo, hi = band(T[inside])
    beyond = np.maximum(0.0, np.maximum(lo - widening - d[inside], d[inside] - hi - widening))
    k = int(np.argmax(beyond))
    first = T[inside][np.argmax(beyond > 0)] if beyond.max() > 0 else None
    return beyond[k], T[inside][k], first


results = {}
for v in variants:
    t, y, vy = bodyState(v)
    T, d, V = t * tScale, y - centre0, vy / vScale
    a0 = -np.interp(0.1, t, vy) / 0.1 / g
    results[v] = dict(T=T, d=d, V=V, a0=a0, reached=T[-1], outside=outsideBand(T, d))

fig, axes = plt.subplots(1, 2, figsize=(13, 5))
Tgrid = np.linspace(0, 8, 801)
lo, hi = band(Tgrid)
ax = axes[0]
ax.fill_between(Tgrid, lo, hi, color="0.85", label="between the references")
ax.fill_between(Tgrid, lo - widening, hi + widening, color="0.93", zorder=0,
                label="the band widened by 5 % of R")
ax.plot(*fekkenD, "k-", lw=1.3, label="Fekken (2004)")
ax.plot(*moyoD, "k--", lw=1.3, label="Moyo & Greenhow (2000)")
for v in variants:
    r = results[v]
    ax.plot(r["T"], r["d"], color=colours[v], lw=1.2, label=labels[v])
ax.axvline(criterionEnd, color="0.6", lw=0.6, ls=":")
ax.set_xlim(0, 8)
ax.set_xlabel("T = t sqrt(g/R)")
ax.set_ylabel("displacement of the centre / R")
ax.set_title("vertical displacement")
ax.grid(alpha=0.3)
ax.legend(fontsize=8, loc="lower left")
ax = axes[1]
fv, mv = np.interp(Tgrid, *fekkenV), np.interp(Tgrid, *moyoV)
ax.fill_between(Tgrid, np.minimum(fv, mv), np.maximum(fv, mv), color="0.85",
                label="between the references")
ax.plot(*fekkenV, "k-", lw=1.3, label="Fekken (2004)")
ax.plot(*moyoV, "k--", lw=1.3, label="Moyo & Greenhow (2000)")
for v in variants:
    r = results[v]
    ax.plot(r["T"], r["V"], color=colours[v], lw=1.0, label=labels[v])
ax.plot([0, 1], [0, -a0Theory], color="0.4", lw=0.8, ls="-.",
        label=f"initial acceleration {a0Theory:.3f} g")
ax.set_xlim(0, 8)
ax.set_xlabel("T = t sqrt(g/R)")
ax.set_ylabel("V = v / sqrt(gR)")
ax.set_title("vertical velocity")
ax.grid(alpha=0.3)
ax.legend(fontsize=8, loc="upper right")
fig.suptitle("Sinking cylinder, relative density 1.2, released half immersed (R = 1 m)")
fig.tight_layout()
fig.savefig("floatingCylinder.png", dpi=110)
plt.close(fig)

if variants:
    shots = [T / tScale for T in (0.0, 2.0, 4.0, 6.0)]
    mpspost.plotSnapshots(variants[0], shots, (-5, 5), (6, 16.5), 1.0e5,
                          f"{labels[variants[0]]}: the written times nearest T = 0, 2, 4, 6",
                          "floatingCylinder-snapshots.png", (2, 2))


def at(r, Tk, key="d"):
    return np.interp(Tk, r["T"], r[key]) if r["reached"] >= Tk - 1e-6 else np.nan


def verdict(r):
    """The criterion's outcome: passes, or how far outside the band, where and from when."""
    beyond, where, first = r["outside"]
    short = r["reached"] < criterionEnd - 1e-6
    if beyond == 0:
        return f"run stopped at T = {r['reached']:.2f}, inside to there" if short else "0 (passes)"
    return (f"{beyond:.3f} at T = {where:.2f} (fails; outside from T = {first:.2f}"
            + (f"; run stopped at T = {r['reached']:.2f})" if short else ")"))


def row(f):
    return " | ".join(f(results[v]) for v in variants)


print("| quantity | Fekken | Moyo & Greenhow | " + " | ".join(labels[v] for v in variants) + " |")
print("|---|---|---|" + "---|" * len(variants))
for Tk in checkTimes:
    f, m = np.interp(Tk, *fekkenD), np.interp(Tk, *moyoD)
    print(f"| displacement / R at T = {Tk:g} | {f:.3f} | {m:.3f} | "
          + row(lambda r: "not reached" if np.isnan(at(r, Tk)) else
                f"{at(r, Tk):.3f} ({at(r, Tk) - f:+.3f} / {at(r, Tk) - m:+.3f})") + " |")
for Tk in checkTimes:
    f, m = np.interp(Tk, *fekkenV), np.interp(Tk, *moyoV)
    print(f"| V at T = {Tk:g} | {f:.3f} | {m:.3f} | "
          + row(lambda r: "not reached" if np.isnan(at(r, Tk)) else f"{at(r, Tk, 'V'):.3f}") + " |")
print(f"| displacement outside the band +- 0.05 R, 0 < T <= 6 [m] | | | "
      + row(lambda r: verdict(r)) + " |")
print(f"| mean acceleration over the first 0.1 s / g (theory {a0Theory:.3f}) | "
      f"{-(np.interp(0.1 * tScale, *fekkenV) - fekkenV[1][0]) / (0.1 * tScale):.3f} | "
      f"{-(np.interp(0.1 * tScale, *moyoV) - moyoV[1][0]) / (0.1 * tScale):.3f} | "
      + row(lambda r: f"{r['a0']:.3f}") + " |")
print()
print("(displacements: the variant's value, then its difference from Fekken / from Moyo & "
      "Greenhow)")
