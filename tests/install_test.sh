#!/usr/bin/env bash
# Installs the build into a scratch prefix and runs the installed `nspg`.
set -euo pipefail
build_dir="$1"
prefix="$build_dir/install-test"
rm -rf "$prefix"
cmake --install "$build_dir" --prefix "$prefix" > /dev/null
out="$("$prefix/bin/nspg" robot info centauro --json)"
grep -q '"nq": 46' <<< "$out"
echo "installed nspg runs"
