#!/usr/bin/env python3
"""Write constant/triSurface/structure.stl, the ramp-and-wall structure of the CIEMito flume,
from the table of its triangles (ciemito_piston_wavemaker_structure_stl.csv: the facets of
DualSPHysics' CaseWavemaker2D_Structure.stl, decoded; columns tri, nx, ny, nz, then x y z of
the three vertices, '#' lines a header).

The STL keeps the file's own frame (x along the flume, y across it, 0 to 0.37 m, z up; the
case's createParticlesDict moves it) without the +1e-6 m offset every coordinate of the
source carries: 0.000001 is written 0, 2.045001 is written 2.045.

    /usr/bin/python3 writeStructureStl.py TABLE.csv      (run once; the STL is committed)
"""
import os
import sys

OFFSET = 1e-6  # added to every coordinate in the source file


def number(value):
    """A coordinate or normal component to 6 decimals, without a negative zero."""
    text = f"{value:.6f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def main(table):
    facets = []
    with open(table) as f:
        rows = [line for line in f if line.strip() and not line.startswith("#")]
    for line in rows[1:]:  # the first is the column titles
        values = [float(v) for v in line.split(",")]
        normal = values[1:4]
        vertices = [[c - OFFSET for c in values[4 + 3 * k: 7 + 3 * k]] for k in range(3)]
        facets.append((normal, vertices))
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "constant", "triSurface",
                       "structure.stl")
    with open(out, "w") as f:
        f.write("solid structure\n")
        for normal, vertices in facets:
            f.write("  facet normal " + " ".join(number(n) for n in normal) + "\n")
            f.write("    outer loop\n")
            for v in vertices:
                f.write("      vertex " + " ".join(number(c) for c in v) + "\n")
            f.write("    endloop\n  endfacet\n")
        f.write("endsolid structure\n")
    print(f"Wrote {out}: {len(facets)} facets")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
