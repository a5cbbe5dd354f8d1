#!/usr/bin/env bash
# The README's demo command: set-up (scripts/setup.sh), then `cargo run --release -- demo`.
# Extra arguments go to `rps3 demo` (e.g. `bash scripts/demo.sh --out DIR --g 1 --h 2`).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
exec cargo run --release -- demo "$@"
