#!/usr/bin/env bash
# Times bench/gl/gl_workloads.c through Candela (candela-gl) and through Mesa's OSMesa on
# llvmpipe and softpipe, in one run on this machine, and prints a Markdown table (ms per frame;
# lower is better). Candela and llvmpipe run at 1 and at 2 threads (CANDELA_THREADS,
# LP_NUM_THREADS); softpipe has one.
#   bench/gl/run.sh [BUILD_DIR] [--size N] [--seconds S]
set -euo pipefail
build=${1:-build/release}
shift || true
dir="$build/bench-gl"
if [[ ! -x "$dir/gl_workloads_candela" || ! -x "$dir/gl_workloads_mesa" ]]; then
  echo "bench/gl/run.sh: $dir/gl_workloads_{candela,mesa} not built (cmake --build $build)" >&2
  exit 1
fi
args=("$@")
declare -A ms
run() { # label, then env assignments and the program
  local label=$1
  shift
  while read -r name frames per_frame _checksum; do
    ms["$label,$name"]=$per_frame
  done < <(env "$@" "${args[@]}")
}
run "Candela 1t" CANDELA_THREADS=1 "$dir/gl_workloads_candela"
run "Candela 2t" CANDELA_THREADS=2 "$dir/gl_workloads_candela"
run "llvmpipe 1t" GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=1 "$dir/gl_workloads_mesa"
run "llvmpipe 2t" GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=2 "$dir/gl_workloads_mesa"
run "softpipe" GALLIUM_DRIVER=softpipe "$dir/gl_workloads_mesa"

labels=("Candela 1t" "Candela 2t" "llvmpipe 1t" "llvmpipe 2t" "softpipe")
printf '| workload (ms/frame) |'
for l in "${labels[@]}"; do printf ' %s |' "$l"; done
printf '\n|---|'
for _ in "${labels[@]}"; do printf -- '---:|'; done
printf '\n'
"$dir/gl_workloads_candela" --list | while read -r name _; do
  printf '| %s |' "$name"
  for l in "${labels[@]}"; do printf ' %s |' "${ms["$l,$name"]:-n/a}"; done
  printf '\n'
done
