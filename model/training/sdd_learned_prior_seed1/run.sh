#!/bin/bash
# resumable: rerun this script to continue (the learned prior is fitted once, before epoch 1)
cd /work/main
OMP_NUM_THREADS=1 .venv/bin/sfem-sumo train --data ../shared/sdd/train --val ../shared/sdd/val \
  --out model/training/sdd_learned_prior_seed1/sfem_gcn_sdd.pt --epochs 250 --lr-decay-epoch 150 \
  --set txp_agent_kernel=1 --set velocity_residual=true --set residual_steps=4 \
  --set prior_net_hidden=32 --set prior_net_layers=1 --set graph_mean=false --prior-epochs 15 --prior-lr 3e-3 \
  --seed 1 --threads 1 --quiet
