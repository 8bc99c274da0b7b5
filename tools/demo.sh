#!/usr/bin/env bash
# make demo: Interruptable Frontier Exploration on gdc_3ne, seed 0, in the MuJoCo
# simulator, with a progress bar; results in results/demo/ (report.md, map.png,
# semantic_map.yaml, metrics.json, trajectory.csv) and a short table at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
set +u; source .ws/devel/setup.bash; set -u
OUT=results/demo
rm -rf "$OUT"
placard-discovery run --world gdc_3ne --strategy ife --seed 0 --out "$OUT"
echo
echo "demo: report $OUT/report.md, picture $OUT/map.png, semantic map $OUT/semantic_map.yaml"
# ... and ends as a user would go on: "go to" one room it found, on the map it made
ROOM=$(.venv/bin/python -c 'import sys, yaml; ps = [p["text"] for p in yaml.safe_load(open(sys.argv[1]))["placards"] if p.get("text")]; print(ps[len(ps) // 2] if ps else "")' "$OUT/semantic_map.yaml")
if [ -n "$ROOM" ]; then
  placard-discovery goto --world gdc_3ne --map "$OUT/semantic_map.yaml" --room "$ROOM" --json "$OUT/goto.json"
fi
