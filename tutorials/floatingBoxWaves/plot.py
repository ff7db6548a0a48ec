#!/usr/bin/env python3
"""Ren et al. 2015 floating box in regular waves: the box's surge, heave and roll of every
variant run against the measured motion, and the elevation at the two gauges upstream of it.

Writes floatingBoxWaves.png and prints the figures of merit as a Markdown table (the same
definitions as tests/regression/FloatingBoxWavesTest.cpp):

- the window: the measured record, 1.810-8.877 s; the simulated series are taken at the
  measured times (linearly interpolated between the steps);
- surge and heave: the displacement of the box's centre of mass from its position at t = 0
  (its rest position, the data's presumed reference), + towards the beach and + up;
- roll: the box's angle, + turning its top towards the beach (assumed to be the data's sign:
  DualSPHysics' rotation about +y, x along the flume, z up); libMPS's angle about +z turns
  the top towards the piston, so roll = -angle (the correlations of both signs with the
  measured roll are printed, and the correlation of roll with heave within each record,
  which does not depend on the phase lost to the drift);
- amplitude (heave, roll): half the mean of the ranges (max - min) over the consecutive
  periods T = 1.2 s from the window's start (5 periods);
- surge drift: the slope of the least-squares line through the surge in the window times the
  window's length.
"""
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

period = 1.2               # the waves' period [s]
depth = 0.4                # still water [m]
gaugeX = (1.0, 1.6)
variants = [v for v in ("enhanced", "improved", "original", "fine")
            if os.path.isfile(os.path.join(v, "log.mpsFoam"))]
colours = {"improved": "tab:blue", "enhanced": "tab:olive", "original": "tab:red",
           "fine": "tab:purple"}
labels = {"improved": "improved MPS", "enhanced": "enhanced preset", "original": "original MPS",
          "fine": "enhanced, L0 = 0.005 m"}

_number = r"([-+0-9.eE]+|-?nan|-?inf)"
_bodyLine = re.compile(r"^Floating body (\S+): centre of mass \(\s*" + r"\s+".join([_number] * 3) +
                       r"\s*\), velocity \(\s*" + r"\s+".join([_number] * 3) + r"\s*\), turned " +
                       _number + " deg about z")


def bodyState(case, body="box"):
    """The body's state at every step from the solver's log (report on): columns t, centre of
    mass x y, velocity x y, angle about z [deg]. The one place that reads the body's record:
    swap it for the body-state function object's file when there is one."""
    rows, time = [], 0.0
    with open(os.path.join(case, "log.mpsFoam")) as log:
        for line in log:
            if line.startswith("Time = "):
                time = float(line.split()[2])
                continue
            m = _bodyLine.match(line)
            if m and m.group(1) == body:
                v = [float(m.group(k)) for k in range(2, 9)]
                row = [time, v[0], v[1], v[3], v[4], v[6]]
                if rows and rows[-1][0] == time:  # a restart repeats its first time
                    rows[-1] = row
                else:
                    rows.append(row)
    return np.array(rows)


def motion(case):
    """t, surge, heave [m] (from the state at t = 0) and roll [deg, + top towards the beach]."""
    s = bodyState(case)
    return s[:, 0], s[:, 1] - s[0, 1], s[:, 2] - s[0, 2], -s[:, 5]


def gauges(case):
    """The waterHeight rows over every start time of the run."""
    rows = None
    for path in sorted(glob.glob(os.path.join(case, "postProcessing", "waterHeight", "*",
                                              "waterHeight.dat")),
                       key=lambda p: float(p.split(os.sep)[-2])):
        table = mpspost.readTable(path)
        rows = table if rows is None else np.vstack([rows[rows[:, 0] < table[0, 0]], table])
    return rows


def amplitude(t, y):
    """Half the mean range over consecutive periods from t[0] (whole periods only)."""
    ranges = []
    start = t[0]
    while start + period <= t[-1] + 1e-9:
        inside = (t >= start - 1e-9) & (t < start + period - 1e-9)
        ranges.append(y[inside].max() - y[inside].min())
        start += period
    return 0.5 * np.mean(ranges)


def drift(t, y):
    """The least-squares slope times the window's length."""
    return np.polyfit(t, y, 1)[0] * (t[-1] - t[0])


columns = mpspost.readCsv("experiment/ren_2015_floating_box_waves_motion.csv")
te = columns["t_s"]
measured = {"surge": columns["surge_m"], "heave": columns["heave_m"], "roll": columns["roll_deg"]}

fig, axes = plt.subplots(4, 1, figsize=(12, 12), sharex=True)
names = ("surge", "heave", "roll")
units = {"surge": "m", "heave": "m", "roll": "deg"}
for ax, name in zip(axes, names):
    ax.plot(te, measured[name], "ko", ms=3, label="experiment (Ren et al. 2015)")
    ax.set_ylabel(f"{name} [{units[name]}]")
    ax.grid(alpha=0.3)
table = {}
for v in variants:
    t, surge, heave, roll = motion(v)
    series = {"surge": surge, "heave": heave, "roll": roll}
    for ax, name in zip(axes, names):
        ax.plot(t, series[name], color=colours[v], lw=1, label=labels[v])
    if t[-1] < te[-1]:
        print(f"{v}: ends at {t[-1]:.3f} s, before the measured window's end ({te[-1]:.3f} s)")
        continue
    at = {name: np.interp(te, t, series[name]) for name in names}
    angle = -at["roll"]
    table[v] = {
        "heave": amplitude(te, at["heave"]), "roll": amplitude(te, at["roll"]),
        "drift": drift(te, at["surge"]), "meanHeave": at["heave"].mean(),
        "meanRoll": at["roll"].mean(),
        "corrRoll": np.corrcoef(at["roll"], measured["roll"])[0, 1],
        "corrAngle": np.corrcoef(angle, measured["roll"])[0, 1],
        "corrHeave": np.corrcoef(at["heave"], measured["heave"])[0, 1],
        "corrOwn": np.corrcoef(at["heave"], at["roll"])[0, 1],
        "end": t[-1]}
axes[0].legend(loc="upper left", fontsize=8, ncol=3)
axes[0].set_title("Floating box in regular waves (H = 0.10 m, T = 1.2 s): the box's motion "
                  "against the experiment")
ax = axes[3]
for v in variants:
    g = gauges(v)
    if g is None:
        continue
    for k, x in enumerate(gaugeX):
        ax.plot(g[:, 0], g[:, 1 + k] - depth, color=colours[v], lw=0.8,
                ls="-" if k == 0 else "--", label=f"{labels[v]}, x = {x} m")
ax.axhline(0.05, color="0.6", lw=0.6, ls=":")
ax.axhline(-0.05, color="0.6", lw=0.6, ls=":")
ax.set_ylabel("elevation [m]\n(dotted: ±H/2)")
ax.set_xlabel("t [s]")
ax.legend(loc="upper left", fontsize=8, ncol=4)
ax.grid(alpha=0.3)
ax.set_xlim(0, 9)
fig.tight_layout()
fig.savefig("floatingBoxWaves.png", dpi=110)

mHeave, mRoll, mDrift = amplitude(te, measured["heave"]), amplitude(te, measured["roll"]), \
    drift(te, measured["surge"])
print(f"Measured window {te[0]:.3f}-{te[-1]:.3f} s: heave amplitude {mHeave:.4f} m, roll "
      f"amplitude {mRoll:.2f} deg, surge drift {mDrift:.3f} m; mean heave "
      f"{measured['heave'].mean():.4f} m, mean roll {measured['roll'].mean():.2f} deg\n")
print("| quantity | criterion | measured | " + " | ".join(labels[v] for v in table) + " |")
print("|---|---|---|" + "---|" * len(table))


def row(name, criterion, measuredValue, key, fmt, tolerance=None):
    cells = []
    for v in table:
        value = table[v][key]
        cell = fmt.format(value)
        if tolerance is not None:
            ratio = value / measuredValue
            ok = abs(ratio - 1) <= tolerance
            cell = f"**{cell}** ({ratio:.2f})" if ok else f"{cell} ({ratio:.2f}, fails)"
        cells.append(cell)
    print(f"| {name} | {criterion} | {fmt.format(measuredValue) if measuredValue is not None else ''}"
          f" | " + " | ".join(cells) + " |")


row("heave amplitude [m]", "within 15 %", mHeave, "heave", "{:.4f}", 0.15)
row("roll amplitude [deg]", "within 20 %", mRoll, "roll", "{:.2f}", 0.20)
row("surge drift over the window [m]", "within 25 %", mDrift, "drift", "{:.3f}", 0.25)
row("mean heave [m]", "", measured["heave"].mean(), "meanHeave", "{:.4f}")
row("mean roll [deg]", "", measured["roll"].mean(), "meanRoll", "{:.2f}")
row("correlation with the measured heave", "", None, "corrHeave", "{:.2f}")
row("correlation with the measured roll: roll = -angle (assumed)", "", None, "corrRoll", "{:.2f}")
row("correlation with the measured roll: roll = +angle", "", None, "corrAngle", "{:.2f}")
row("correlation of roll (= -angle) with heave in the same record", "",
    np.corrcoef(measured["heave"], measured["roll"])[0, 1], "corrOwn", "{:.2f}")
