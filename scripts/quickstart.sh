#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to a result:
#   bash scripts/quickstart.sh run    install, build, run the main job: `verify` (every study's quick variant, one report)
#   bash scripts/quickstart.sh test   install, build, run the whole test suite (what CI runs)
set -euo pipefail
cd "$(dirname "$0")/.."

mode="${1:-run}"
case "$mode" in run|test) ;; *) echo "usage: $0 [run|test]" >&2; exit 2 ;; esac

bash scripts/install-dependencies.sh
cmake --preset release
cmake --build --preset release

if [ "$mode" = run ]; then
  ./build/bin/rbc-study run verify --output results/verify
else
  ctest --preset release -j 2
fi
