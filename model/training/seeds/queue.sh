#!/usr/bin/env bash
# Training seeds 1 and 2 of SFEM-GCN (the paper model) and its three ablations, 60 epochs with the
# lr decay at 40 as the shipped seed-0 checkpoints (model/sfem_gcn_sdd_paper.pt, *_wo_{pg,vg,sg}.pt).
# Resumable: rerun it; finished runs are skipped, a killed one resumes from its last epoch.
# Usage: bash model/training/seeds/queue.sh LANE NLANES   (e.g. "0 1" for one lane, "0 2" and "1 2" for two)
set -euo pipefail
lane=${1:-0}; lanes=${2:-1}
here=$(dirname "$0")
i=0
for seed in 1 2; do
  for variant in sfem wo_pg wo_vg wo_sg; do
    if (( i++ % lanes != lane )); then continue; fi
    case $variant in
      sfem) set_args=() ;;
      wo_pg) set_args=(--set use_position_graph=false) ;;
      wo_vg) set_args=(--set use_velocity_graph=false) ;;
      wo_sg) set_args=(--set use_semantic_graph=false) ;;
    esac
    out="$here/${variant}_seed$seed/sfem_gcn_sdd.pt"
    log="$here/${variant}_seed$seed/sfem_gcn_sdd.log.csv"
    mkdir -p "$(dirname "$out")"
    if [[ -f "$log" ]] && [[ $(tail -1 "$log" | cut -d, -f1) == 60 ]]; then continue; fi
    .venv/bin/sfem-sumo train --data ../shared/sdd/train --val ../shared/sdd/val --out "$out" \
      --epochs 60 --lr-decay-epoch 40 --seed "$seed" --threads 1 --quiet "${set_args[@]}"
  done
done
