#!/usr/bin/env python3
"""CIEMito flume at rest: the probes' pressure against rho g h (deep part and ramp), the free
surface (the highest fluid particle, the flatness of the surface, the gauges WG1-WG3), the
fastest and the RMS fluid speed and the particle count at every written time; the particles
at the end, the whole flume and the crest.

Writes ciemitoFlume.png and prints a Markdown table."""
import glob
import os
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("MPS_PROJECT_DIR", "../.."), "bin", "tools"))
import mpspost  # noqa: E402

rho, g, depth, L0 = 1000.0, 9.81, 0.31, 0.01
settle = 0.5  # statistics after this time [s]
waterFrom, waterTo = 1.03, 6.045  # the piston's face, the crest's front face [m]
# the structure's profile: constant/triSurface/structure.stl cut at y = 0.2 m, moved 4 m
profile = np.array([(4.0, 0.0), (4.0, 0.02), (6.045, 0.235), (6.045, 0.5), (6.145, 0.5),
                    (6.145, 0.0)])


def series(name, file):
    """A function object's rows over every start time of the run (a restart's rows replace
    the earlier ones from its start on), and the head of its first file."""
    starts = sorted(glob.glob(os.path.join("postProcessing", name, "*", file)),
                    key=lambda p: float(p.split(os.sep)[-2]))
    rows = None
    for path in starts:
        table = mpspost.readTable(path)
        rows = table if rows is None else np.vstack([rows[rows[:, 0] < table[0, 0]], table])
    with open(starts[0]) as f:
        head = f.read(4096)
    return rows, head


def bedHeight(x):
    """The bed under x: the tank's floor, or the ramp."""
    return np.interp(x, profile[:3, 0], profile[:3, 1], left=0.0, right=np.nan)


probes, head = series("probes", "p")
locations = [tuple(float(v) for v in m) for m in
             re.findall(r"# Probe \d+ \(([-\d.e]+) ([-\d.e]+) ([-\d.e]+)\)", head)]
gauges, _ = series("waterHeight", "waterHeight.dat")
t = probes[:, 0]
after = t > settle

written = []
for value, name in mpspost.times("."):
    d = mpspost.readTime(".", name)
    fluid = d["type"] == 0
    r = d["position"][fluid]
    speed = np.linalg.norm(d["U"][fluid], axis=1)
    # the surface from piston to crest as the gauges see it: the highest fluid particle
    # within L0 of x (two columns L0 wide), every L0
    columns = np.floor((r[:, 0] - waterFrom) / L0).astype(int)
    count = int(round((waterTo - waterFrom) / L0))
    inside = (columns >= 0) & (columns < count)
    tops = np.full(count, -np.inf)
    np.maximum.at(tops, columns[inside], r[inside, 1])
    tops = np.maximum(tops[:-1], tops[1:])
    tops = tops[np.isfinite(tops)]
    written.append((value, fluid.sum(), (d["type"] == 3).sum(), speed.max(),
                    np.sqrt(np.mean(speed ** 2)), r[:, 1].max(), tops.min(), tops.std()))
written = np.array(written)

fig = plt.figure(figsize=(12, 8.5))
grid = fig.add_gridspec(3, 2, height_ratios=[0.8, 1, 1])
ax = fig.add_subplot(grid[0, :])
d = mpspost.readTime(".", mpspost.times(".")[-1][1])
walls = d["type"] != 0
fluid = d["type"] == 0
ax.scatter(d["position"][walls, 0], d["position"][walls, 1], s=0.3, c="0.55", lw=0)
ax.scatter(d["position"][fluid, 0], d["position"][fluid, 1], s=0.3, c="tab:blue", lw=0)
ax.plot(profile[:, 0], profile[:, 1], color="tab:red", lw=0.8, label="structure (STL cut)")
ax.plot([p[0] for p in locations], [p[1] for p in locations], "k^", ms=5, label="pressure probes")
ax.set_xlim(-0.1, 10.1)
ax.set_ylim(-0.05, 0.6)
ax.set_xlabel("x [m]")
ax.set_ylabel("y [m]")
ax.set_title(f"particles at t = {written[-1, 0]:g} s (walls grey, water blue): {int(written[-1, 1])} "
             f"fluid particles ({int(written[0, 1])} at t = 0), {int(written[:, 2].max())} inactive")
ax.legend(loc="upper right", fontsize=8)

ax = fig.add_subplot(grid[1, 0])
rows = []
for k, (x, y, _) in enumerate(locations):
    rhoGh = rho * g * (depth - y)
    P = probes[:, k + 1] / rhoGh
    rows.append((x, y, bedHeight(x), rhoGh, P[after].mean(), P[after].std(), P[after].min(),
                 P[after].max()))
    ax.plot(t, P, lw=0.6, label=f"x = {x:g} m, {100 * (y - bedHeight(x)):.0f} cm above the bed")
ax.axhline(1.0, color="k", ls="--", lw=1, label=r"$\rho g h$")
ax.set_xlabel("t [s]")
ax.set_ylabel(r"$p / \rho g h$")
ax.set_ylim(0.8, 1.2)
ax.legend(fontsize=7, ncol=2, loc="lower right")
ax.grid(alpha=0.3)
ax.set_title("pressure near the bed")

ax = fig.add_subplot(grid[1, 1])
ax.plot(written[:, 0], 100 * (written[:, 5] - depth), "k.-", label="highest fluid particle")
ax.plot(written[:, 0], 100 * (written[:, 6] - depth), "k.--",
        label="lowest surface point, piston to crest")
for k, x in enumerate((1.38, 2.83, 4.12)):
    ax.plot(gauges[:, 0], 100 * (gauges[:, k + 1] - depth), lw=0.6, label=f"WG{k + 1}, x = {x} m")
ax.axhline(-50 * L0, color="0.5", lw=0.8, ls=":", label="still water less L0/2")
ax.set_xlabel("t [s]")
ax.set_ylabel("height above 0.31 m [cm]")
ax.legend(fontsize=7, ncol=2)
ax.grid(alpha=0.3)
ax.set_title("free surface")

ax = fig.add_subplot(grid[2, 0])
ax.plot(written[:, 0], written[:, 3], "k.-", label="fastest fluid particle")
ax.plot(written[:, 0], written[:, 4], "b.-", label="RMS speed")
ax.axhline(0.1 * np.sqrt(g * depth), color="tab:red", lw=0.8, ls="--",
           label=r"$0.1\sqrt{g h}$")
ax.set_xlabel("t [s]")
ax.set_ylabel("speed [m/s]")
ax.legend(fontsize=8)
ax.grid(alpha=0.3)
ax.set_title("fluid speed")

ax = fig.add_subplot(grid[2, 1])
for kind, colour in ((2, "0.7"), (1, "k"), (0, "tab:blue")):
    shown = d["type"] == kind
    ax.scatter(d["position"][shown, 0], d["position"][shown, 1], s=5, c=colour, lw=0)
ax.plot(profile[:, 0], profile[:, 1], color="tab:red", lw=1)
ax.set_xlim(5.55, 6.45)
ax.set_ylim(0.15, 0.52)
ax.set_aspect("equal")
ax.set_xlabel("x [m]")
ax.set_ylabel("y [m]")
ax.set_title(f"the crest at t = {written[-1, 0]:g} s: wall black, dummy grey")

fig.suptitle("CIEMito flume at rest, improved MPS, L0 = 0.01 m")
fig.tight_layout()
fig.savefig("ciemitoFlume.png", dpi=110)

print(f"| probe x [m] | y [m] | bed [m] | rho g h [Pa] | mean p/(rho g h), t > {settle} s |"
      " std | min | max |")
print("|---|---|---|---|---|---|---|---|")
for x, y, bed, rhoGh, mean, std, low, high in rows:
    print(f"| {x:g} | {y:g} | {bed:.4f} | {rhoGh:.1f} | {mean:.4f} | {std:.4f} | {low:.3f} |"
          f" {high:.3f} |")
late = written[:, 0] > settle
print(f"\nFluid particles: {int(written[0, 1])} at t = 0, {int(written[-1, 1])} at "
      f"t = {written[-1, 0]:g} s; inactive at most {int(written[:, 2].max())}")
print(f"Fastest fluid particle: at most {written[:, 3].max():.3f} m/s "
      f"(t = {written[written[:, 3].argmax(), 0]:g} s), {written[-1, 3]:.3f} m/s at the end; "
      f"sqrt(g h) = {np.sqrt(g * depth):.3f} m/s")
print(f"RMS fluid speed: at most {written[:, 4].max():.4f} m/s, {written[-1, 4]:.4f} m/s at the end")
print(f"Highest fluid particle: {written[0, 5]:.4f} m at t = 0, at most {written[:, 5].max():.4f} m;"
      f" after {settle} s from {written[late, 5].min():.4f} to {written[late, 5].max():.4f} m")
print(f"Surface from piston to crest (the highest particle within L0, every L0): lowest at least"
      f" {written[:, 6].min():.4f} m; its standard deviation at most {1000 * written[:, 7].max():.2f} mm")
print(f"Gauges WG1-WG3 (height of the water), t > {settle} s: "
      + ", ".join(f"{gauges[gauges[:, 0] > settle, k].min():.4f}-"
                  f"{gauges[gauges[:, 0] > settle, k].max():.4f} m" for k in (1, 2, 3)))
print("\nWrote ciemitoFlume.png")
