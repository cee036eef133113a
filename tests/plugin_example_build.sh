#!/usr/bin/env bash
# Builds plugins/example as a plugin author outside this tree would, and runs its diagram:
# installs tandem into a temporary prefix, configures and builds the example against it with
# CMAKE_PREFIX_PATH, then runs diagrams/example.yaml with the installed bin/tandem and checks
# the final values of the summary. Prints how long the plugin took to configure and build.
# Usage: plugin_example_build.sh CMAKE BUILD_DIR EXAMPLE_DIR [CXX_COMPILER]
set -euo pipefail
cmake=$1
build=$2
example=$3
cxx=${4:-}

work=$(mktemp -d "${TMPDIR:-/tmp}/tandem_plugin_example.XXXXXX")
trap 'rm -rf "$work"' EXIT
# Runs a command quietly; shows its output if it fails.
quiet() {
  if ! "$@" >"$work/step.log" 2>&1; then
    echo "failed: $*" >&2
    cat "$work/step.log" >&2
    exit 1
  fi
}

quiet "$cmake" --install "$build" --prefix "$work/prefix"

start=$(date +%s.%N)
quiet "$cmake" -S "$example" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" \
  ${cxx:+"-DCMAKE_CXX_COMPILER=$cxx"}
configured=$(date +%s.%N)
quiet "$cmake" --build "$work/build"
built=$(date +%s.%N)
awk -v s="$start" -v c="$configured" -v b="$built" \
  'BEGIN { printf "example plugin: configure %.1f s, build %.1f s, total %.1f s\n", c - s, b - c, b - s }'

# The installed command finds the installed framework (RPATH $ORIGIN/../lib) and the plugin
# through TANDEM_PLUGIN_PATH.
cd "$work"
quiet env TANDEM_PLUGIN_PATH="$work/build" "$work/prefix/bin/tandem" run \
  "$example/diagrams/example.yaml" --no-log --summary "$work/summary.json"
cat "$work/step.log"
python3 - "$work/summary.json" <<'PYTHON'
import json, math, sys
final = json.load(open(sys.argv[1]))["final"]
limited, wave, switch = final["limited.y"][0], final["wave.y"][0], final["switch.y"][0]
# t = 1.55 s: the setpoint stepped to 1 at 0.5 s; rising at 0.5 units/s the limiter is halfway.
expected = 0.5 * (1.55 - 0.5) + 0.0005
assert math.isclose(limited, expected, abs_tol=1e-9), f"limited.y = {limited}, expected {expected}"
# The sine is below zero but above off_point (-0.5): the relay is still on since the last peak.
assert -0.5 < wave < 0, f"wave.y = {wave}"
assert switch == 1.0, f"switch.y = {switch}, expected on_value 1 (hysteresis)"
print(f"limited.y = {limited:.6g}, wave.y = {wave:.6g}, switch.y = {switch:g}: as expected")
PYTHON

# The example's own test, which runs the diagram through the imported target tandem::tandem.
quiet "$(dirname "$cmake")/ctest" --test-dir "$work/build" --output-on-failure
echo "ctest of the example: passed"
