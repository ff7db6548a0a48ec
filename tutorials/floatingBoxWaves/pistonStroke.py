#!/usr/bin/env python3
"""The piston's displacement for second-order regular waves (H = 0.10 m, T = 1.2 s, depth
0.4 m), written to constant/piston.csv for tabulated6DoFMotion (csvColumns { t 0; dx 1; }).

First order, the piston transfer function of Biesel (1951) for a piston in depth h,

    H / S = 2 (cosh 2kh - 1) / (sinh 2kh + 2kh),        omega^2 = g k tanh kh,

gives the stroke S; the displacement is (S/2) sin(omega t). Second order, Madsen (1971): the
term that cancels the free second harmonic a sinusoidal piston would radiate,

    x(t) = (S/2) sin(omega t) + (H^2 / (32 h)) (3 cosh kh / sinh^3 kh - 2 / m1) sin(2 omega t),

m1 = H/S the first-order transfer function (the form used by DualSPHysics' wave generator,
waveorder 2, for the source's case). Both start at t = 0 without a ramp, as the source does
(ramp 0); --ramp N multiplies the displacement by a half-cosine ramp over N periods.
Run with /usr/bin/python3 (numpy only): ./pistonStroke.py [--ramp N] [--first-order].
"""
import argparse
import math

import numpy as np

g, h, H, T = 9.81, 0.4, 0.10, 1.2
endTime, rowStep = 12.0, 0.005  # the table's span and rows [s]


def wavenumber(omega, depth):
    """k of the linear dispersion relation omega^2 = g k tanh(k h), by Newton's method."""
    k = omega * omega / g
    for _ in range(50):
        f = g * k * math.tanh(k * depth) - omega * omega
        df = g * math.tanh(k * depth) + g * k * depth / math.cosh(k * depth) ** 2
        k -= f / df
    return k


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--ramp", type=float, default=0, help="ramp over this many periods")
    parser.add_argument("--first-order", action="store_true", help="Biesel's stroke only")
    parser.add_argument("--output", default="constant/piston.csv")
    args = parser.parse_args()

    omega = 2 * math.pi / T
    k = wavenumber(omega, h)
    kh = k * h
    m1 = 2 * (math.cosh(2 * kh) - 1) / (math.sinh(2 * kh) + 2 * kh)
    stroke = H / m1
    second = 0 if args.first_order else \
        H * H / (32 * h) * (3 * math.cosh(kh) / math.sinh(kh) ** 3 - 2 / m1)
    t = np.arange(0, endTime + rowStep / 2, rowStep)
    x = stroke / 2 * np.sin(omega * t) + second * np.sin(2 * omega * t)
    if args.ramp > 0:
        s = np.clip(t / (args.ramp * T), 0, 1)
        x *= 0.5 * (1 - np.cos(math.pi * s))
    with open(args.output, "w") as f:
        f.write("# The piston's displacement from its rest position (+x towards the beach), written by\n")
        f.write(f"# pistonStroke.py{' --ramp %g' % args.ramp if args.ramp else ''}"
                f"{' --first-order' if args.first_order else ''}: regular waves H = {H} m, "
                f"T = {T} s, depth {h} m;\n")
        f.write(f"# k = {k:.6f} 1/m (wavelength {2 * math.pi / k:.4f} m, kh = {kh:.5f}), Biesel's "
                f"H/S = {m1:.6f}, stroke S = {stroke:.6f} m; second-order (Madsen 1971) "
                f"amplitude {second:.6f} m at 2 omega\n")
        f.write("t_s,x_m\n")
        for ti, xi in zip(t, x):
            f.write(f"{ti:.3f},{xi:.9f}\n")
    print(f"k = {k:.6f} 1/m, wavelength {2 * math.pi / k:.4f} m, kh = {kh:.5f}, H/S = {m1:.6f}, "
          f"stroke {stroke:.6f} m, second-order amplitude {second:.6f} m -> {args.output}")


if __name__ == "__main__":
    main()
