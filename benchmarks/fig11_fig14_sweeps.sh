#!/bin/sh
# The seed paper's 3D sweeps, coarse (doc/swimming_sweeps_3d.md compares):
# - Fig. 11: the undulating plate (prm/paper/fig10_plate_undulation.prm:
#   alpha 0.2, T 1, G 1000, Re 1000) against the active length delta =
#   0.3 ... 0.7; grid 96 x 96 x 24 (h = 0.0292; the paper's 256 x 256 x 64,
#   h = 0.0109), solid 42 x 3 x 10 (the paper's 84 x 3 x 21), 2 periods per
#   point (the paper: periodic after 5-6).
# - Fig. 14a: the jellyfish bell (prm/paper/fig12_jellyfish_bell.prm: T 2,
#   G 100, delta 0.21) on the (alpha, Re) grid alpha 0.3, 0.5, 0.8 x
#   Re 10, 100, 1000; grid h = 1/20 (50 x 60 x 50; the scene's is 1/40, the
#   paper gives none), bell mesh 3 refinements x 2 layers (the scene's 4 x 3),
#   1 period per point (the paper: "steady state at late times").
# Both run one point at a time, one thread: 2300 time steps for the plate's
# 5 points, 4000 for the bell's 9 (measured 2026-12-22). FDAS_BINARY selects
# the fdas binary (default build/fdas); WORKDIR the run directory (default
# build/sweeps). Resumable: rerun to finish or
# re-collect (finished points are kept); benchmarks/swimming_sweeps_3d_doc.py
# then writes the phase diagram and doc/swimming_sweeps_3d.md.
set -e
cd "$(dirname "$0")/.."
WORKDIR=${WORKDIR:-build/sweeps}
STRETCH="Solid/Actuation/Stretch fields/alternating surfaces"

/usr/bin/python3 benchmarks/swimming_sweep.py prm/paper/fig10_plate_undulation.prm \
  --name plate_delta --jobs 1 --workdir "$WORKDIR" \
  --override "Fluid/Grid/Cells along x=96" \
  --override "Solid/Geometry/box/Cells along length=42" \
  --override "Solid/Geometry/box/Cells across thickness=3" \
  --override "Solid/Geometry/box/Cells across width=10" \
  --override "End time=2" \
  --override "Postprocess/List of postprocessors=swimming" \
  --parameter "$STRETCH/Active length" --values 0.7,0.6,0.5,0.4,0.3 \
  --label "active length delta" \
  --title "Fig. 11: 3D plate, active-length sweep (alpha 0.2, T 1, G 1000, Re 1000; 96x96x24, 2 periods)" \
  --csv doc/swimming_sweep_3d_plate_delta.csv --plot doc/swimming_sweep_3d_plate_delta.png

for RE in 1000 10 100; do
  /usr/bin/python3 benchmarks/swimming_sweep.py prm/paper/fig12_jellyfish_bell.prm \
    --name bell_Re$RE --jobs 1 --workdir "$WORKDIR" \
    --override "Fluid/Reynolds number=$RE" \
    --override "Fluid/Grid/Cells along x=50" \
    --override "Solid/Geometry/bell/Global refinements=3" \
    --override "Solid/Geometry/bell/Cells across thickness=2" \
    --override "End time=2" \
    --override "Postprocess/List of postprocessors=swimming" \
    --parameter "$STRETCH/Amplitude" --values 0.8,0.3,0.5 \
    --label "contraction amplitude alpha" \
    --title "Fig. 14a: bell at Re $RE (T 2, G 100; h = 1/20, 1 period)" \
    --csv doc/swimming_sweep_3d_bell_Re$RE.csv
done
