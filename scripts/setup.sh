#!/usr/bin/env bash
# One set-up step for a fresh machine, shared by the README's two commands (scripts/demo.sh and
# .ci/run). rps3 links the system GMP and MPFR (gmp-mpfr-sys with `use-system-libs`, see
# Cargo.toml), so their headers must be present before cargo builds anything; otherwise
# gmp-mpfr-sys's build script fails with "mpfr.h: No such file or directory" and a panic.
#
# What it does: looks for gmp.h and mpfr.h with the C compiler cargo will use. If one is
# missing and apt-get is usable (root, or sudo without a password), installs libgmp-dev and
# libmpfr-dev. Otherwise prints one line naming the command to run and exits 1.
# It never builds anything. Safe to run again.
#
# Test hooks (tests/cli/ci_setup_script.rs): RPS3_SETUP_CC overrides the compiler used for the probe,
# RPS3_SETUP_NO_APT=1 behaves as if apt-get were unavailable.
set -uo pipefail

cc_bin=${RPS3_SETUP_CC:-${CC:-cc}}

have_header() {
  # Preprocess a one-line file that includes the header: the same check the build script makes.
  printf '#include <%s>\n' "$1" | "$cc_bin" -E -x c - >/dev/null 2>&1
}

missing=()
if ! command -v "$cc_bin" >/dev/null 2>&1; then
  echo "rps3 setup: no C compiler ('$cc_bin') found; install one (Debian: apt-get install gcc) and run again" >&2
  exit 1
fi
have_header gmp.h || missing+=(libgmp-dev)
have_header mpfr.h || missing+=(libmpfr-dev)
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

install_cmd="apt-get install -y ${missing[*]}"
sudo_cmd=""
can_apt=0
if [ "${RPS3_SETUP_NO_APT:-0}" != 1 ] && command -v apt-get >/dev/null 2>&1; then
  if [ "$(id -u)" = 0 ]; then
    can_apt=1
  elif command -v sudo >/dev/null 2>&1 && sudo -n true >/dev/null 2>&1; then
    can_apt=1; sudo_cmd="sudo"
  fi
fi
if [ $can_apt = 0 ]; then
  echo "rps3 setup: the GMP/MPFR headers are missing (${missing[*]}); install them first, e.g. 'sudo $install_cmd' (Debian/Ubuntu) or 'brew install gmp mpfr' (macOS), then run again" >&2
  exit 1
fi
echo "rps3 setup: installing ${missing[*]} (the headers rug links against)" >&2
export DEBIAN_FRONTEND=noninteractive
if ! { $sudo_cmd apt-get update -qq && $sudo_cmd apt-get install -y -qq "${missing[@]}"; } >&2; then
  echo "rps3 setup: '$install_cmd' failed; run it by hand and try again" >&2
  exit 1
fi
for h in gmp.h mpfr.h; do
  if ! have_header "$h"; then
    echo "rps3 setup: $h still not found after installing ${missing[*]}; check your compiler's include path" >&2
    exit 1
  fi
done
exit 0
