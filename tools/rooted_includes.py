#!/usr/bin/env python3
"""Rewrites the project's quoted #include lines to paths rooted at the repository.

Before, each library put its own folder on the include path ("compile/compiler.h" under
engine/, "format.h" under render/, "cli.h" under planner/); now every include names the file
from the top of the tree ("engine/compile/compiler.h", "engine/io/format.h", "planner/cli/cli.h").

  tools/rooted_includes.py [FILE...]          rewrite FILEs (default: every tracked .cpp/.h)
  tools/rooted_includes.py --check [FILE...]  rewrite nothing; list each include that is not
                                              rooted at an existing file, exit 1 if any

A bare include is resolved as the compiler resolved it before: the including file's own folder
first, then engine/, render/, planner/. Headers that moved are then renamed by MOVED.
"""
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OLD_SEARCH = ["engine", "render", "planner"]
# Old location -> new location of headers that moved with the layer split.
MOVED = {
    "render/format.h": "engine/io/format.h",
    "render/json_writer.h": "engine/io/json_writer.h",
    "render/svg_chart.h": "engine/io/svg_chart.h",
    "engine/physics/rope_constraint.h": "engine/physics/private/rope_constraint.h",
    "engine/physics/support_rows.h": "engine/physics/private/support_rows.h",
}
INCLUDE = re.compile(r'^(\s*#\s*include\s+)"([^"]+)"(.*)$')


def exists(rel):
    return os.path.isfile(os.path.join(ROOT, rel))


def existed(rel):
    """True if `rel` is a header of the tree, before or after the moves."""
    return exists(rel) or rel in MOVED or exists(MOVED.get(rel, rel))


def rooted(path_from_root, name):
    """The rooted form of include `name` in file `path_from_root`, or None if unresolved."""
    if name in MOVED.values() or (exists(name) and "/" in name and name.split("/")[0] in
                                  ("engine", "render", "planner", "tests")):
        return name  # already rooted
    folder = os.path.dirname(path_from_root)
    candidates = [os.path.normpath(os.path.join(folder, name))]
    candidates += [os.path.join(d, name) for d in OLD_SEARCH]
    for c in candidates:
        if existed(c):
            return MOVED.get(c, c)
    return None


def tracked_sources():
    """The tracked .cpp/.h files; without git, those under the source folders."""
    try:
        out = subprocess.run(["git", "-C", ROOT, "ls-files", "*.cpp", "*.h"], check=True,
                             capture_output=True, text=True).stdout
        return [l for l in out.splitlines() if l]
    except (OSError, subprocess.CalledProcessError):
        found = []
        for top in ("engine", "planner", "render", "tests", "tools"):
            for folder, _, names in os.walk(os.path.join(ROOT, top)):
                found += [os.path.relpath(os.path.join(folder, n), ROOT) for n in sorted(names)
                          if n.endswith((".cpp", ".h"))]
        return sorted(found)


def main(argv):
    check = "--check" in argv
    files = [a for a in argv if a != "--check"] or tracked_sources()
    bad = 0
    for f in files:
        rel = os.path.relpath(os.path.abspath(f), ROOT)
        with open(os.path.join(ROOT, rel), encoding="utf-8") as fh:
            lines = fh.read().split("\n")
        changed = False
        for i, line in enumerate(lines):
            m = INCLUDE.match(line)
            if not m:
                continue
            new = rooted(rel, m.group(2))
            if new is None:
                print(f"{rel}:{i + 1}: include \"{m.group(2)}\" names no file of the tree")
                bad += 1
                continue
            if new != m.group(2):
                if check:
                    print(f"{rel}:{i + 1}: include \"{m.group(2)}\": expected \"{new}\"")
                    bad += 1
                else:
                    lines[i] = f'{m.group(1)}"{new}"{m.group(3)}'
                    changed = True
        if changed:
            with open(os.path.join(ROOT, rel), "w", encoding="utf-8") as fh:
                fh.write("\n".join(lines))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
