#!/usr/bin/env bash
# find_package(nspg) from an install: installs the build into a scratch prefix, configures and
# builds tests/find_package/ (a project of its own) against it, and runs its program.
# Usage: find_package_test.sh BUILD_DIR [COMPILER_LAUNCHER]
set -euo pipefail
build_dir="$(cd "$1" && pwd)"
launcher="${2:-}"
here="$(cd "$(dirname "$0")" && pwd)"
work="$build_dir/find-package-test"
rm -rf "$work"
cmake --install "$build_dir" --prefix "$work/prefix" > /dev/null
args=(-S "$here/find_package" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release
      -DCMAKE_PREFIX_PATH="$work/prefix")
[ -n "$launcher" ] && args+=(-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher")
cmake "${args[@]}" > "$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" > "$work/build.log" || { cat "$work/build.log"; exit 1; }
"$work/build/consumer"
echo "find_package(nspg) consumer built and ran"
