#!/usr/bin/env bash
# Runs the libFuzzer harnesses of tests/fuzz for SECONDS each (default 60).
#   tools/fuzz.sh [SECONDS] [TARGET...]      targets: carmen rawlog relations
#                                            graphml ini scip (default: all)
# Needs a Clang build with -DGBARAM_FUZZ=ON in ./build-asan (GBARAM_FUZZ_BUILD
# to use another folder; .ci/run makes it). New inputs go to
# <build>/fuzz/<target>/corpus (kept between runs), crashes, leaks, timeouts
# and OOMs to <build>/fuzz/<target>/artifacts/ (copy them to
# tests/fuzz/regressions/<target>/). tests/fuzz/dict/<target>.dict, if there,
# is the target's libFuzzer dictionary (keywords it mutates with). Exit 1 if
# a target failed, except those named in GBARAM_FUZZ_ALLOW_FAIL
# (space-separated; reported, not fatal). GBARAM_FUZZ_JOBS: how many
# targets run at a time (default 1).
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-60}
[[ "$secs" =~ ^[0-9]+$ ]] || { echo "usage: tools/fuzz.sh [SECONDS] [TARGET...]" >&2; exit 2; }
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(carmen rawlog relations graphml ini scip)
build=${GBARAM_FUZZ_BUILD:-build-asan}
# shellcheck source=tools/sanitizers/env.sh
source tools/sanitizers/env.sh
allow=" ${GBARAM_FUZZ_ALLOW_FAIL:-} "

# One target's run: its log in <build>/fuzz/<target>/last.log, its exit
# status in .../rc.
fuzz_one() {
  local t=$1 exe="$build/tests/fuzz/fuzz_$1" work="$build/fuzz/$1"
  local dict=() seed=() rc=0
  [ -f "tests/fuzz/dict/$t.dict" ] && dict=(-dict="tests/fuzz/dict/$t.dict")
  [ -n "${GBARAM_FUZZ_SEED:-}" ] && seed=(-seed="$GBARAM_FUZZ_SEED")
  # First folder: where new inputs go; second: the seeds (read only).
  # `timeout`: libFuzzer's own timeout handling can hang under ASan (seen
  # once: after its 10 s alarm the target waited on a futex for good, its
  # llvm-symbolizer child still running), and a hung target must fail the
  # run, not stall it: exit 124 after 3 x SECONDS + 60 s (137 if the TERM
  # is ignored).
  timeout --kill-after=10 $((3 * secs + 60)) \
    "$exe" -max_total_time="$secs" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
    "${seed[@]}" "${dict[@]}" -artifact_prefix="$work/artifacts/" "$work/corpus" \
    "tests/fuzz/corpus/$t" > "$work/last.log" 2>&1 || rc=$?
  echo "$rc" > "$work/rc"
}

# GBARAM_FUZZ_JOBS targets run at a time (default 1; .ci/run uses one per
# core). Each is a single libFuzzer process, so the results do not depend
# on it.
jobs=${GBARAM_FUZZ_JOBS:-1}
[[ "$jobs" =~ ^[1-9][0-9]*$ ]] || { echo "fuzz.sh: GBARAM_FUZZ_JOBS must be a positive integer" >&2; exit 2; }
for t in "${targets[@]}"; do
  exe="$build/tests/fuzz/fuzz_$t"
  [ -x "$exe" ] || { echo "fuzz.sh: $exe not built (cmake -DGBARAM_FUZZ=ON, target gbaram_fuzzers)" >&2; exit 2; }
  mkdir -p "$build/fuzz/$t/corpus" "$build/fuzz/$t/artifacts"
  rm -f "$build/fuzz/$t/rc"
done
running=0
for t in "${targets[@]}"; do
  echo "== fuzz $t for ${secs}s"
  fuzz_one "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then
    wait -n || true
    running=$((running - 1))
  fi
done
wait

failed=0
summary=()
for t in "${targets[@]}"; do
  work="$build/fuzz/$t"
  log="$work/last.log"
  rc=$(cat "$work/rc" 2> /dev/null || echo "no status")
  echo "== fuzz $t:"
  grep -E '^(#[0-9]+[[:space:]]+DONE|stat::number_of_executed_units|stat::new_units_added)' "$log" || true
  if [ "$rc" = 0 ]; then
    summary+=("$t ok")
    continue
  fi
  what=$(grep -m1 -oE 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer): [a-z-]+|runtime error: .*|gbaram fuzz property failed: .*' "$log" || echo "exit $rc")
  case "$rc" in 124 | 137) what="hung, killed after $((3 * secs + 60)) s; last input not saved; $what" ;; esac
  echo "--- fuzz $t FAILED ($what); the input is in $work/artifacts/:"
  ls "$work/artifacts/" | tail -n 3
  grep -B2 -A25 -m1 -E 'ERROR: |runtime error:|property failed' "$log" | head -n 40
  if [[ "$allow" == *" $t "* ]]; then
    summary+=("$t FAILED (allowed: GBARAM_FUZZ_ALLOW_FAIL)")
  else
    summary+=("$t FAILED")
    failed=1
  fi
done
echo "== fuzz summary: ${summary[*]/%/;}"
exit "$failed"
