#!/usr/bin/env bash
# Installs the built engine into a scratch prefix and builds + runs a consumer project against it.
# Usage: check_install.sh <build-dir> <scratch-dir> [compiler flags of the build, e.g. sanitizers]
set -euo pipefail
build=$1
scratch=$2
flags=${3:-}
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$scratch"
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
cmake -S "$here/consumer" -B "$scratch/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$scratch/prefix" \
      -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" >/dev/null
cmake --build "$scratch/consumer" >/dev/null
LD_LIBRARY_PATH="$scratch/prefix/lib:${LD_LIBRARY_PATH:-}" "$scratch/consumer/consumer"
# The installed command line runs from the prefix on its own (no LD_LIBRARY_PATH: the install RPATH).
env -u LD_LIBRARY_PATH "$scratch/prefix/bin/rotorsim" --help >/dev/null
# The installed aerofoil data is complete: one dynamic-stall cycle from share/rotorsim alone (the CLI falls
# back to that directory when the source tree it was built from is gone).
env -u LD_LIBRARY_PATH "$scratch/prefix/bin/rotorsim" aero --airfoil-dir "$scratch/prefix/share/rotorsim/config/airfoils" \
    --airfoil naca0012 --alpha "10+10*sin" --k 0.1 --mach 0.3 --cycles 1 --out "$scratch/loop.csv" >/dev/null
test "$(wc -l < "$scratch/loop.csv")" -gt 40
