#!/usr/bin/env python3
"""Copy the numbers of the documentation pages from the result files.

A number on a page is written between two markers that name where it comes from:

    <!-- num:results/suboff-resistance/summary.json#/gci/0/GCI_fine|.1f -->7.2<!-- /num -->

The part before '#' is a JSON file (relative to the repository root), the part after it a
JSON pointer (RFC 6901) into the file, and the part after '|' a Python format spec. Two
derived forms are allowed, for numbers that are a comparison of two values:

    pct(A; B)     100 (A - B) / B     (the difference of A from the reference B in percent)
    ratio(A; B)   A / B

with A and B each a FILE#POINTER as above. A pointer into a CSV file takes the form
FILE.csv#/ROW/COLUMN (row 0 is the first data row, COLUMN a header name; ROW -1 the last).

    python3 docs/sync_numbers.py            rewrite every marked number from its file
    python3 docs/sync_numbers.py --check    list the numbers that disagree; exit status 1 if any

Pages: README.md and every *.md under docs/ and results/ (or the files given).
"""
import argparse
import csv
import json
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
MARK = re.compile(r"<!-- num:(?P<src>[^|>]+?)\|(?P<fmt>[^ >]*) -->(?P<val>.*?)<!-- /num -->", re.S)
_cache = {}


class SourceError(Exception):
    pass


def load(path):
    if path not in _cache:
        f = ROOT / path
        if not f.is_file():
            raise SourceError(f"no file {path}")
        if f.suffix == ".csv":
            with open(f, newline="") as h:
                _cache[path] = list(csv.DictReader(h))
        else:
            with open(f) as h:
                _cache[path] = json.load(h)
    return _cache[path]


def resolve(ref):
    ref = ref.strip()
    if "#" not in ref:
        raise SourceError(f"'{ref}' has no '#' and pointer")
    path, pointer = ref.split("#", 1)
    node = load(path)
    if pointer in ("", "/"):
        return node
    for part in pointer.lstrip("/").split("/"):
        part = part.replace("~1", "/").replace("~0", "~")
        if isinstance(node, list):
            try:
                node = node[int(part)]
            except (ValueError, IndexError):
                raise SourceError(f"{ref}: no element '{part}'")
        elif isinstance(node, dict):
            if part not in node:
                raise SourceError(f"{ref}: no key '{part}'")
            node = node[part]
        else:
            raise SourceError(f"{ref}: '{part}' below a value")
    if isinstance(node, str):
        try:
            node = float(node)
        except ValueError:
            raise SourceError(f"{ref}: a string, not a number ({node!r})")
    if isinstance(node, bool) or not isinstance(node, (int, float)):
        raise SourceError(f"{ref}: not a number ({json.dumps(node)[:60]})")
    return node


def value(src):
    src = src.strip()
    m = re.fullmatch(r"(pct|ratio)\((.+);(.+)\)", src)
    if not m:
        return resolve(src)
    a, b = resolve(m.group(2)), resolve(m.group(3))
    if b == 0:
        raise SourceError(f"{src}: division by zero")
    return 100.0 * (a - b) / b if m.group(1) == "pct" else a / b


def render(src, fmt):
    v = value(src)
    # a minus sign as the pages write it; "-0.0" is written "0.0"
    s = format(v, fmt)
    if re.fullmatch(r"[-+]?0(\.0*)?", s.lstrip("+-")) and s.startswith("-"):
        s = s[1:]
    return s


def pages(args):
    if args:
        return [pathlib.Path(a).resolve() for a in args]
    out = [ROOT / "README.md"]
    for d in ("docs", "results"):
        out += sorted((ROOT / d).rglob("*.md"))
    return [p for p in out if p.is_file()]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true", help="report disagreements, change nothing")
    ap.add_argument("files", nargs="*")
    a = ap.parse_args()
    bad = 0
    count = 0
    for page in pages(a.files):
        text = page.read_text()
        rel = page.relative_to(ROOT) if page.is_relative_to(ROOT) else page

        def fix(m):
            nonlocal bad, count
            count += 1
            line = text.count("\n", 0, m.start()) + 1
            try:
                want = render(m.group("src"), m.group("fmt"))
            except (SourceError, ValueError) as e:
                print(f"{rel}:{line}: {e}", file=sys.stderr)
                bad += 1
                return m.group(0)
            if m.group("val") != want:
                if a.check:
                    print(f"{rel}:{line}: the page says {m.group('val')!r}, {m.group('src').strip()} gives {want!r}",
                          file=sys.stderr)
                    bad += 1
                    return m.group(0)
            return f"<!-- num:{m.group('src')}|{m.group('fmt')} -->{want}<!-- /num -->"

        new = MARK.sub(fix, text)
        if not a.check and new != text:
            page.write_text(new)
            print(f"updated {rel}")
    print(f"{count} marked numbers, {bad} {'disagree' if a.check else 'unresolved'}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
