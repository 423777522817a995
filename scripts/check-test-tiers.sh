#!/usr/bin/env bash
# Fails when a registered test has no tier label (unit, integration or system) or
# more than one: tests/CMakeLists.txt explains the tiers. Needs a built tree (ctest
# lists gtest cases only after their executables are built).
#   scripts/check-test-tiers.sh [build dir, default build]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-${PSOLOC_BUILD_DIR:-$root/build}}
ctest --test-dir "$build" --show-only=json-v1 | python3 -c '
import json, sys
tiers = {"unit", "integration", "system"}
tests = json.load(sys.stdin)["tests"]
bad = []
count = {t: 0 for t in sorted(tiers)}
for test in tests:
    labels = set()
    for prop in test.get("properties", []):
        if prop["name"] == "LABELS":
            labels = set(prop["value"])
    mine = labels & tiers
    if len(mine) != 1:
        bad.append("%s: labels %s" % (test["name"], sorted(labels) or "none"))
    else:
        count[mine.pop()] += 1
print("test tiers: %d tests; %s" % (len(tests), ", ".join("%s %d" % kv for kv in count.items())))
if bad:
    print("tests without exactly one tier label (see tests/CMakeLists.txt):")
    print("\n".join("  " + b for b in bad))
    sys.exit(1)
'
