#!/usr/bin/env bash
# The sanitizer and fuzzing checks CI runs after the ordinary build and tests
# (docs/reliability.md): the `asan` preset's fast tests and a small run, then each libFuzzer
# target for FUZZ_SECONDS on a copy of its seed corpus. Exits non-zero on any finding.
# Needs scripts/install-deps.sh and scripts/install-ci-tools.sh. Writes only build-asan/,
# build-fuzz/ and a temporary folder (printed, kept when something is found).
#   JOBS=2 FUZZ_SECONDS=60 scripts/check-sanitizers.sh
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${JOBS:-2}
fuzz_seconds=${FUZZ_SECONDS:-60}
work=$(mktemp -d "${TMPDIR:-/tmp}/packsim-sanitizers.XXXXXX")
echo "check-sanitizers: temporary files in $work"
step() { echo "check-sanitizers: $* ($(date +%T))"; }

step "asan: build"
cmake --preset asan > "$work/asan-configure.log"
cmake --build build-asan -j"$jobs"

# Every test but the stability cases (label stability: minutes of physics each, in Release)
# and the Python tests (the module is not built: an ASan extension cannot load into Debian's
# python3). 3 to 5 minutes with -j2; the slowest, Interrupt.ASweepKilledHard..., takes 30 to
# 90 s (24 s in Release).
step "asan: fast tests"
ctest --test-dir build-asan -LE 'stability|python' --output-on-failure -j"$jobs"

# A small run, and its packing analysed and drawn as a user would next.
step "asan: a small run, analysed and rendered"
build-asan/packsim run scenarios/hsp-spheres.toml --set particles.count=40 --out "$work/run" > "$work/run.log"
build-asan/packsim analyze "$work/run/packing.dump" --scenario scenarios/hsp-spheres.toml \
  --json "$work/analysis.json" --dump "$work/labelled.dump" >> "$work/run.log"
build-asan/packsim render "$work/labelled.dump" --color-by structure --size 320x240 -o "$work/packing.png" >> "$work/run.log"
tail -n 4 "$work/run.log"

step "fuzz: build"
cmake --preset fuzz > "$work/fuzz-configure.log"
cmake --build build-fuzz -j"$jobs" --target fuzz_scenario fuzz_dump fuzz_mesh

# From the repository root (a seed scenario names assets/hsp.stl); new inputs go to the
# corpus copy, crash reproducers to $work/artifacts.
mkdir -p "$work/artifacts"
for target in scenario dump mesh; do
  step "fuzz: $target for ${fuzz_seconds} s"
  cp -r "tests/fuzz/corpus/$target" "$work/corpus-$target"
  dict=()
  [ -f "tests/fuzz/$target.dict" ] && dict=(-dict="tests/fuzz/$target.dict")
  if ! "build-fuzz/fuzz_$target" "${dict[@]}" -max_len=4096 -timeout=10 -rss_limit_mb=4096 \
       -max_total_time="$fuzz_seconds" -print_final_stats=1 -artifact_prefix="$work/artifacts/$target-" \
       "$work/corpus-$target" > "$work/fuzz-$target.log" 2>&1; then
    tail -n 60 "$work/fuzz-$target.log"
    echo "check-sanitizers: fuzz_$target found a problem; the input is in $work/artifacts:" >&2
    ls -l "$work/artifacts" >&2
    exit 1
  fi
  grep -E '^stat::number_of_executed_units|^stat::peak_rss_mb|^#[0-9]+.*DONE' "$work/fuzz-$target.log" || true
done
rm -rf "$work"
step "done: no finding"
