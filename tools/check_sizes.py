#!/usr/bin/env python3
"""Refuses source files over a line limit and function bodies over a line limit.

usage: check_sizes.py [--max-file N] [--max-function N] DIR...

Scans *.cpp and *.h under each DIR. A function is a brace block opened after a parameter list
(`) {`, `) const {`, `) override {` and the like) at namespace or class scope; its length is
counted from the line of its signature's opening brace to its closing brace. Lambdas and blocks
inside a function count towards that function. Exits 1 and lists every file and function over
its limit; exits 0 when there is none.
"""
import os
import re
import sys

CONTROL = {"if", "for", "while", "switch", "catch", "return", "else", "do", "sizeof"}


def strip(text):
    """The text with comments, string and character literals blanked (newlines kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = ")" + (m.group(1) if m else "") + '"'
            j = text.find(end, i)
            j = n if j < 0 else j + len(end)
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(re.sub(r"[^\n]", " ", text[i:j + 1]))
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(text):
    """(name, first line, last line) of every outermost function body."""
    code = strip(text)
    found, stack = [], []  # stack entries: 'fn' or 'scope'
    head_start = 0  # where the text before the next brace starts
    line = 1
    fn_start = None
    for i, c in enumerate(code):
        if c == "\n":
            line += 1
        elif c == ";":
            head_start = i + 1
        elif c == "{":
            head = code[head_start:i].strip()
            head_start = i + 1
            inside_fn = "fn" in stack
            is_fn = False
            if not inside_fn:
                h = re.sub(r"\s+", " ", head)
                if re.search(r"\b(class|struct|namespace|enum|union)\b[^()]*$", h) or h.endswith("="):
                    is_fn = False
                elif ")" in h:
                    m = re.search(r"([A-Za-z_~][A-Za-z_0-9:~<>]*)\s*\(", h)
                    is_fn = bool(m) and m.group(1).split("::")[-1] not in CONTROL
                    if is_fn:
                        name = m.group(1)
            if is_fn:
                stack.append("fn")
                fn_start = (name, line)
            else:
                stack.append("scope")
        elif c == "}":
            head_start = i + 1
            if stack:
                kind = stack.pop()
                if kind == "fn" and "fn" not in stack:
                    found.append((fn_start[0], fn_start[1], line))
    return found


def main(argv):
    max_file, max_fn, dirs = 800, 150, []
    it = iter(argv)
    for a in it:
        if a == "--max-file":
            max_file = int(next(it))
        elif a == "--max-function":
            max_fn = int(next(it))
        else:
            dirs.append(a)
    bad = []
    for d in dirs:
        for root, _, files in os.walk(d):
            for f in sorted(files):
                if not f.endswith((".cpp", ".h")):
                    continue
                path = os.path.join(root, f)
                with open(path, encoding="utf-8") as fh:
                    text = fh.read()
                lines = text.count("\n")
                if lines > max_file:
                    bad.append(f"{path}: {lines} lines (at most {max_file})")
                for name, a, b in functions(text):
                    if b - a + 1 > max_fn:
                        bad.append(f"{path}:{a}: function '{name}' is {b - a + 1} lines "
                                   f"(at most {max_fn})")
    for b in sorted(bad):
        print(b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
