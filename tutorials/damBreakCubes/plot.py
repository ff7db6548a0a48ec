#!/usr/bin/env python3
"""Dam break with floating cubes: the cubes' positions of every variant run against the
experiment (experiment/dambreak_floating_cubes_3d_exp.csv).

Writes damBreakCubes-oneCube.png (the single cube's centre x against time) and
damBreakCubes-threeCubes.png (the stack: the bottom and top cubes' x, the top cube's z), and
prints a Markdown table per variant with the definitions of tests/regression/DamBreakCubesTest.cpp:

- the time axis is the sheet's t - 0.245 s (the experiment's release at t = 0.245 s, the
  simulation's at 0); the measured times before the release (t - 0.245 < 0) are left out;
- the simulated position at a measured time is linear between the steps' log lines;
- the tolerance is the measured error bar |err|; where the sheet gives 0 (the top cube at
  rest), the smallest non-zero bar of the same series (the sheet's resolution there);
- "outside by" is |simulated - measured| less the tolerance, where positive.
"""
import os
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

experimentFile = os.path.join("experiment", "dambreak_floating_cubes_3d_exp.csv")
release = 0.245            # the sheet's shift: t_shifted = t - 0.245 s
variants = [v for v in ("oneCube", "improved", "fine", "threeCubes", "threeCubesImproved",
                        "fineThreeCubes")
            if os.path.isfile(os.path.join(v, "log.mpsFoam"))]
labels = {"oneCube": "enhanced preset, L0 = 0.025 m", "improved": "improved MPS, L0 = 0.025 m",
          "fine": "enhanced preset, L0 = 0.0125 m",
          "threeCubes": "enhanced preset, L0 = 0.025 m",
          "threeCubesImproved": "improved MPS, L0 = 0.025 m",
          "fineThreeCubes": "enhanced preset, L0 = 0.0125 m"}
colours = {"oneCube": "tab:blue", "improved": "tab:red", "fine": "tab:purple",
           "threeCubes": "tab:blue", "threeCubesImproved": "tab:red",
           "fineThreeCubes": "tab:purple"}
# the experiment's series: (case, series) -> (body, component of its centre)
seriesBody = {("1cube", "x_cube"): ("cube", 0), ("3cubes", "x_bottom"): ("bottom", 0),
              ("3cubes", "x_top"): ("top", 0), ("3cubes", "z_top"): ("top", 2)}

number = r"([-+0-9.eE]+|-?nan|-?inf)"
vector = r"\(\s*" + number + r"\s+" + number + r"\s+" + number + r"\s*\)"
stateLine = re.compile(r"^Floating body (\S+): centre of mass " + vector + r", velocity " + vector)
timeLine = re.compile(r"^Time = " + number)


def bodyStates(case):
    """Each floating body's state over the run: {body: array of rows (t, x, y, z, ux, uy, uz)},
    from the log's "Floating body <name>: centre of mass (..), velocity (..)" lines (report on),
    each under the "Time = t" of its step. A restart's rows replace the earlier ones from its
    start on. (The one place that reads the bodies' states: a function object's file would be
    read here instead.)"""
    rows = {}
    t = None
    with open(os.path.join(case, "log.mpsFoam")) as log:
        for line in log:
            m = timeLine.match(line)
            if m:
                t = float(m.group(1))
                continue
            m = stateLine.match(line)
            if m and t is not None:
                rows.setdefault(m.group(1), []).append([t] + [float(v) for v in m.groups()[1:]])
    states = {}
    for body, r in rows.items():
        a = np.array(r)
        keep = np.ones(len(a), dtype=bool)
        for k in range(1, len(a)):  # a restart: drop the earlier rows at or after its start
            if a[k, 0] <= a[k - 1, 0]:
                keep[:k] &= a[:k, 0] < a[k, 0]
        states[body] = a[keep]
    return states


def experiment():
    """The measured rows: {(case, series): array of rows (t_shifted, position, |err|)}, the
    zero bars replaced by the series' smallest non-zero one."""
    data = {}
    with open(experimentFile) as f:
        lines = [line.strip() for line in f if line.strip() and not line.startswith("#")]
    for line in lines[1:]:
        case, series, _, tShifted, pos, err = line.split(",")
        data.setdefault((case, series), []).append(
            [float(tShifted), float(pos), abs(float(err))])
    for key, r in data.items():
        a = np.array(r)
        a[a[:, 2] == 0, 2] = a[a[:, 2] > 0, 2].min()
        data[key] = a
    return data


def compare(states, measured, key):
    """Rows (t, measured, tolerance, simulated, outside by) at the measured times after the
    release that the run reached."""
    body, component = seriesBody[key]
    if body not in states:
        return []
    s = states[body]
    rows = []
    for t, pos, tol in measured[key]:
        if t < 0 or t > s[-1, 0] + 1e-9:
            continue
        sim = np.interp(t, s[:, 0], s[:, 1 + component])
        rows.append((t, pos, tol, sim, max(0.0, abs(sim - pos) - tol)))
    return rows


def runTime(case):
    """The steps and the last ExecutionTime and ClockTime of the run's log."""
    steps, execution, clock = 0, None, None
    with open(os.path.join(case, "log.mpsFoam")) as log:
        for line in log:
            if line.startswith("Time = "):
                steps += 1
            m = re.match(r"ExecutionTime = ([0-9.]+) s\s+ClockTime = ([0-9.]+) s", line)
            if m:
                execution, clock = float(m.group(1)), float(m.group(2))
    return steps, execution, clock


measured = experiment()
if not variants:
    sys.exit("no variant has run (./Allrun)")
states = {v: bodyStates(v) for v in variants}

for group, keys, title, filename in (
        (("oneCube", "improved", "fine"), (("1cube", "x_cube"),),
         "one cube", "damBreakCubes-oneCube.png"),
        (("threeCubes", "threeCubesImproved", "fineThreeCubes"),
         (("3cubes", "x_bottom"), ("3cubes", "x_top"), ("3cubes", "z_top")),
         "three cubes", "damBreakCubes-threeCubes.png")):
    run = [v for v in group if v in variants]
    if not run:
        continue
    fig, axes = plt.subplots(1, len(keys), figsize=(5.5 * len(keys), 4.2), squeeze=False)
    for ax, key in zip(axes[0], keys):
        body, component = seriesBody[key]
        e = measured[key]
        ax.errorbar(e[:, 0], e[:, 1], yerr=e[:, 2], fmt="ko", ms=4, capsize=3,
                    label="experiment")
        for v in run:
            s = states[v].get(body)
            if s is not None:
                ax.plot(s[:, 0], s[:, 1 + component], color=colours[v], label=labels[v])
        ax.set_xlabel("t [s] (experiment: t - 0.245 s)")
        name = "the cube" if body == "cube" else f"the {body} cube"
        ax.set_ylabel(f"{name}: centre {'xyz'[component]} [m]")
        ax.set_title(f"{title}: {key[1]}")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(filename, dpi=120)
    plt.close(fig)

for v in variants:
    steps, execution, clock = runTime(v)
    keys = [k for k in seriesBody if seriesBody[k][0] in states[v]
            and (k[0] == "3cubes") == ("hreeCubes" in v)]
    print(f"\n{v} ({labels[v]}): {steps} steps, ExecutionTime {execution} s, "
          f"ClockTime {clock} s")
    print("| series | t - 0.245 s | measured [m] | error bar [m] | libMPS [m] | outside by [m] |")
    print("|---|---|---|---|---|---|")
    inside = total = 0
    for key in keys:
        for t, pos, tol, sim, out in compare(states[v], measured, key):
            total += 1
            inside += out == 0
            print(f"| {key[1]} | {t:.3f} | {pos:.4f} | {tol:.4f} | {sim:.4f} | "
                  f"{'within' if out == 0 else f'{out:.4f}'} |")
    print(f"{v}: {inside} of {total} measured positions within the error bars")
    for body, s in sorted(states[v].items()):
        print(f"{v}: {body} at t = {s[-1, 0]:.3f} s: centre ({s[-1, 1]:.4f} {s[-1, 2]:.4f} "
              f"{s[-1, 3]:.4f}) m; lowest centre z {s[:, 3].min():.5f} m")
