#!/usr/bin/env python3
"""Files in src/ over 600 lines and functions over 80 lines (docs/architecture.md's limits).

Counts a function from its `fn` line to the brace that closes its body; tests modules are
skipped. Functions listed in docs/architecture.md (or, for branches that still list them there,
the README) between `<!-- long-functions -->` markers (path under
src/, then the name) are allowed, and a listed function that is no longer long is reported so
the list stays true. Exit code 1 when something is over a limit or the list is stale.
"""
import pathlib, re, sys

MAX_FILE, MAX_FN = 600, 80
root = pathlib.Path(__file__).resolve().parent.parent / "src"
listed = ""
for doc in ("docs/architecture.md", "README.md"):
    path = root.parent / doc
    text = path.read_text() if path.exists() else ""
    if "<!-- long-functions -->" in text:
        listed += text.split("<!-- long-functions -->")[1].split("<!-- /long-functions -->")[0]
allowed = set()
for line in listed.splitlines():
    parts = line.split()
    if len(parts) >= 2 and parts[0].endswith(".rs"):
        allowed.add((parts[0], parts[1]))
seen = set()
over = []
for path in sorted(root.rglob("*.rs")):
    lines = path.read_text().splitlines()
    rel = path.relative_to(root.parent)
    if len(lines) > MAX_FILE:
        over.append(f"{rel}: {len(lines)} lines")
    i = 0
    while i < len(lines):
        line = lines[i]
        if re.match(r"\s*#\[cfg\(test\)\]", line):
            break  # the tests module closes the file in this tree
        m = re.match(r"\s*(pub(\([^)]*\))?\s+)?(const\s+)?(async\s+)?fn\s+(\w+)", line)
        if m:
            depth, started, j = 0, False, i
            while j < len(lines):
                code = re.sub(r'"([^"\\]|\\.)*"', '""', lines[j].split("//")[0])
                code = re.sub(r"'([^'\\]|\\.)'", "' '", code)
                depth += code.count("{") - code.count("}")
                if "{" in code:
                    started = True
                if started and depth <= 0:
                    break
                if not started and code.rstrip().endswith(";"):
                    break  # a declaration without a body
                j += 1
            n = j - i + 1
            key = (str(path.relative_to(root)), m.group(5))
            if n > MAX_FN and key in allowed:
                seen.add(key)
            elif n > MAX_FN:
                over.append(f"{rel}:{i + 1}: fn {m.group(5)} is {n} lines")
            i = j + 1
            continue
        i += 1
for path, name in sorted(allowed - seen):
    over.append(f"docs/architecture.md lists src/{path} {name}, which is no longer over {MAX_FN} lines")
for o in over:
    print(o)
sys.exit(1 if over else 0)
