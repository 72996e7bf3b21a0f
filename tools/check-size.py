#!/usr/bin/env python3
"""Size limits of the code base (docs/DESIGN.md, "Code layout"):
files in mrpt_gbaram/, apps/ and tools/ at most 400 lines, functions at
most 60 lines, test files at most 500 lines.

A function is a block whose opening brace stands alone at column 0 (the
project's Allman style), not preceded by a namespace, class, struct, enum
or extern line. Lambdas and nested blocks count towards their function.

    tools/check-size.py [--quiet] [ROOT]

Prints each violation as path:line: message and exits 1 if there is any.
"""
import os
import re
import sys

SRC_DIRS = ("mrpt_gbaram", "apps", "tools")
TEST_DIRS = ("tests",)
EXTS = (".h", ".cpp", ".hpp")
MAX_FILE, MAX_TEST_FILE, MAX_FUNC = 400, 500, 60
NOT_FUNC = re.compile(r"^\s*(namespace|class|struct|enum|union|extern)\b|=\s*$")


def files_under(root, dirs):
    for d in dirs:
        for base, _, names in os.walk(os.path.join(root, d)):
            for n in sorted(names):
                if n.endswith(EXTS):
                    yield os.path.join(base, n)


def long_functions(lines):
    """Yields (first line, length, signature) of top-level brace blocks."""
    i = 0
    while i < len(lines):
        if lines[i].rstrip() == "{" and i > 0:
            head = i - 1
            while head > 0 and lines[head].strip() == "":
                head -= 1
            sig = lines[head].strip()
            end = i + 1
            while end < len(lines) and not re.match(r"^}", lines[end]):
                end += 1
            if not NOT_FUNC.search(lines[head]) and not sig.startswith("template"):
                yield head + 1, end - i + 1, sig
                i = end
        i += 1


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    root = args[0] if args else os.path.join(os.path.dirname(__file__), "..")
    bad = []
    for path, limit in [(p, MAX_FILE) for p in files_under(root, SRC_DIRS)] + [
        (p, MAX_TEST_FILE) for p in files_under(root, TEST_DIRS)
    ]:
        with open(path, encoding="utf-8", errors="replace") as f:
            lines = f.read().split("\n")
        rel = os.path.relpath(path, root)
        if len(lines) - 1 > limit:
            bad.append(f"{rel}:1: {len(lines) - 1} lines (limit {limit})")
        if limit == MAX_FILE:
            for line, n, sig in long_functions(lines):
                if n > MAX_FUNC:
                    bad.append(f"{rel}:{line}: function of {n} lines (limit {MAX_FUNC}): {sig[:60]}")
    for b in bad:
        print(b)
    if "--quiet" not in sys.argv:
        print(f"check-size: {len(bad)} violation(s)", file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
