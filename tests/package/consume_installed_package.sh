#!/usr/bin/env bash
# Installs the harness from its build folder into a temporary prefix, then configures, builds and
# runs tests/package/ against it, as a project of its own would: find_package(RbcSph) and RbcSph::sph.
#   bash tests/package/consume_installed_package.sh BUILD_DIR
set -euo pipefail
build="$1"
here="$(cd "$(dirname "$0")" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
test -x "$work/prefix/bin/rbc-study"
test -f "$work/prefix/share/rbc-sph/postprocess/rbc_results.py"
test -f "$work/prefix/share/rbc-sph/prm/parachute.prm"
"$work/prefix/bin/rbc-study" --version
cmake -S "$here" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log"
cmake --build "$work/build" > "$work/build.log" || { cat "$work/build.log"; exit 1; }
"$work/build/poiseuille_startup"
