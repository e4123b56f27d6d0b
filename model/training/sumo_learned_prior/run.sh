#!/bin/bash
# resumable: rerun this script to continue
cd /work/main
OMP_NUM_THREADS=1 .venv/bin/sfem-sumo train --data artifacts/sumo_data/train/* --val artifacts/sumo_data/val/* \
  --out model/training/sumo_learned_prior/sfem_gcn_sumo.pt \
  --epochs 12 --lr-decay-epoch 8 --window-stride 40 --scene-radius 20 --max-scene 64 --select-on ADE \
  --set txp_agent_kernel=1 --set velocity_residual=true --set interaction_radius=20 \
  --set 'prior_mean_steps=[4,1,1,1,1,1]' --set 'prior_accel_damping=[0,0.5,0.5,0.75,0.25,0]' \
  --set prior_accel_lag=2 --set prior_net_hidden=64 --set prior_net_layers=2 --prior-epochs 10 \
  --mean-loss-weight 1.0 --seed 0 --threads 1 --quiet
