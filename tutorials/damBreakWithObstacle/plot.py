#!/usr/bin/env python3
"""Dam break with an obstacle (Koshizuka, Tamako & Oka 1995; Wu, Tan & Xing 2014 section 6.2):
front against Martin & Moyce 1952 (n^2 = 2) and the Koshizuka 1995 experiment, probe
pressures P1..P4, snapshots. Writes front.png, pressure.png, snapshots-<variant>.png and
prints the figures of merit."""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("MPS_PROJECT_DIR", "../.."), "bin", "tools"))
import mpspost  # noqa: E402

g, L, H, rho = 9.81, 0.146, 0.292, 1000.0
obstacleX = 0.292
timeScale = np.sqrt(2 * g / L)  # T = t sqrt(2g/L)
variants = [v for v in ("original", "improved", "enhanced", "originalCollision", "paperSpacing")
            if os.path.isdir(v)]
colours = {"original": "tab:red", "improved": "tab:blue", "enhanced": "tab:orange",
           "originalCollision": "darkgoldenrod", "paperSpacing": "tab:green"}
labels = {"original": "original MPS", "improved": "improved MPS", "enhanced": "enhanced preset",
          "originalCollision": "original MPS + collision model",
          "paperSpacing": "improved MPS, L0 = 0.01 m (the paper's)"}
experiment = "experiment"


def post(case, name, file):
    return mpspost.readTable(os.path.join(case, "postProcessing", name, "0", file))


mm = mpspost.readCsv(os.path.join(experiment, "martin_moyce_1952_n2_2_a2.25in_front.csv"))
ko = mpspost.readCsv(os.path.join(experiment, "koshizuka_1995_exp_front_openmps.csv"))
# published numerical fronts of the same case (Koshizuka & Oka 1996, Fig. 5)
numerical = {
    "MPS, Koshizuka & Oka 1996": mpspost.readCsv(
        os.path.join(experiment, "koshizuka_oka_1996_mps_front_openmps.csv")),
    "SOLA-VOF, Hirt & Nichols 1981": mpspost.readCsv(
        os.path.join(experiment, "hirt_nichols_1981_solavof_front_openmps.csv")),
}
summary = []


def deviationFrom(measured, Tf, X):
    """RMS and largest |X - X_measured|, and the largest |X - X_measured| / X_measured, over the
    measured points up to the obstacle that the curve covers (the validation test's)."""
    before = (measured["Z"] <= obstacleX / L) & (measured["T"] <= Tf[-1]) & (measured["T"] >= Tf[0])
    d = np.interp(measured["T"][before], Tf, X) - measured["Z"][before]
    return np.sqrt(np.mean(d ** 2)), np.max(np.abs(d)), np.max(np.abs(d) / measured["Z"][before])


def deviationFromMartinMoyce(Tf, X):
    return deviationFrom(mm, Tf, X)[:2]

fig, ax = plt.subplots(figsize=(7, 4.5))
T = np.linspace(0, 2.5, 50)
# Ritter: x_f = L + 2 sqrt(g H) t, i.e. X = 1 + 2 sqrt(2) ... in T = t sqrt(2g/L): X = 1 + 2T
ax.plot(T, 1 + 2 * T, "k--", lw=1, label="Ritter 1892 (shallow water, upper bound)")
ax.plot(mm["T"], mm["Z"], "ks", ms=4, label=r"Martin & Moyce 1952, $n^2 = 2$")
ax.plot(ko["T"], ko["Z"], "k^", ms=4, mfc="none", label="Koshizuka et al. 1995, experiment")
ax.axhline(obstacleX / L, color="grey", lw=0.8, ls=":", label="obstacle")
for (name, curve), style in zip(numerical.items(), ("-.", ":")):
    ax.plot(curve["T"], curve["Z"], color="grey", ls=style, lw=1.2, label=name)
    rms, largest = deviationFromMartinMoyce(curve["T"], curve["Z"])
    summary.append((name, "front RMS deviation from Martin & Moyce up to the obstacle [L]", rms))
    summary.append((name, "largest deviation up to the obstacle [L]", largest))
for v in variants:
    front = post(v, "surgeFront", "surgeFront.dat")
    Tf, X = front[:, 0] * timeScale, front[:, 1] / L
    ax.plot(Tf, X, color=colours[v], label=labels[v])
    # up to the obstacle, and only as far as the run got
    rms, largest = deviationFromMartinMoyce(Tf, X)
    summary.append((v, "front RMS deviation from Martin & Moyce up to the obstacle [L]", rms))
    summary.append((v, "largest deviation up to the obstacle [L]", largest))
    summary.append((v, "largest deviation from Koshizuka 1995 up to the obstacle, relative",
                    deviationFrom(ko, Tf, X)[2]))
mpspost.finishPlot(fig, ax, (0, 2.5), (1, 4), r"$T = t\sqrt{2g/L}$", r"$X = x/L$",
                   "Surge front, dam break with obstacle (L = 0.146 m)", "front.png")

fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
names = ["P1 (obstacle, 0.016 m)", "P2 (obstacle, 0.032 m)", "P3 (wall, 0.048 m)",
         "P4 (wall, 0.032 m)"]
for v in variants:
    probe = post(v, "probes", "p")
    for k in range(4):
        ax = axes[0 if k < 2 else 1]
        ax.plot(probe[:, 0], probe[:, 1 + k] / 1000, lw=0.7, ls="-" if k % 2 == 0 else "--",
                color=colours[v], label=f"{v}: {names[k]}")
    first = probe[:, 0] < 0.4
    k = np.argmax(probe[first, 1])
    summary.append((v, "P1 peak [kPa]", probe[first, 1][k] / 1000))
    summary.append((v, "P1 peak time [s]", probe[first, 0][k]))
for ax in axes:
    ax.set_ylabel("p [kPa]")
    ax.legend(fontsize=7, ncol=2)
    ax.grid(alpha=0.3)
axes[1].set_xlabel("t [s]")
axes[0].set_title("Pressure on the obstacle (P1, P2) and the right wall (P3, P4)")
fig.tight_layout()
fig.savefig("pressure.png", dpi=120)

for v in variants:
    mpspost.plotSnapshots(v, [0.1, 0.2, 0.3, 0.4, 0.5, 0.6], (-0.01, 0.595), (-0.01, 0.595),
                          rho * g * H,
                          f"{labels[v]}, particles coloured by pressure (times of the paper's Fig. 14)",
                          f"snapshots-{v}.png", (2, 3))

print("| variant | quantity | value |")
print("|---|---|---|")
for v, quantity, value in summary:
    print(f"| {v} | {quantity} | {value:.4f} |")
print("\nWrote front.png, pressure.png, snapshots-*.png")
