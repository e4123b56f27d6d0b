#!/usr/bin/env bash
# The road head of model/sfem_gcn_sumo.pt (docs/road.md), from the repository root. The graph
# network is the previous checkpoint's, unchanged; only the head is fitted. ~20 min of SUMO and
# ~3 min of fitting on a quiet 2-core machine.
set -euo pipefail
S=artifacts/synth
sfem-sumo synth $S --networks 30 --seed 0 --split 20,5,5
cfg() { python3 -c "import json,sys;d=json.load(open('$S/splits.json'));print(' '.join('$S/'+d['sumocfg'][n] for n in d[sys.argv[1]][int(sys.argv[2]):int(sys.argv[3])]))" "$@"; }
B="sumo_scenarios/crossroads/crossroads.sumocfg sumo_scenarios/roundabout/roundabout.sumocfg sumo_scenarios/bus_corridor/bus_corridor.sumocfg sumo_scenarios/campus/campus.sumocfg"
sfem-sumo road-data $(cfg train 0 5) --seeds 0 --duration 600 --out artifacts/road/train_synth_a.npz
sfem-sumo road-data $(cfg train 5 10) --seeds 0 --duration 600 --out artifacts/road/train_synth_b.npz
sfem-sumo road-data $B --seeds 0:2 --duration 600 --out artifacts/road/train_bundled.npz
sfem-sumo road-data $(cfg val 0 5) --seeds 0 --duration 600 --out artifacts/road/val_synth.npz
sfem-sumo road-data $B --seeds 6 --duration 600 --out artifacts/road/val_bundled.npz
# the checkpoint before the head: git show 8f8c777:model/sfem_gcn_sumo.pt > /tmp/sfem_gcn_sumo_noroad.pt
sfem-sumo train-road --train artifacts/road/train_synth_a.npz artifacts/road/train_synth_b.npz artifacts/road/train_bundled.npz \
    --val artifacts/road/val_synth.npz artifacts/road/val_bundled.npz --checkpoint /tmp/sfem_gcn_sumo_noroad.pt \
    --out model/sfem_gcn_sumo.pt --epochs 12 --expected-weight 1.0
