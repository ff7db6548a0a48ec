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
