#!/usr/bin/env bash
# The road head of model/sfem_gcn_sumo.pt (docs/road.md), from the repository root. The graph
# network is the previous checkpoint's, unchanged; only the head is fitted. About 15 min of SUMO
# (two processes) and 3 min of fitting (13-14 s an epoch, one thread) on a 2-core machine.
set -euo pipefail
S=artifacts/synth
R=artifacts/road
sfem-sumo synth $S --networks 30 --seed 0 --split 20,5,5
cfg() { python3 -c "import json,sys;d=json.load(open('$S/splits.json'));print(' '.join('$S/'+d['sumocfg'][n] for n in d[sys.argv[1]][int(sys.argv[2]):int(sys.argv[3])]))" "$@"; }
B="sumo_scenarios/crossroads/crossroads.sumocfg sumo_scenarios/roundabout/roundabout.sumocfg sumo_scenarios/bus_corridor/bus_corridor.sumocfg sumo_scenarios/campus/campus.sumocfg"
# the 20 training networks in four files, the bundled scenarios (seeds 0-1); val: the 5 val networks and the bundled seed 6
sfem-sumo road-data $(cfg train 0 5) --seeds 0 --duration 600 --out $R/train_synth_a.npz
sfem-sumo road-data $(cfg train 5 10) --seeds 0 --duration 600 --out $R/train_synth_b.npz
sfem-sumo road-data $(cfg train 10 15) --seeds 0 --duration 600 --out $R/train_synth_c.npz
sfem-sumo road-data $(cfg train 15 20) --seeds 0 --duration 600 --out $R/train_synth_d.npz
sfem-sumo road-data $B --seeds 0:2 --duration 600 --out $R/train_bundled.npz
sfem-sumo road-data $(cfg val 0 5) --seeds 0 --duration 600 --out $R/val_synth.npz
sfem-sumo road-data $B --seeds 6 --duration 600 --out $R/val_bundled.npz
# the checkpoint before the head
git show 8f8c777:model/sfem_gcn_sumo.pt > artifacts/sfem_gcn_sumo_noroad.pt
# seeds 0, 1, 2 were fitted; seed 1 had the lowest val ADE and is the shipped one (docs/road.md, "Ablations")
sfem-sumo train-road --train $R/train_synth_a.npz $R/train_synth_b.npz $R/train_synth_c.npz $R/train_synth_d.npz $R/train_bundled.npz \
    --val $R/val_synth.npz $R/val_bundled.npz --checkpoint artifacts/sfem_gcn_sumo_noroad.pt \
    --out model/sfem_gcn_sumo.pt --epochs 12 --expected-weight 1.0 --no-stay-mode --seed 1
