#!/usr/bin/env bash
# CI static checks: clang-tidy with the repo's .clang-tidy on the C++ files that
# changed, using a build's compile_commands.json. Fails on any warning.
# "Changed" is defined so that a fresh clone gives a well-defined set:
#   - the files changed by the last commit (git diff HEAD~1), which is what CI lands,
#   - plus uncommitted and untracked files (none on a fresh clone; they matter locally),
#   - every file when HEAD has no parent (first commit, or a --depth 1 clone).
# Headers are checked through the sources that include them (HeaderFilterRegex in
# .clang-tidy); a changed header pulls in its .cc pair, else its folder's sources.
#   PSOLOC_TIDY_BUILD_DIR  build with compile_commands.json (default: build-asan, else
#                          build; the tree must be built: server code includes *.pb.h)
#   PSOLOC_TIDY_BASE=REV   diff against REV instead of HEAD~1 (e.g. origin/main for a branch)
#   PSOLOC_TIDY_ALL=1      check every file
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
build=${PSOLOC_TIDY_BUILD_DIR:-}
if [[ -z "$build" ]]; then
  for candidate in build-asan build; do
    if [[ -f "$root/$candidate/compile_commands.json" ]]; then build=$root/$candidate; break; fi
  done
fi
if [[ -z "$build" || ! -f "$build/compile_commands.json" ]]; then
  echo "tidy: no compile_commands.json (build first, or set PSOLOC_TIDY_BUILD_DIR)" >&2
  exit 1
fi

base=""
if [[ "${PSOLOC_TIDY_ALL:-0}" != "1" ]]; then
  if [[ -n "${PSOLOC_TIDY_BASE:-}" ]]; then
    base=$(git rev-parse -q --verify "$PSOLOC_TIDY_BASE^{commit}") ||
      { echo "tidy: PSOLOC_TIDY_BASE=$PSOLOC_TIDY_BASE is not a commit" >&2; exit 1; }
  elif git rev-parse -q --verify 'HEAD~1^{commit}' >/dev/null; then
    base=$(git rev-parse HEAD~1)
  fi
fi
if [[ -n "$base" ]]; then
  # Committed changes since the base plus the working tree's, and new files.
  mapfile -t changed < <({ git diff --name-only --diff-filter=d "$base" -- '*.h' '*.cc';
                           git ls-files --others --exclude-standard -- '*.h' '*.cc'; } | sort -u)
  echo "tidy: files changed since $(git rev-parse --short "$base"): ${#changed[@]}"
else
  mapfile -t changed < <(git ls-files -- '*.h' '*.cc'; git ls-files --others --exclude-standard -- '*.h' '*.cc')
  echo "tidy: no base commit; checking every file (${#changed[@]})"
fi

# Sources in the compile database (generated protobuf code is not ours to lint).
mapfile -t compiled < <(python3 -c '
import json, sys
for entry in json.load(open(sys.argv[1])):
    print(entry["file"])' "$build/compile_commands.json" | grep -v '/proto/gen/' | sort -u)
declare -A in_db=()
for f in "${compiled[@]}"; do in_db["$f"]=1; done

declare -A selected=()
for f in "${changed[@]}"; do
  [[ -f "$f" ]] || continue
  if [[ "$f" == *.cc ]]; then
    [[ -n "${in_db[$root/$f]:-}" ]] && selected["$root/$f"]=1
  else
    # A header: its .cc pair, else every compiled source of its folder.
    pair="$root/${f%.h}.cc"
    if [[ -n "${in_db[$pair]:-}" ]]; then
      selected["$pair"]=1
    else
      folder="$root/${f%/*}"
      for c in "${compiled[@]}"; do
        if [[ "${c%/*}" == "$folder" ]]; then selected["$c"]=1; fi
      done
    fi
  fi
done
files=("${!selected[@]}")
if [[ ${#files[@]} -eq 0 ]]; then echo "tidy: no C++ sources to check"; exit 0; fi
echo "tidy: checking ${#files[@]} sources with $(clang-tidy --version | grep -m1 -o 'version [0-9.]*')"

log=$(mktemp)
trap 'rm -f "$log"' EXIT
# -quiet: only diagnostics. Each file runs in its own process, nproc at a time.
printf '%s\n' "${files[@]}" | sort |
  xargs -P "$(nproc)" -n 1 clang-tidy -p "$build" --quiet >"$log" 2>/dev/null || true
if grep -qE '(warning|error):' "$log"; then
  grep -E '(warning|error):' "$log" | sort -u
  echo "tidy: $(grep -cE '(warning|error):' "$log") diagnostic lines (above, deduplicated)" >&2
  exit 1
fi
echo "tidy: clean"
