#!/usr/bin/env python3
"""Checks every project #include against the README's "may include" table.

A row `| \`folder/\` | what | may include |` gives the folders whose headers a file under
`folder/` may include, besides its own row. A file belongs to the row with the longest
matching folder; a header is allowed when it belongs to the same row, or lies under a
listed folder ("framework" covers framework/ and its rows render/ and sweep/), or the row
says "everything". "nothing else" lists none. Folders without a row (tests/) are free.

Usage: check_includes.py <source root> [<README>] [--expect-breaks N]. Prints one line per
break; exits 1 when there is any (or, with --expect-breaks, when there are not exactly N:
the test of the checker itself runs it on tests/layout/broken_tree).
"""
import pathlib
import re
import sys

ROW = re.compile(r"^\|\s*`([a-z_/]+)/`\s*\|[^|]*\|\s*([^|]*?)\s*\|\s*$")
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def read_table(readme):
    rows = {}
    for line in readme.read_text().splitlines():
        m = ROW.match(line)
        if not m:
            continue
        folder, cell = m.group(1), m.group(2).strip()
        if cell == "":
            continue  # no rule (tests/, experiments/)
        if cell == "nothing else":
            rows[folder] = []
        elif cell == "everything":
            rows[folder] = None
        else:
            rows[folder] = [c.strip().strip("`").rstrip("/") for c in cell.split(",")]
    return rows


def owner(path, rows):
    best = None
    for folder in rows:
        if (path == folder or path.startswith(folder + "/")) and (best is None or len(folder) > len(best)):
            best = folder
    return best


def breaks(root, rows):
    found = []
    for f in sorted(root.rglob("*")):
        if f.suffix not in (".h", ".cpp", ".in") or "build" in f.relative_to(root).parts[:1]:
            continue
        rel = f.relative_to(root).as_posix()
        src = owner(rel, rows)
        if src is None or rows[src] is None:
            continue
        for n, line in enumerate(f.read_text(errors="replace").splitlines(), 1):
            m = INCLUDE.match(line)
            if not m or "/" not in m.group(1):
                continue
            target = m.group(1)
            dst = owner(target, rows)
            if dst is None or dst == src:
                continue
            if any(target.startswith(a + "/") for a in rows[src]):
                continue
            allowed = ", ".join(rows[src]) or "nothing else"
            found.append(f'{rel}:{n}: includes "{target}" ({dst}/); {src}/ may include: {allowed}')
    return found


def main():
    args = sys.argv[1:]
    expect = None
    if "--expect-breaks" in args:
        i = args.index("--expect-breaks")
        expect = int(args[i + 1])
        del args[i:i + 2]
    root = pathlib.Path(args[0])
    readme = pathlib.Path(args[1]) if len(args) > 1 else root / "README.md"
    rows = read_table(readme)
    if "framework" not in rows:
        print(f"{readme}: no 'may include' table with a framework/ row", file=sys.stderr)
        return 2
    found = breaks(root, rows)
    for b in found:
        print(b)
    print(f"{len(rows)} rows, {len(found)} breaks")
    if expect is not None:
        return 0 if len(found) == expect else 1
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
