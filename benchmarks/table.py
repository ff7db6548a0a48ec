#!/usr/bin/env python3
"""Turn mpsBenchmark's JSON output into the Markdown tables of results.md.
    build/bin/mpsBenchmark --benchmark_format=json > run.json
    python3 benchmarks/table.py run.json [threads]
With --benchmark_repetitions, the medians are tabulated."""
import json
import sys

phases = ["reordering", "neighbour search", "prediction", "collision", "number density",
          "free surface", "pressure assembly", "pressure solve", "correction"]
data = json.load(open(sys.argv[1]))
threads = sys.argv[2] if len(sys.argv) > 2 else None
print("| case | threads | particles (fluid) | steps | wall [s] | particle-steps/s | ms/step | "
      + " | ".join(f"{p} [ms]" for p in phases)
      + " | PPE iterations/step | one output [ms] | peak memory [MB] |")
print("|" + "---|" * (10 + len(phases)))
runs = data["benchmarks"]
medians = [b for b in runs if b.get("aggregate_name") == "median"]
for b in medians or runs:
    name = b["name"].split("/iterations")[0]
    if medians:
        name += " (median of 3)" if b.get("repetitions", 3) == 3 else f" (median of {b['repetitions']})"
    if b.get("label"):
        name += f" ({b['label'].strip()})"
    if "symbolicReuse" in b:
        name += f", symbolic analysis reused in {100 * b['symbolicReuse']:.0f} % of steps"
    print(f"| {name} | {threads or int(b.get('threads', 0))} | {b['particles']:.0f} ({b['fluid']:.0f}) | {b['steps']:.0f} | "
          f"{b['ms/step'] * b['steps'] / 1000:.2f} | {b['particleSteps/s']:.3g} | {b['ms/step']:.1f} | "
          + " | ".join(f"{b.get('ms ' + p, 0):.1f}" for p in phases)
          + f" | {b['PPEiter/step']:.1f} | {b.get('ms output (one write)', float('nan')):.0f}"
          f" | {b['peakMB']:.0f} |")
