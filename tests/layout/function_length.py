#!/usr/bin/env python3
"""No function in app/, tools/, sweep/ or report/ is longer than 100 lines (issue 31: long functions
hide what a stage does). A function is found the way a reader finds it: a line that ends in '{' after a
closing parenthesis (a definition, a method, a lambda assigned at its start) at any depth, measured
from that line to the line of its closing brace. Prints the longest ones; exit 1 if one is over.

    python3 tests/layout/function_length.py [--limit 100] [ROOT]
"""
import pathlib
import re
import sys

FOLDERS = ("app", "tools", "sweep", "report")
SUFFIXES = (".cc", ".h", ".js")
# A line that opens a function body: `...) {`, `...) const {`, `...) override {`, `... -> T {`,
# `...) : member_(x) {` (a constructor), not a control statement.
OPENS = re.compile(r"\)\s*(const\s*)?(override\s*)?(noexcept\s*)?(->\s*[\w:<>&*, ]+\s*)?\{\s*(//.*)?$")
CONTROL = re.compile(r"^\s*(\}\s*)?(if|for|while|switch|catch|else if|do)\b")


def strip(line):
    """The line without string and character literals and // comments (their braces do not count)."""
    line = re.sub(r'"(\\.|[^"\\])*"', '""', line)
    line = re.sub(r"'(\\.|[^'\\])*'", "''", line)
    return line.split("//", 1)[0]


def functions(path):
    lines = path.read_text(errors="replace").splitlines()
    found = []
    for i, raw in enumerate(lines):
        line = strip(raw)
        if not OPENS.search(line) or CONTROL.search(line):
            continue
        if raw.startswith("(function ("):  # a script's module wrapper, not a function one reads
            continue
        depth, j = 0, i
        while j < len(lines):
            text = strip(lines[j])
            depth += text.count("{") - text.count("}")
            if depth <= 0 and j >= i:
                break
            j += 1
        found.append((j - i + 1, i + 1, raw.strip()[:90]))
    return found


def main(argv):
    limit = 100
    if "--limit" in argv:
        limit = int(argv[argv.index("--limit") + 1])
    roots = [a for a in argv if not a.startswith("--") and not a.isdigit()]
    root = pathlib.Path(roots[0]) if roots else pathlib.Path(__file__).resolve().parents[2]
    everything = []
    for folder in FOLDERS:
        for path in sorted((root / folder).rglob("*")):
            if path.suffix in SUFFIXES and "node_modules" not in path.parts and path.is_file():
                everything += [(n, path.relative_to(root), line, text) for n, line, text in functions(path)]
    everything.sort(reverse=True)
    for n, path, line, text in everything[:8]:
        print(f"{n:4d} lines  {path}:{line}  {text}")
    over = [f for f in everything if f[0] > limit]
    print(f"{len(over)} of {len(everything)} functions in {', '.join(FOLDERS)} are longer than {limit} lines")
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
