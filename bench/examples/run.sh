#!/usr/bin/env bash
# The program suite beside Mesa: every example program (examples/, built as <name>_candela and
# <name>_mesa from the same source) run whole, from process start to exit (library loading,
# context creation, drawing, glFinish/readback and the PNG it writes, the same code in both),
# through Candela and through Mesa's llvmpipe, at 1 and 2 threads. Best of RUNS runs each (the
# machine is shared: the best run is the one least disturbed). Prints a Markdown table with the
# Candela/llvmpipe ratios and their geometric means.
#   bench/examples/run.sh [BUILD_DIR] [RUNS]
set -euo pipefail
build=${1:-build/release}
runs=${2:-5}
dir="$build/examples"
if ! compgen -G "$dir/*_candela" >/dev/null; then
  echo "bench/examples/run.sh: no example programs in $dir (cmake --build $build)" >&2
  exit 1
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

best_ms() { # env assignments, then the program; prints the best wall time in ms
  local best=""
  for ((r = 0; r < runs; r++)); do
    local t0=$EPOCHREALTIME
    env "$@" "$out/image.png" >/dev/null 2>&1 || {
      echo "n/a"
      return
    }
    local t1=$EPOCHREALTIME
    best=$(awk -v b="$best" -v a="$t0" -v z="$t1" 'BEGIN { t = (z - a) * 1000;
      if (b == "" || t < b) printf "%.2f", t; else printf "%s", b }')
  done
  echo "$best"
}
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (a + 0 > 0 && b + 0 > 0) printf "%.2f", a / b; else printf "n/a" }'; }

printf '| program (ms, whole run) | Candela 1t | Candela 2t | llvmpipe 1t | llvmpipe 2t | Candela/llvmpipe 1t | Candela/llvmpipe 2t |\n'
printf '|---|---:|---:|---:|---:|---:|---:|\n'
sum1=0 sum2=0 count=0
for candela in "$dir"/*_candela; do
  name=$(basename "$candela" _candela)
  mesa="$dir/${name}_mesa"
  [[ -x $mesa ]] || continue
  c1=$(best_ms CANDELA_THREADS=1 "$candela")
  c2=$(best_ms CANDELA_THREADS=2 "$candela")
  m1=$(best_ms GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=1 "$mesa")
  m2=$(best_ms GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=2 "$mesa")
  r1=$(ratio "$c1" "$m1") r2=$(ratio "$c2" "$m2")
  printf '| %s | %s | %s | %s | %s | %s | %s |\n' "$name" "$c1" "$c2" "$m1" "$m2" "$r1" "$r2"
  if [[ $r1 != n/a && $r2 != n/a ]]; then
    sum1=$(awk -v s="$sum1" -v r="$r1" 'BEGIN { print s + log(r) }')
    sum2=$(awk -v s="$sum2" -v r="$r2" 'BEGIN { print s + log(r) }')
    count=$((count + 1))
  fi
done
if ((count > 0)); then
  awk -v a="$sum1" -v b="$sum2" -v n="$count" \
    'BEGIN { printf "| geometric mean | | | | | %.2f | %.2f |\n", exp(a / n), exp(b / n) }'
fi
