#!/usr/bin/env python3
"""Lists the functions longer than a limit (default 60 lines, from the signature's last line to the closing
brace) in the project's C++ and Python sources outside tests: test/ folders, tests/ and build trees are left
out.
    python3 scripts/long_functions.py [--limit N] [PATH ...]      (default PATH: the repository)
C++ is read by brace matching after comments, string and character literals are blanked: a block whose
opening line closes a parameter list (`) {`, `) const {`, ...) and is not a control statement starts a
function; lambdas and blocks inside a function count toward it. Python uses the ast module."""

import argparse
import ast
import os
import re
import sys

SKIP_DIRS = {"test", "tests", ".git", "__pycache__", "bad_tree"}
FUNCTION_OPEN = re.compile(r"\)\s*(const|override|noexcept|final|mutable|\s)*(->\s*[\w:<>,\s*&]+)?\s*\{\s*$")
CONTROL = re.compile(r"\b(if|for|while|switch|catch)\s*\(")


def blank_literals(text):
    """Comments, strings and character literals replaced by blanks (line breaks kept)."""
    pattern = re.compile(r'//[^\n]*|/\*.*?\*/|"(\\.|[^"\\\n])*"|\'(\\.|[^\'\\\n])*\'', re.S)
    return pattern.sub(lambda m: re.sub(r"[^\n]", " ", m.group(0)), text)


def cpp_functions(path):
    lines = blank_literals(open(path, errors="replace").read()).split("\n")
    found, stack = [], []  # stack: (line of the '{', starts a function?)
    for n, line in enumerate(lines):
        for i, ch in enumerate(line):
            if ch == "{":
                head = line[:i + 1]
                starts = (FUNCTION_OPEN.search(head) is not None and not CONTROL.search(head)
                          and not any(f for _, f in stack))
                stack.append((n, starts))
            elif ch == "}" and stack:
                start, starts = stack.pop()
                if starts:
                    found.append((n - start + 1, start + 1))
    return found


def python_functions(path):
    tree = ast.parse(open(path).read(), path)
    return [(node.end_lineno - node.lineno + 1, node.lineno) for node in ast.walk(tree)
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef))]


def sources(roots):
    for root in roots:
        for folder, dirs, files in os.walk(root):
            dirs[:] = sorted(d for d in dirs if d not in SKIP_DIRS and not d.startswith("build"))
            for f in sorted(files):
                if f.endswith((".cpp", ".h", ".py")):
                    yield os.path.join(folder, f)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("paths", nargs="*", default=[os.path.join(os.path.dirname(__file__), "..")])
    p.add_argument("--limit", type=int, default=60)
    a = p.parse_args()
    rows = []
    for path in sources(a.paths):
        functions = python_functions(path) if path.endswith(".py") else cpp_functions(path)
        rows += [(length, os.path.relpath(path), line) for length, line in functions if length > a.limit]
    for length, path, line in sorted(rows, reverse=True):
        print(f"{length:4d} lines  {path}:{line}")
    print(f"{len(rows)} function(s) over {a.limit} lines", file=sys.stderr)


if __name__ == "__main__":
    main()
