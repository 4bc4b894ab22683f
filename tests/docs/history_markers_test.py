#!/usr/bin/env python3
"""The pages say what freerun does and measured, not how the work went: no page in the tree
(README.md, docs/, every README.md, results/*.md) names work sessions, rounds, helpers or
attempts. History belongs in git and CHANGELOG.md. Generated reports (report*.md) are
skipped: their provenance tables quote the resolved case files."""
import pathlib
import re
import sys

root = pathlib.Path(__file__).resolve().parents[2]
MARKER = re.compile(r"\bsessions?\b|\bround [0-9]+\b|\bhelpers?\b|this stretch|\b(first|second|third) attempt\b",
                    re.IGNORECASE)
# pages another change rewrites; remove an entry when its page is rewritten
PENDING: set[str] = set()

pages = [root / "README.md", root / "CHANGELOG.md"]
pages += sorted((root / "docs").rglob("*.md"))
pages += sorted(p for p in root.rglob("README.md") if "build" not in p.relative_to(root).parts[:1])
pages += sorted(p for p in (root / "results").rglob("*.md") if not p.name.startswith("report"))
bad = 0
seen = set()
for p in pages:
    rel = p.relative_to(root).as_posix()
    if rel in seen or rel in PENDING or not p.is_file() or rel.startswith(("build", ".")):
        continue
    seen.add(rel)
    for n, line in enumerate(p.read_text(errors="replace").splitlines(), 1):
        if MARKER.search(line):
            print(f"{rel}:{n}: {line.strip()[:120]}")
            bad += 1
print(f"{len(seen)} pages, {bad} lines that narrate the work")
sys.exit(1 if bad else 0)
