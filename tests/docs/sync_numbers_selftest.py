#!/usr/bin/env python3
"""docs/sync_numbers.py --check fails on a page whose marked number disagrees with its
result file, and on a marker whose source does not resolve, and passes on a right one."""
import pathlib
import subprocess
import sys
import tempfile

root = pathlib.Path(__file__).resolve().parents[2]
script = root / "docs" / "sync_numbers.py"
src = "results/suboff-resistance/summary.json#/gci/0/measured_N"  # 87.4 N, the tank's value at 5.92 kn


def check(text):
    with tempfile.NamedTemporaryFile("w", suffix=".md", delete=False) as f:
        f.write(text)
    r = subprocess.run([sys.executable, str(script), "--check", f.name], capture_output=True, text=True, cwd=root)
    pathlib.Path(f.name).unlink()
    return r.returncode, r.stdout + r.stderr


cases = [
    (f"tank <!-- num:{src}|.1f -->87.4<!-- /num --> N", 0),
    (f"tank <!-- num:{src}|.1f -->87.5<!-- /num --> N", 1),
    (f"tank <!-- num:{src}|.0f -->87.4<!-- /num --> N", 1),
    ("x <!-- num:results/suboff-resistance/summary.json#/no/such/key|.1f -->1<!-- /num -->", 1),
    (f"d <!-- num:pct({src}; {src})|+.1f -->+0.0<!-- /num -->", 0),
]
failed = 0
for text, want in cases:
    rc, out = check(text)
    if rc != want:
        print(f"FAIL: expected exit {want}, got {rc} for {text!r}\n{out}")
        failed += 1
print(f"{len(cases) - failed} of {len(cases)} cases as expected")
sys.exit(1 if failed else 0)
