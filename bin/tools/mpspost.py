"""Reading libMPS output from Python: time directories (ASCII or binary field files) and
function-object tables. Used by the tutorials' plot scripts."""
import os
import re

import numpy as np


def _header(data):
    """The FoamFile header entries and the offset just after it."""
    start = data.index(b"FoamFile")
    end = data.index(b"}", start)
    entries = dict(re.findall(rb"(\w+)\s+\"?([\w.]+)\"?\s*;", data[start:end]))
    return {k.decode(): v.decode() for k, v in entries.items()}, end + 1


def readField(path):
    """A scalarField, labelField or vectorField file as a numpy array."""
    with open(path, "rb") as f:
        data = f.read()
    header, offset = _header(data)
    match = re.compile(rb"\s*(?://[^\n]*\s*)*(\d+)\s*\(").match(data, offset)
    n = int(match.group(1))
    body = match.end()
    components = 3 if header["class"] == "vectorField" else 1
    if header.get("format") == "binary":
        dtype = "<i8" if header["class"] == "labelField" else "<f8"
        values = np.frombuffer(data, dtype=dtype, count=n * components, offset=body)
    else:
        text = data[body:data.rindex(b")")].replace(b"(", b" ").replace(b")", b" ")
        values = np.array(text.split(), dtype=float)[: n * components]
    return values.reshape(n, 3) if components == 3 else values


def readTime(case, time):
    """Positions, velocity, pressure and type of one time directory."""
    d = os.path.join(case, time)
    return {
        "position": readField(os.path.join(d, "position")),
        "U": readField(os.path.join(d, "U")),
        "p": readField(os.path.join(d, "p")),
        "type": readField(os.path.join(d, "type")).astype(int),
    }


def times(case):
    """The time directories of a case, sorted, as (value, name)."""
    found = []
    for name in os.listdir(case):
        try:
            found.append((float(name), name))
        except ValueError:
            pass
    return sorted(found)


def nearestTime(case, t):
    """The name of the time directory closest to t."""
    return min(times(case), key=lambda item: abs(item[0] - t))[1]


def readTable(path):
    """A function object's .dat/probe file (comment lines start with '#')."""
    return np.loadtxt(path, comments="#", ndmin=2)


def readCsv(path):
    """A validation CSV: '#' comment lines, a header row, numeric rows. Returns a dict of
    columns."""
    with open(path) as f:
        lines = [line for line in f if not line.startswith("#") and line.strip()]
    names = lines[0].strip().split(",")
    rows = [[float(v) for v in line.strip().split(",")] for line in lines[1:]]
    columns = np.array(rows)
    return {name: columns[:, k] for k, name in enumerate(names)}


def finishPlot(fig, ax, xlim, ylim, xlabel, ylabel, title, filename):
    """Limits, labels, title, legend and grid of a one-axes figure, then write it (PNG)."""
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(filename, dpi=120)


def plotSnapshots(case, shots, xlim, ylim, vmax, title, filename, layout):
    """Particles of the time directories nearest to shots, fluid coloured by pressure, walls
    grey; times the run did not reach are marked as such."""
    import matplotlib.pyplot as plt

    rows, cols = layout
    fig, axes = plt.subplots(rows, cols, figsize=(5.5 * cols, 3.0 * rows + 1.5))
    last = times(case)[-1][0]
    sc = None
    for ax, t in zip(axes.flat, shots):
        ax.set_aspect("equal")
        ax.set_xlim(*xlim)
        ax.set_ylim(*ylim)
        if t > last + 1e-9:
            ax.set_title(f"t = {t} s: not reached (run stopped at {last:g} s)")
            continue
        name = nearestTime(case, t)
        d = readTime(case, name)
        fluid = d["type"] == 0
        walls = (d["type"] == 1) | (d["type"] == 2)
        ax.scatter(d["position"][walls, 0], d["position"][walls, 1], s=0.2, c="0.6")
        sc = ax.scatter(d["position"][fluid, 0], d["position"][fluid, 1], s=0.2,
                        c=d["p"][fluid], cmap="jet", vmin=0, vmax=vmax)
        ax.set_title(f"t = {name} s")
    if sc is not None:
        fig.colorbar(sc, ax=axes, label="p [Pa]", shrink=0.6)
    fig.suptitle(title)
    fig.savefig(filename, dpi=100)
    plt.close(fig)
