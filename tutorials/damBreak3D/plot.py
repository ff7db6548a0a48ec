#!/usr/bin/env python3
"""SPHERIC test 2, the 3-D dam break with a box of Kleefsman et al. 2005 (MARIN): water heights
H1..H4, box pressures P1, P3, P5, P7 (raw and averaged over 10 ms) and snapshots at t = 0.4 and
0.56 s (the spec's Figs. 2 and 3), against the experiment. Writes waterHeight.png,
pressure.png, snapshots-<variant>.png and prints the figures of merit of the issue (the
validation test's numbers, computed the same way).
    plot.py [variant ...]     (default: the variant directories found: default, specSpacing)"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("MPS_PROJECT_DIR", "../.."), "bin", "tools"))
import mpspost  # noqa: E402

variants = sys.argv[1:] or [v for v in ("default", "specSpacing") if os.path.isdir(v)]
colours = {"default": "tab:blue", "specSpacing": "tab:red"}
labels = {"default": "libMPS, L0 = 0.55/20 m", "specSpacing": "libMPS, L0 = 0.55/30 m"}
experiment = mpspost.readCsv(os.path.join("experiment", "kleefsman_2005_spheric2_exp.csv"))
tExp = experiment["t"]
# the experiment's gauge columns renamed by position (the CSV's header note)
gaugeColumns = {"H1": "H1_x0.496", "H2": "H2_x0.992", "H3": "H3_x1.488", "H4": "H4_x2.638"}


def post(case, name, file):
    return mpspost.readTable(os.path.join(case, "postProcessing", name, "0", file))


def movingAverage(t, values, width=0.01):
    """Centred moving average over a window of width seconds (the issue's 10 ms)."""
    out = np.empty_like(values)
    lo = hi = 0
    total = 0.0
    for k in range(len(values)):
        while hi < len(values) and t[hi] <= t[k] + width / 2:
            total += values[hi]
            hi += 1
        while t[lo] < t[k] - width / 2:
            total -= values[lo]
            lo += 1
        out[k] = total / (hi - lo)
    return out


def firstRise(t, p, threshold=1000.0):
    """The first time the 10-ms average exceeds threshold (nan if never)."""
    above = np.nonzero(movingAverage(t, p) > threshold)[0]
    return t[above[0]] if len(above) else float("nan")


def windowMean(t, p, lo, hi):
    mask = (t >= lo) & (t <= hi)
    return p[mask].mean() if mask.any() else float("nan")


def rms(t, h, tRef, hRef, lo=0.0, hi=6.0):
    """RMS of h - hRef over [lo, hi], hRef interpolated to the simulation's times."""
    mask = (t >= lo) & (t <= hi)
    return float(np.sqrt(np.mean((h[mask] - np.interp(t[mask], tRef, hRef)) ** 2)))


def sensors(case):
    """t and P1..P8 of a run (the pressureSensor outputs on the box's front and top)."""
    front, top = post(case, "boxFront", "p"), post(case, "boxTop", "p")
    n = min(len(front), len(top))
    return front[:n, 0], np.hstack([front[:n, 1:5], top[:n, 1:5]])


def finish(fig, axes, title, filename, legendSize, legendColumns=1):
    """A figure of stacked panels over 0-6 s: legend and title on the top one, saved."""
    axes[0].legend(fontsize=legendSize, ncol=legendColumns)
    axes[0].set_title(title, fontsize=9)
    axes[-1].set_xlabel("t [s]")
    axes[-1].set_xlim(0, 6)
    fig.tight_layout()
    fig.savefig(filename, dpi=110)
    plt.close(fig)


summary = []
runs = {}
for v in variants:
    try:
        runs[v] = {"p": sensors(v), "h": post(v, "waterHeight", "waterHeight.dat")}
    except (OSError, ValueError) as error:
        print(f"{v}: no results ({error})")

# water heights
fig, axes = plt.subplots(4, 1, figsize=(8, 10), sharex=True)
for k, (gauge, ax) in enumerate(zip(("H1", "H2", "H3", "H4"), axes)):
    ax.plot(tExp, experiment[gaugeColumns[gauge]], "k", lw=0.8, label="experiment (Kleefsman et al. 2005)")
    for v, run in runs.items():
        h = run["h"]
        ax.plot(h[:, 0], h[:, k + 1], color=colours.get(v), lw=0.9, label=labels.get(v, v))
        summary.append(f"{v}: {gauge} RMS difference over 0-6 s "
                       f"{rms(h[:, 0], h[:, k + 1], tExp, experiment[gaugeColumns[gauge]]):.4f} m")
    ax.set_ylabel(f"{gauge} [m]")
    ax.set_ylim(0, 0.7 if gauge == "H4" else 0.5)
    ax.grid(alpha=0.3)
finish(fig, axes, "Water heights: H1..H3 between the box and the water (x = 0.496, 0.992, "
       "1.488 m), H4 in the reservoir (2.638 m)", "waterHeight.png", legendSize=8)

# pressures: raw and 10-ms averages
fig, axes = plt.subplots(4, 1, figsize=(8, 10), sharex=True)
for ax, k in zip(axes, (0, 2, 4, 6)):
    name = f"P{k + 1}"
    ax.plot(tExp, experiment[name], color="0.7", lw=0.5, label="experiment, raw")
    ax.plot(tExp, movingAverage(tExp, experiment[name]), "k", lw=0.9, label="experiment, 10 ms average")
    for v, run in runs.items():
        t, P = run["p"]
        ax.plot(t, P[:, k], color=colours.get(v), lw=0.4, alpha=0.4, label=labels.get(v, v) + ", raw")
        ax.plot(t, movingAverage(t, P[:, k]), color=colours.get(v), lw=1.0,
                label=labels.get(v, v) + ", 10 ms average")
    ax.set_ylabel(f"{name} [Pa]")
    ax.set_ylim(-2000, 12000 if k < 4 else 6000)
    ax.grid(alpha=0.3)
finish(fig, axes, "Box pressures: P1, P3 on its face towards the water (z = 0.021, 0.101 m), "
       "P5, P7 on its top", "pressure.png", legendSize=7, legendColumns=2)

riseExp = firstRise(tExp, experiment["P1"])
meanExp = windowMean(tExp, experiment["P1"], 0.6, 1.2)
summary.append(f"experiment: P1 first rise (10 ms average above 1 kPa) at {riseExp:.3f} s, "
               f"mean over 0.6-1.2 s {meanExp:.0f} Pa")
for v, run in runs.items():
    t, P = run["p"]
    rise, mean = firstRise(t, P[:, 0]), windowMean(t, P[:, 0], 0.6, 1.2)
    summary.append(f"{v}: P1 first rise at {rise:.3f} s ({rise - riseExp:+.3f} s), mean over "
                   f"0.6-1.2 s {mean:.0f} Pa ({100 * (mean / meanExp - 1):+.0f} %)")
    for k in (2, 4, 6):
        summary.append(f"{v}: P{k + 1} mean over 0.6-1.2 s {windowMean(t, P[:, k], 0.6, 1.2):.0f} Pa "
                       f"(experiment {windowMean(tExp, experiment[f'P{k + 1}'], 0.6, 1.2):.0f} Pa)")


def snapshots(case, shots, filename):
    """Fluid particles seen from above-front (the spec's Figs. 2 and 3) and from the side,
    coloured by height; the box and the tank's floor outline drawn."""
    from mpl_toolkits.mplot3d import Axes3D  # noqa: F401  (registers the 3-D projection)

    fig = plt.figure(figsize=(12, 5.0 * len(shots)))
    last = mpspost.times(case)[-1][0]
    for row, t in enumerate(shots):
        ax = fig.add_subplot(len(shots), 1, row + 1, projection="3d", computed_zorder=False)
        if t > last + 1e-9:
            ax.set_title(f"t = {t} s: not reached (run stopped at {last:g} s)")
            continue
        name = mpspost.nearestTime(case, t)
        d = mpspost.readTime(case, name)
        r = d["position"][d["type"] == 0]
        ax.scatter(r[:, 0], r[:, 1], r[:, 2], s=0.6, c=r[:, 2], cmap="viridis", vmin=0, vmax=0.6,
                   depthshade=False, zorder=1)
        # the box's edges
        x0, x1, y0, y1, z1 = 0.6635, 0.8245, 0.2985, 0.7015, 0.161
        for xs, ys, zs in (([x0, x1, x1, x0, x0], [y0, y0, y1, y1, y0], [z1] * 5),
                           ([x0, x1, x1, x0, x0], [y0, y0, y1, y1, y0], [0] * 5)):
            ax.plot(xs, ys, zs, "r", lw=1.2, zorder=2)
        for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
            ax.plot([x, x], [y, y], [0, z1], "r", lw=1.2, zorder=2)
        ax.plot([0, 3.22, 3.22, 0, 0], [0, 0, 1, 1, 0], [0] * 5, color="0.5", lw=0.6)
        ax.set_xlim(0, 3.22)
        ax.set_ylim(0, 1)
        ax.set_zlim(0, 1)
        ax.set_box_aspect((3.22, 1, 1), zoom=1.5)
        ax.view_init(elev=30, azim=-70)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_zlabel("z [m]")
        ax.set_title(f"t = {name} s (fluid particles coloured by height z, 0 to 0.6 m; the box in red)")
    fig.subplots_adjust(left=0, right=1, bottom=0.02, top=0.96, hspace=0.05)
    fig.savefig(filename, dpi=100)
    plt.close(fig)


for v in runs:
    snapshots(v, [0.4, 0.56], f"snapshots-{v}.png")

print("\n".join(summary))
print("Wrote waterHeight.png, pressure.png, snapshots-*.png")
