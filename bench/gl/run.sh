#!/usr/bin/env bash
# Times bench/gl/gl_workloads.c through Candela (candela-gl) and through Mesa's OSMesa on
# llvmpipe and softpipe, in one run on this machine, and prints a Markdown table (ms per frame;
# lower is better). Candela and llvmpipe run at 1 and at 2 threads (CANDELA_THREADS,
# LP_NUM_THREADS); softpipe has one.
#   bench/gl/run.sh [BUILD_DIR] [--size N] [--seconds S] [WORKLOAD ...]
# Then Candela's time over llvmpipe's at the same thread count (lower is better; the issues'
# targets are 0.5), with their geometric mean over the workloads run, and Candela's millions of
# fragments written per second (from an occlusion query over one more frame).
set -euo pipefail
build=${1:-build/release}
shift || true
dir="$build/bench-gl"
if [[ ! -x "$dir/gl_workloads_candela" || ! -x "$dir/gl_workloads_mesa" ]]; then
  echo "bench/gl/run.sh: $dir/gl_workloads_{candela,mesa} not built (cmake --build $build)" >&2
  exit 1
fi
args=("$@")
# Workload names among the arguments (not options or their values) select the table's rows.
only=""
opts=()
for ((i = 0; i < ${#args[@]}; i++)); do
  case ${args[i]} in
  --size | --seconds)
    opts+=("${args[i]}" "${args[i + 1]:-}")
    i=$((i + 1))
    ;;
  *) only+="${only:+|}${args[i]}" ;;
  esac
done
mapfile -t names < <("$dir/gl_workloads_candela" --list | grep -E "^(${only:-.*}) " | awk '{print $1}')
declare -A ms frags
# Each workload in a process of its own, as a program runs: Mesa keeps state across contexts in
# one process (llvmpipe's per-draw costs fall by 3x after another workload has run), so one
# process for all would make the rows depend on their order.
run() { # label, then env assignments and the program
  local label=$1
  shift
  local name frames per_frame _checksum fragments workload
  for workload in "${names[@]}"; do
    while read -r name frames per_frame _checksum fragments; do
      ms["$label,$name"]=$per_frame
      frags["$label,$name"]=${fragments:-0}
    done < <(env "$@" "${opts[@]}" "$workload")
  done
}
run "Candela 1t" CANDELA_THREADS=1 "$dir/gl_workloads_candela"
run "Candela 2t" CANDELA_THREADS=2 "$dir/gl_workloads_candela"
run "llvmpipe 1t" GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=1 "$dir/gl_workloads_mesa"
run "llvmpipe 2t" GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=2 "$dir/gl_workloads_mesa"
run "softpipe" GALLIUM_DRIVER=softpipe "$dir/gl_workloads_mesa"

labels=("Candela 1t" "Candela 2t" "llvmpipe 1t" "llvmpipe 2t" "softpipe")
printf '| workload (ms/frame) |'
for l in "${labels[@]}"; do printf ' %s |' "$l"; done
printf ' Candela/llvmpipe 1t | Candela/llvmpipe 2t | Candela 1t / 2t Mfragments/s |\n|---|'
for _ in "${labels[@]}"; do printf -- '---:|'; done
printf -- '---:|---:|---:|\n'
# The ratios (lower is better; 0.5 is twice as fast as llvmpipe) and their geometric means.
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (a > 0 && b > 0) printf "%.2f", a / b; else printf "n/a" }'; }
log_sum1=0 log_sum2=0 count=0
while read -r name _; do
  printf '| %s |' "$name"
  for l in "${labels[@]}"; do printf ' %s |' "${ms["$l,$name"]:-n/a}"; done
  r1=$(ratio "${ms["Candela 1t,$name"]:-0}" "${ms["llvmpipe 1t,$name"]:-0}")
  r2=$(ratio "${ms["Candela 2t,$name"]:-0}" "${ms["llvmpipe 2t,$name"]:-0}")
  # Fragments written a frame (an occlusion query's count) over the frame's time.
  mfps() { awk -v f="$1" -v m="$2" 'BEGIN { if (f > 0 && m > 0) printf "%.0f", f / m / 1000; else printf "n/a" }'; }
  printf ' %s | %s | %s / %s |\n' "$r1" "$r2" \
    "$(mfps "${frags["Candela 1t,$name"]:-0}" "${ms["Candela 1t,$name"]:-0}")" \
    "$(mfps "${frags["Candela 2t,$name"]:-0}" "${ms["Candela 2t,$name"]:-0}")"
  if [[ $r1 != n/a && $r2 != n/a ]]; then
    log_sum1=$(awk -v s="$log_sum1" -v r="$r1" 'BEGIN { print s + log(r) }')
    log_sum2=$(awk -v s="$log_sum2" -v r="$r2" 'BEGIN { print s + log(r) }')
    count=$((count + 1))
  fi
done < <("$dir/gl_workloads_candela" --list | grep -E "^(${only:-.*}) ")
if ((count > 0)); then
  printf '| geometric mean |'
  for _ in "${labels[@]}"; do printf ' |'; done
  awk -v a="$log_sum1" -v b="$log_sum2" -v n="$count" \
    'BEGIN { printf " %.2f | %.2f | |\n", exp(a / n), exp(b / n) }'
fi
