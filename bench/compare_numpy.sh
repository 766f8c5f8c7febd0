#!/usr/bin/env bash
# The batched campaign engine against the numpy baseline in one go: A -> B, 4096 runs over
# 0.5 s (5000 steps each), BM_CampaignBatched on 1 and 2 threads, then the baseline on one core.
# Prints both costs per run-step and their ratio. Usage: bench/compare_numpy.sh [BASELINE.py]
# (default bench/csmc_campaign_numpy.py, the reference program kept beside this script); needs a built Release tree
# (make build) and Debian's python3-numpy (scripts/deps.sh installs it).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
baseline="${1:-$root/bench/csmc_campaign_numpy.py}"
bench="$root/build/release/bench/smcv_bench"
[[ -x "$bench" ]] || { echo "compare_numpy: $bench not built (make build)" >&2; exit 2; }
[[ -f "$baseline" ]] || { echo "compare_numpy: baseline $baseline not found" >&2; exit 2; }
ours="$(mktemp)"
trap 'rm -f "$ours"' EXIT
"$bench" --benchmark_filter='BM_CampaignBatched/threads:[12]/batched:1/runs:4096' --benchmark_repetitions=3 \
  --benchmark_report_aggregates_only=true --benchmark_format=json > "$ours"
# OPENBLAS_CORETYPE / OPENBLAS_L2_SIZE, set on some machines for old OpenBLAS builds, slow a current numpy.
numpy="$(env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE /usr/bin/python3 "$baseline" 4096 0.5)"
/usr/bin/python3 - "$ours" "$numpy" <<'PY'
import json, sys
ours = json.load(open(sys.argv[1]))
numpy = json.loads(sys.argv[2])["ns_per_run_step"]
print(f"numpy baseline (1 core):        {numpy:8.2f} ns per run-step")
for b in ours["benchmarks"]:
    if b.get("aggregate_name") != "median":
        continue
    threads = b["name"].split("threads:")[1].split("/")[0]
    ns = b["ns_per_run_step"]
    print(f"smcverify batched, {threads} thread(s): {ns:8.2f} ns per run-step   numpy / smcverify = {numpy / ns:5.1f}x")
PY
