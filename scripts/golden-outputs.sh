#!/usr/bin/env bash
# Every output the shipped models, recordings and campaign produce, written to one folder, so
# that a refactoring can be checked byte for byte:
#
#   scripts/golden-outputs.sh /tmp/before            # on the old commit
#   scripts/golden-outputs.sh /tmp/after             # on the new one
#   diff -r /tmp/before /tmp/after && echo identical
#
# or `scripts/same-outputs.sh REF`, which builds REF in a scratch worktree and does both.
# BIN overrides the binary (default target/release/rotormodal, built if missing).
set -euo pipefail
out=${1:?usage: golden-outputs.sh OUTDIR}
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${BIN:-$root/target/release/rotormodal}
[ -x "$bin" ] || (cd "$root" && cargo build --release --quiet)
mkdir -p "$out"
out=$(cd "$out" && pwd)
cd "$root"
r() { # name, then the arguments; stdout, stderr and the exit code all kept
    local name=$1; shift
    local rc=0
    "$bin" "$@" >"$out/$name.out" 2>"$out/$name.err" || rc=$?
    echo "$rc" >"$out/$name.rc"
}
rec=recordings/exciter
free=materials.armature.youngs_modulus,materials.armature.density,sleeves.armature.contact.k_w,sleeves.armature.contact.k_theta
for m in models/*.toml; do
    b=$(basename "$m" .toml)
    for f in text json csv markdown; do r "modes-$b-$f" modes "$m" --count 8 --format "$f"; done
    r "modes-$b-indicators" modes "$m" --count 5 --indicators --format json
    r "compare-$b" compare "$m"
    r "compare-$b-json" compare "$m" --format json
done
r modes-shapes modes models/exciter.toml --count 4 --shapes "$out/shapes.csv" --plot "$out/shapes.svg"
r scan scan models/exciter.toml --fmax 700 --points 300 --plot "$out/scan.svg"
r spectrum spectrum $rec/hit-A.csv --fmax 1000 --out "$out/spectrum-A.csv" --plot "$out/spectrum-A.svg"
for f in text json csv markdown; do
    r "peaks-$f" peaks $rec/hit-A.csv $rec/hit-B.wav $rec/hit-C.wav --fmax 1000 --format "$f"
done
for f in text json markdown; do
    r "identify-$f" identify models/exciter.toml --measured $rec/table2.csv --free $free \
        --bounds materials.armature.youngs_modulus=10e9:130e9 \
        --bounds materials.armature.density=3000:9000 --format "$f"
done
F=103.1,173.4,232.8,389.1,610.9
s() { r "synth-$1" synth models/exciter.toml --hit "$2" --response 3.12 --frequencies $F \
        --damping 0.008 --fs 2560 --duration 12 --hits 3 --pulse-ms 1 --force 2000 \
        --noise-db 50 --format "$3" --seed "$4" --out "$out/synth-$1.$5"; }
s A 0.02 csv 11 csv
s B 1.57 wav16 12 wav
s C 3.12 wav16 13 wav
s C24 3.12 wav24 13 wav
s Cf 3.12 wavf32 13 wav
for f in text json; do
    r "campbell-$f" campbell models/exciter-bearings.toml --speeds 0:3600:7 --fmax 400 --against fe --format "$f"
done
r campbell-plot campbell models/exciter-bearings.toml --speeds 0:3600:7 --fmax 400 --plot "$out/campbell.svg"
for f in text json csv markdown; do r "run-$f" run $rec/test.toml --quiet --format "$f"; done
r run-report run $rec/test.toml --quiet --out "$out/report"
# the report names its own folder; the path differs between runs, not the content
find "$out" -type f \( -name '*.out' -o -name '*.err' -o -name '*.html' -o -name '*.md' -o -name '*.json' \) \
    -exec sed -i "s#$out#OUT#g" {} +
echo "$(find "$out" -type f | wc -l) files in $out"
