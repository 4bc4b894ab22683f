#!/usr/bin/env python3
"""The README's first turning circle is what the command prints: the `build/freerun simulate`
line of README.md is run with the built binary (argv[1]) into a temporary folder, and every
metric row of the README's printed table must equal the one printed now."""
import pathlib
import re
import subprocess
import sys
import tempfile

root = pathlib.Path(__file__).resolve().parents[2]
binary = sys.argv[1]
text = (root / "README.md").read_text()
m = re.search(r"^    build/freerun (simulate [^\n]+) -o (\S+)\n", text, re.MULTILINE)
if not m:
    sys.exit("README.md: no '    build/freerun simulate ... -o DIR' line")
args = m.group(1).split()
block = text[m.end():]
readme_rows = dict(re.findall(r"^    ([A-Za-z0-9_]+)\s+(-?[0-9.]+)$", block.split("written to", 1)[0],
                              re.MULTILINE))
if len(readme_rows) < 10:
    sys.exit(f"README.md: expected the printed metric table after the command, found {len(readme_rows)} rows")
with tempfile.TemporaryDirectory() as tmp:
    out = subprocess.run([binary, *args, "-o", str(pathlib.Path(tmp) / "t")], cwd=root,
                         capture_output=True, text=True)
if out.returncode != 0:
    sys.exit(f"the README's command failed ({out.returncode}): {out.stderr.strip()}")
printed = dict(re.findall(r"^([A-Za-z0-9_]+)\s+(-?[0-9.]+)$", out.stdout, re.MULTILINE))
bad = [f"{k}: README {v}, printed {printed.get(k, 'nothing')}" for k, v in readme_rows.items()
       if printed.get(k) != v]
for b in bad:
    print("README.md first turning circle:", b)
print(f"{len(readme_rows)} rows compared, {len(bad)} differ")
sys.exit(1 if bad else 0)
