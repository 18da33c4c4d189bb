#!/usr/bin/env bash
# Creates the project-local virtual environment .venv with the pinned C++ wheels
# (Pinocchio, Coal, qpOASES, ProxSuite, eiquadprog, example-robot-data, Eigen, Boost) and
# CoACD (its C library lib_coacd.so, loaded by nspg for convex decompositions).
set -euo pipefail
cd "$(dirname "$0")/.."
VENV=.venv
STAMP="$VENV/.requirements.sha256"
want="$(sha256sum requirements.txt | cut -d' ' -f1)"
if [ -f "$STAMP" ] && [ "$(cat "$STAMP")" = "$want" ]; then
  exit 0
fi
PY="${PYTHON:-python3}"
[ -x "$VENV/bin/python" ] || "$PY" -m venv "$VENV"
"$VENV/bin/python" -m pip install --quiet --disable-pip-version-check --no-input -r requirements.txt
echo "$want" > "$STAMP"
