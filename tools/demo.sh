#!/usr/bin/env bash
# make demo: IFE on gdc_3ne, seed 0, results in results/demo/. Until the whole pipeline
# exists it runs the furthest stage that does and says so plainly.
set -euo pipefail
cd "$(dirname "$0")/.."
set +u; source .ws/devel/setup.bash; set -u
OUT=results/demo
mkdir -p "$OUT"
if placard-discovery run --help >/dev/null 2>&1 && placard-discovery run --help | grep -q -- --strategy; then
  placard-discovery run --world gdc_3ne --strategy ife --seed 0 --out "$OUT"
  exit $?
fi
echo "demo: the end-to-end runner (placard-discovery run) is not built yet."
if placard-discovery world --help 2>/dev/null | grep -q ' show'; then
  echo "demo: furthest stage available: the worlds. Drawing gdc_3ne to $OUT/map.png"
  placard-discovery world show gdc_3ne --out "$OUT/map.png"
else
  echo "demo: furthest stage available: the package skeleton; running its tests instead."
  exec bash tools/run_tests.sh
fi
