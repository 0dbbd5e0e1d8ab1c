#!/usr/bin/env bash
# A frozen build of one commit of this repository, for the bench to measure the working build
# against in one run (`rbc-study run bench --set baseline=DIR/source/build/bin/rbc-study`):
#   bash scripts/frozen-build.sh COMMIT DIR
# The commit is checked out in DIR/source, a clone sharing this repository's objects (so that its
# `rbc-study --version` names the commit), and built in DIR/source/build with the release preset,
# rbc-study only; the last line printed is the binary's path. The compiler cache, where installed,
# is keyed on paths relative to the source (CCACHE_BASEDIR), so that a second frozen build shares
# the work of the first.
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: $0 COMMIT DIR" >&2
  exit 2
fi
commit="$1"
dir="$2"
repository="$(cd "$(dirname "$0")/.." && pwd)"
if ! full="$(git -C "$repository" rev-parse --verify --quiet "$commit^{commit}")"; then
  echo "$0: COMMIT = '$commit': not a commit of $repository; allowed: a commit, tag or branch name" >&2
  exit 2
fi
if [ -e "$dir/source" ]; then
  echo "$0: DIR = '$dir': $dir/source exists already; allowed: a folder without a source/ in it" >&2
  exit 2
fi
mkdir -p "$dir"
git clone --quiet --shared --no-checkout "$repository" "$dir/source"
git -C "$dir/source" checkout --quiet --detach "$full"
cd "$dir/source"
export CCACHE_BASEDIR="$(pwd)"
cmake --preset release > configure.log
cmake --build --preset release --target rbc-study > build.log
echo "$(pwd)/build/bin/rbc-study"
