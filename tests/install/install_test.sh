#!/usr/bin/env bash
# Installs rled from the build tree into a scratch prefix, then configures, builds and
# runs a project outside the tree that finds it with find_package(rled CONFIG).
# Usage: install_test.sh <rled build dir> <scratch dir> [extra cmake arguments...]
set -euo pipefail
build_dir=$1
scratch=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$scratch"
cmake --install "$build_dir" --prefix "$scratch/prefix" > "$scratch.install.log"
cmake -S "$here/outside_project" -B "$scratch/build" -G Ninja -DCMAKE_PREFIX_PATH="$scratch/prefix" "$@" > "$scratch.configure.log"
cmake --build "$scratch/build" > "$scratch.build.log"
output=$("$scratch/build/outside")
if [ "$output" != "6" ]; then
  echo "install_test: the outside project printed '$output', expected 6" >&2
  exit 1
fi
echo "install_test: find_package(rled CONFIG) from outside works"
