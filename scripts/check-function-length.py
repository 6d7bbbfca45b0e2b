#!/usr/bin/env python3
"""Lists the functions of the libraries and apps longer than a limit (default 125 lines).

The project's rule (ARCHITECTURE.md, "Size"): no function outside tests/ over about 120 lines. A
function is a brace block opened at namespace or class scope right after a parameter list (its
lambdas and nested blocks count in it); comments and string literals are ignored. Exit status 1
when a function is over the limit, so that ctest (CodeSize.FunctionLength) fails.

    python3 scripts/check-function-length.py [ROOT] [--limit N]
"""
import argparse
import os
import re
import sys

DIRS = ("dem", "voxel", "analysis", "stages", "apps", "python", "bench")


def strip(src):
    """The source with comments and string and character literals blanked (newlines kept)."""
    src = re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group(0).count("\n"), src, flags=re.S)
    src = re.sub(r'R"\((.*?)\)"', lambda m: '""' + "\n" * m.group(0).count("\n"), src, flags=re.S)
    src = re.sub(r'"(\\.|[^"\\\n])*"', '""', src)
    src = re.sub(r"'(\\.|[^'\\\n])*'", "''", src)
    return re.sub(r"//[^\n]*", "", src)


SIGNATURE_END = re.compile(r"\)\s*(const)?\s*(noexcept)?\s*(override)?\s*(->\s*[\w:<>,\s\*&]+)?$")
CONTROL = re.compile(r"^\s*(\}\s*)?(if|for|while|switch|catch|else if)\b")


def long_functions(path, limit):
    text = strip(open(path, encoding="utf-8", errors="replace").read())
    stack, line, out = [], 1, []
    for i, c in enumerate(text):
        if c == "\n":
            line += 1
        elif c == "{":
            back = text[max(0, i - 400):i].rstrip()
            last_line = back.split("\n")[-1] if back else ""
            is_function = bool(SIGNATURE_END.search(back)) and not CONTROL.match(last_line)
            inside = any(kind == "F" for kind, _ in stack)
            stack.append(("F" if is_function and not inside else "B", line))
        elif c == "}" and stack:
            kind, start = stack.pop()
            if kind == "F" and line - start + 1 > limit:
                out.append((line - start + 1, start))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("root", nargs="?", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    ap.add_argument("--limit", type=int, default=125)
    a = ap.parse_args()
    bad = []
    for d in DIRS:
        for dirpath, _, files in os.walk(os.path.join(a.root, d)):
            for f in sorted(files):
                if f.endswith((".cpp", ".hpp")):
                    p = os.path.join(dirpath, f)
                    bad += [(n, os.path.relpath(p, a.root), start) for n, start in long_functions(p, a.limit)]
    for n, p, start in sorted(bad, reverse=True):
        print(f"{p}:{start}: a function of {n} lines (limit {a.limit})")
    if not bad:
        print(f"no function over {a.limit} lines in {', '.join(DIRS)}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
