#!/usr/bin/env bash
# A long fuzz campaign in chunks (docs/fuzzing.md): each chunk is one run of the fuzz test
# binary over sequences FIRST..FIRST+CHUNK, its summary line appended to OUT/summary.txt, so
# a campaign stopped half-way keeps what it ran and can be resumed with START.
#   scripts/fuzz_campaign.sh SEED CALLS START END [CHUNK] [OUT]
set -euo pipefail
seed=${1:?seed} calls=${2:?calls} start=${3:?start} end=${4:?end}
chunk=${5:-5000}
out=${6:-target/fuzz-campaign}
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
cargo build --release --test fuzz >/dev/null 2>&1 || cargo build --release --test fuzz
exe=$(cargo test --release --test fuzz --no-run --message-format=json 2>/dev/null |
    python3 -c 'import json,sys
for l in sys.stdin:
    m=json.loads(l)
    if m.get("reason")=="compiler-artifact" and m.get("executable") and m["target"]["name"]=="fuzz": print(m["executable"])')
mkdir -p "$out"
# The campaign runs its own copy: a rebuild of the tree while it runs must not change the
# binary its later chunks (and their child processes) execute.
cp "$exe" "$out/fuzz-bin"
exe=$out/fuzz-bin
first=$start
while [ "$first" -lt "$end" ]; do
    last=$((first + chunk < end ? first + chunk : end))
    log="$out/chunk-$seed-$first.txt"
    FUZZ_SEED=$seed FUZZ_CALLS=$calls FUZZ_FIRST=$first FUZZ_SEQUENCES=$last \
        FUZZ_TIMEOUT_SCALE=${FUZZ_TIMEOUT_SCALE:-4} "$exe" >"$log" 2>&1 || true
    echo "$(date -u +%FT%TZ) $first..$last: $(grep '^fuzz: seed' "$log" || echo 'no summary: see '"$log")" >>"$out/summary.txt"
    grep '^fuzz failure' "$log" >>"$out/summary.txt" || true
    first=$last
done
