#!/usr/bin/env bash
# Behaviour fingerprint: runs every library engine (fast and full presets, 1200 and 2000 rpm),
# the MD13 default point with its traces, the strip test and the validation table, and prints one
# sha256 line per output file. Two builds behave identically when their fingerprints match:
#   scripts/fingerprint.sh target/release/tribograph > before.txt   (then after a change)
#   diff before.txt after.txt
set -euo pipefail
bin=${1:-target/release/tribograph}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$bin" run --out "$out/md13_default" >/dev/null
"$bin" run --preset full --report "$out/md13_full.html" --out "$out/md13_full" >/dev/null
for e in library/engines/*.yaml; do
  n=$(basename "$e" .yaml)
  for p in fast full; do
    for s in 1200rpm 2000rpm; do
      "$bin" run "lib:engines/$n.yaml" --preset "$p" --speed "$s" --json > "$out/$n-$p-$s.json"
    done
  done
done
"$bin" strip --out "$out/strip" --report "$out/strip/report.html" >/dev/null
"$bin" sweep --speed 1000rpm..2000rpm:500rpm --load 0.5,1 --out "$out/sweep" --report "$out/sweep/map.html" >/dev/null
"$bin" validate > "$out/validate.txt" || true
"$bin" resolve library/engines/volvo_md13.yaml > "$out/resolved_md13.yaml"
"$bin" schema > "$out/schema.json"
"$bin" list > "$out/list.txt"
(cd "$out" && find . -type f | sort | xargs sha256sum)
