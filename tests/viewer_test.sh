#!/usr/bin/env bash
# ctest: the browser viewer of a shipped scenario's result. Runs `nspg run` on the scenario,
# checks that viewer/dist matches its sources, opens DIR/index.html from file:// in headless
# Chromium (viewer/test/viewer.test.mjs: scene contents, no console error, slider, play,
# toggles; screenshot BUILD/viewer-NAME.png), then `nspg view --serve` over HTTP
# (viewer/test/serve.test.mjs). For the default scenario (centauro_corridor), also the page of
# its run with transitions made by hand (tests/test_viewer_trajectory.cpp writes it; `nspg run`
# does not check transitions yet): the trajectory played in real time, its infeasible interval,
# split and waypoint (screenshot BUILD/viewer-NAME-trajectory.png).
#   tests/viewer_test.sh BUILD_DIR SCENARIO
set -euo pipefail
build=$(cd "$1" && pwd)
root=$(cd "$(dirname "$0")/.." && pwd)
scenario="$root/$2"
name=$(basename "$scenario" .yaml)
out="$build/viewer-test/$name"

if [ ! -d "$root/viewer/node_modules/playwright-core" ]; then
  echo "viewer/node_modules is missing: run 'make viewer-deps' (npm ci in viewer/)" >&2
  exit 1
fi
export CHROMIUM="${CHROMIUM:-/usr/bin/chromium}"
if [ ! -x "$CHROMIUM" ]; then
  echo "$CHROMIUM not found: run 'sudo scripts/install-system-deps.sh' (Debian's chromium)" >&2
  exit 1
fi

rm -rf "$out"
# An iteration budget, no timeout: the page shows the same run on any machine, under any load.
"$build/nspg" run "$scenario" --out "$out" --quiet --timeout 0 --max-iterations 2000
# Node and Chromium are not built with the sanitizers; an ASan nspg passes LSAN_OPTIONS on.
export LSAN_OPTIONS="${LSAN_OPTIONS:+$LSAN_OPTIONS:}detect_leaks=0"
node "$root/viewer/scripts/build.mjs" --check
node "$root/viewer/test/viewer.test.mjs" "$out" "$build/viewer-$name.png"

if [ "$name" = centauro_corridor ]; then
  traj_out="$build/viewer-test/$name-trajectory"
  rm -rf "$traj_out"
  NSPG_VIEWER_TRAJECTORY_OUT="$traj_out" NSPG_VIEWER_TRAJECTORY_SCENARIO="$scenario" \
    "$build/tests/test_viewer_trajectory" --gtest_filter=ViewerTrajectory.PageOfARunWithTransitions
  node "$root/viewer/test/viewer.test.mjs" "$traj_out" "$build/viewer-$name-trajectory.png"
fi

# `nspg view` rewrites the viewer from result.json alone, and serves it.
view_out="$build/viewer-test/$name-view"
rm -rf "$view_out"
"$build/nspg" view "$out/result.json" --out "$view_out" | tee "$view_out.log"
grep -q "^viewer file://$view_out/index.html" "$view_out.log"
cmp "$out/nspg-viewer.js" "$view_out/nspg-viewer.js"
log="$view_out.serve.log"
: > "$log"  # there before the server's shell opens it: the loop below reads it at once
"$build/nspg" view "$out/result.json" --out "$view_out" --serve --port 0 > "$log" 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null || true' EXIT
port=""
for _ in $(seq 1 600); do
  port=$(sed -n 's|^serving http://127.0.0.1:\([0-9]*\)/.*|\1|p' "$log")
  [ -n "$port" ] && break
  kill -0 "$server" 2>/dev/null || { cat "$log"; exit 1; }
  sleep 0.1
done
[ -n "$port" ] || { echo "nspg view --serve did not start" >&2; cat "$log"; exit 1; }
node "$root/viewer/test/serve.test.mjs" "$port" "$view_out"
kill -INT "$server"
wait "$server"
trap - EXIT
grep -q "^stopped" "$log"
echo "viewer test of $name: passed"
