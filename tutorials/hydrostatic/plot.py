#!/usr/bin/env python3
"""Hydrostatic tutorial: probe pressure of the original and improved MPS against rho g h
(the paper's Fig. 6(b)), and the figures of merit of each variant.

Writes hydrostatic.png and prints a Markdown table."""
import os
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

rho, g, depth, probeY = 1000.0, 9.81, 0.5, 0.05
rhoGh = rho * g * (depth - probeY)
settle = 0.5  # statistics after this time [s]


def probe(case):
    data = np.loadtxt(os.path.join(case, "postProcessing", "probes", "0", "p"))
    return data[:, 0], data[:, 1] / rhoGh


def surface(case):
    path = os.path.join(case, "postProcessing", "freeSurfaceStatistics", "0",
                        "freeSurfaceStatistics.dat")
    return np.loadtxt(path)


def settlingTime(t, P, band=0.05):
    """The time after which P stays within the band around 1."""
    outside = np.nonzero(np.abs(P - 1) > band)[0]
    if len(outside) == 0:
        return t[0]
    if outside[-1] == len(t) - 1:
        return float("nan")
    return t[outside[-1] + 1]


fig, ax = plt.subplots(figsize=(8, 4.5))
rows = []
for case, colour in (("original", "tab:red"), ("improved", "tab:blue"), ("enhanced", "tab:olive")):
    if not os.path.isdir(case):
        continue
    t, P = probe(case)
    s = surface(case)
    after = t > settle
    within = np.mean(np.abs(P[after] - 1) <= 0.05)
    rows.append((case, P[after].mean(), P[after].std(), within, settlingTime(t, P),
                 s[:, 3].mean(), s[:, 2].mean()))
    ax.plot(t, P, color=colour, lw=0.8, label="enhanced preset" if case == "enhanced" else f"{case} MPS")
ax.axhline(1.0, color="k", lw=1.2, ls="--", label=r"theory $\rho g h$")
ax.set_xlabel("t [s]")
ax.set_ylabel(r"$p / \rho g h$ at the probe")
ax.set_ylim(0, 2)
ax.set_title("Hydrostatic pressure 0.45 m below the surface (after Wu, Tan & Xing 2014, Fig. 6b)")
ax.legend(loc="lower right")
ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig("hydrostatic.png", dpi=120)

print("| variant | mean p/(rho g h), t > 0.5 s | std | share of steps within 5 % |"
      " stays within 5 % after [s] | misflagged interior particles per step |"
      " surface particles per step |")
print("|---|---|---|---|---|---|---|")
for case, mean, std, within, settleTime, wrong, flagged in rows:
    print(f"| {case} | {mean:.4f} | {std:.4f} | {100 * within:.1f} % | {settleTime:.3f} |"
          f" {wrong:.2f} | {flagged:.1f} |")
print("\nWrote hydrostatic.png")
