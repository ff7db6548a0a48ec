"""Compare the time directories of two runs of one case, particle by particle (matched by id).

    compareFields.py <reference case> <candidate case> [tolerance]

For each written time and field, prints max |a - b| / max |b|; exits 1 if any exceeds the
tolerance (default 1e-9)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "bin", "tools"))
import mpspost  # noqa: E402

reference, candidate = sys.argv[1], sys.argv[2]
tolerance = float(sys.argv[3]) if len(sys.argv) > 3 else 1e-9
fields = ["position", "U", "p", "n"]
worst = 0.0
print(f"{'time':>8} " + " ".join(f"{f:>12}" for f in fields))
for value, name in mpspost.times(reference):
    if value == 0:
        continue
    a_dir, b_dir = os.path.join(candidate, name), os.path.join(reference, name)
    if not os.path.isdir(a_dir):
        sys.exit(f"time {name} missing from {candidate}")
    a_order = mpspost.readField(os.path.join(a_dir, "id")).argsort()
    b_order = mpspost.readField(os.path.join(b_dir, "id")).argsort()
    row = []
    for field in fields:
        a = mpspost.readField(os.path.join(a_dir, field))[a_order]
        b = mpspost.readField(os.path.join(b_dir, field))[b_order]
        scale = abs(b).max()
        difference = abs(a - b).max() / scale if scale > 0 else abs(a - b).max()
        worst = max(worst, difference)
        row.append(difference)
    print(f"{name:>8} " + " ".join(f"{d:12.3e}" for d in row))
print(f"largest relative difference {worst:.3e} (tolerance {tolerance:g})")
sys.exit(0 if worst <= tolerance else 1)
