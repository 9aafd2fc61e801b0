#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The rooms of core/ (README "The rooms of core/"): the uses that
# core/CMakeLists.txt gives each room (`cc_room(NAME ... USES ...)`) have no
# circle, the engine and system rooms use no other room, every folder of
# core/ with C files is a room, and every `#include "X.h"` of a core file
# names a header of its own room, of a room it uses, or of include/. The
# compiler enforces the include paths; this reads the same rules from the
# sources, so a change that adds a circle or a hidden arrow fails here
# with the file and the line.
# Usage: rooms.sh CELLCLUTCH SOURCE_DIR
set -uo pipefail
src=${2:?source folder}
cd "$src" || exit 2
exec python3 - <<'PY'
import os, re, sys

text = open("core/CMakeLists.txt").read()
uses = {}
for m in re.finditer(r"^cc_room\((\w+)(.*?)\)\s*$", text, re.S | re.M):
    name, rest = m.group(1), m.group(2)
    u = re.search(r"\bUSES\b(.*?)(\bLINKS\b|\bSOURCES\b|$)", rest, re.S)
    uses[name] = u.group(1).split() if u else []
fail = []
if len(uses) < 6:
    fail.append(f"core/CMakeLists.txt: found only {len(uses)} cc_room lines (is the scan still right?)")

folders = sorted(d for d in os.listdir("core")
                 if os.path.isdir(f"core/{d}") and any(f.endswith(".c") for f in os.listdir(f"core/{d}")))
for d in folders:
    if d not in uses:
        fail.append(f"core/{d}/ has C files but no cc_room in core/CMakeLists.txt")
for room, used in uses.items():
    for u in used:
        if u not in uses:
            fail.append(f"room {room} uses {u}, which is not a room")
for room in ("engine", "system"):
    if uses.get(room):
        fail.append(f"the {room} room uses {', '.join(uses[room])}; it must use no other room")

# no circle: depth-first search over the uses
state = {}
def visit(r, path):
    if state.get(r) == 1:
        fail.append("circle: " + " -> ".join(path + [r]))
        return
    if state.get(r) == 2:
        return
    state[r] = 1
    for u in uses.get(r, []):
        visit(u, path + [r])
    state[r] = 2
for r in uses:
    visit(r, [])

headers = {}
for d in folders:
    for f in os.listdir(f"core/{d}"):
        if f.endswith(".h"):
            headers.setdefault(f, []).append(d)
public = set(os.listdir("include/cellclutch"))
for d in folders:
    allowed = {d, *uses.get(d, [])}
    for f in sorted(os.listdir(f"core/{d}")):
        if not f.endswith((".c", ".h")):
            continue
        for n, line in enumerate(open(f"core/{d}/{f}"), 1):
            m = re.match(r'\s*#\s*include\s+"([^"]+)"', line)
            if not m:
                continue
            inc = m.group(1)
            if inc.startswith("cellclutch/") and inc[len("cellclutch/"):] in public:
                continue
            where = headers.get(inc)
            if not where:
                fail.append(f"core/{d}/{f}:{n}: includes \"{inc}\", which is no header of core/ or include/")
            elif not allowed.intersection(where):
                fail.append(f"core/{d}/{f}:{n}: includes \"{inc}\" of the {where[0]} room, which the {d} room does not use")

for msg in fail:
    print("FAIL:", msg, file=sys.stderr)
if not fail:
    print(f"rooms: ok ({len(uses)} rooms, no circle)")
sys.exit(1 if fail else 0)
PY
