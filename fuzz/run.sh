#!/usr/bin/env bash
# Runs every fuzz target for a bounded time: fuzz/run.sh [SECONDS_PER_TARGET] [TARGET...]
# Uses `cargo fuzz` when installed (cargo install cargo-fuzz); otherwise builds the same
# libFuzzer binaries directly with the nightly toolchain and the sanitizer-coverage flags
# cargo-fuzz would pass. ASAN=1 adds AddressSanitizer (-Zsanitizer=address; its own target
# folder). NO_BUILD=1 runs the binaries already built there. Crashes land in
# fuzz/artifacts/<target>/.
# Prints, per target, the seconds run and libFuzzer's execution count.
set -u
cd "$(dirname "$0")"
SECS=${1:-60}
shift || true
TARGETS=${*:-verify_certificate verify_dkp verify_reach verify_dv verify_slice verify_cad3 verify_path verify_wall verify_aspects verify_aspect_walls verify_workspace_slice poly_parse rho_parse interval_kernel}
ASAN=${ASAN:-0}
if [ "$ASAN" = 1 ]; then
  export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-/tmp/target-trust-fuzz-asan}
else
  export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-/tmp/target-trust-fuzz}
fi
TRIPLE=x86_64-unknown-linux-gnu
if [ "${NO_BUILD:-0}" = 1 ]; then
  MODE=prebuilt
  BIN="$CARGO_TARGET_DIR/$TRIPLE/release"
elif cargo fuzz --version >/dev/null 2>&1; then
  MODE=cargo-fuzz
  if [ "$ASAN" = 1 ]; then SAN=address; else SAN=none; fi
  for t in $TARGETS; do cargo +nightly fuzz build --sanitizer $SAN -O "$t" || exit 2; done
  BIN="$CARGO_TARGET_DIR/$TRIPLE/release"
else
  MODE=direct
  export RUSTFLAGS="-Cpasses=sancov-module -Cllvm-args=-sanitizer-coverage-level=4 \
-Cllvm-args=-sanitizer-coverage-inline-8bit-counters -Cllvm-args=-sanitizer-coverage-pc-table \
-Cllvm-args=-sanitizer-coverage-trace-compares --cfg fuzzing -Cdebug-assertions -Coverflow-checks"
  if [ "$ASAN" = 1 ]; then RUSTFLAGS="$RUSTFLAGS -Zsanitizer=address"; fi
  cargo +nightly build --release --target $TRIPLE --bins || exit 2
  BIN="$CARGO_TARGET_DIR/$TRIPLE/release"
fi
echo "mode: $MODE, address sanitizer: $ASAN, $SECS s per target"
status=0
for t in $TARGETS; do
  mkdir -p "corpus/$t" "artifacts/$t"
  log=$(mktemp)
  # Work on a copy so the committed seed corpus stays small; -timeout flags slow inputs.
  work=$(mktemp -d)
  cp -r "corpus/$t/." "$work/"
  "$BIN/$t" "$work" -max_total_time="$SECS" -timeout=${TIMEOUT:-20} -rss_limit_mb=4096 -max_len=${MAX_LEN:-65536} \
    -artifact_prefix="artifacts/$t/" -print_final_stats=1 >"$log" 2>&1
  rc=$?
  execs=$(grep -m1 "stat::number_of_executed_units" "$log" | awk '{print $2}')
  speed=$(grep -m1 "stat::average_exec_per_sec" "$log" | awk '{print $2}')
  cov=$(grep -E "^#[0-9]+" "$log" | tail -1 | grep -o "cov: [0-9]*")
  echo "$t: exit $rc, executions ${execs:-?}, ${speed:-?}/s, ${cov:-}, corpus grew to $(ls "$work" | wc -l) inputs"
  if [ $rc -ne 0 ]; then
    status=1
    grep -m3 -E "panicked|ERROR|SUMMARY|Test unit written" "$log" | sed 's/^/    /'
  fi
  rm -rf "$work" "$log"
done
exit $status
