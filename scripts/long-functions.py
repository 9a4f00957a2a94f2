#!/usr/bin/env python3
"""Files in src/ over 600 lines and functions over 80 lines (the README's architecture limits).

Counts a function from its `fn` line to the brace that closes its body; tests modules are
skipped. Exit code 1 when something is over a limit.
"""
import pathlib, re, sys

MAX_FILE, MAX_FN = 600, 80
root = pathlib.Path(__file__).resolve().parent.parent / "src"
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
                depth += code.count("{") - code.count("}")
                if "{" in code:
                    started = True
                if started and depth <= 0:
                    break
                if not started and code.rstrip().endswith(";"):
                    break  # a declaration without a body
                j += 1
            n = j - i + 1
            if n > MAX_FN:
                over.append(f"{rel}:{i + 1}: fn {m.group(5)} is {n} lines")
            i = j + 1
            continue
        i += 1
for o in over:
    print(o)
sys.exit(1 if over else 0)
