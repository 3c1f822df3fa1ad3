#!/bin/sh
# The seed paper's Fig. 6a-f: <U>, mean power P and efficiency eta of the 2D
# beam swimmer (prm/paper/fig4_beam_sinusoidal.prm: Re 500, alpha 0.15; base
# T = 2, G = 1000, delta = 0.4) against the actuation period T, the shear
# modulus G and the active length delta, 10 periods per point, at the sweep
# resolution h = 1/128 (2048 x 256 grid, beam 128 x 4; the paper's is 1/256,
# doc/swimming_sweeps.md compares). Resumable: rerun to finish or re-collect.
# About 2 CPU hours on a 2-core machine (one hour wall). The values are few
# because of that budget; add more to --values and rerun (finished points are
# kept).
set -e
cd "$(dirname "$0")/.."
SWEEP="/usr/bin/python3 benchmarks/swimming_sweep.py prm/paper/fig4_beam_sinusoidal.prm"
STRETCH="Solid/Actuation/Stretch fields/alternating surfaces"
set -- --override "Fluid/Grid/Cells along x=2048" \
  --override "Solid/Geometry/box/Cells along length=128" \
  --override "Solid/Geometry/box/Cells across thickness=4" \
  --override "Postprocess/List of postprocessors=swimming"
$SWEEP --name T "$@" --parameter "$STRETCH/Period" \
  --values 3,2.5,2,1.6,1.3,1,0.75,0.5 \
  --set "Postprocess/swimming/Period=v" --set "End time=10*v" \
  --label "actuation period T" --title "Fig. 6a, d: period sweep (G 1000, delta 0.4)" \
  --csv doc/swimming_sweep_T.csv --plot doc/swimming_sweep_T.png
# G and delta: 10 periods of T = 2 (as the scene); their base point (G 1000,
# delta 0.4) is the T = 2 point of the period sweep, not run again.
$SWEEP --name G "$@" --parameter "Solid/Material model/neo-Hookean/Shear modulus" \
  --values 700,400,200,100 \
  --label "shear modulus G" --title "Fig. 6b, e: stiffness sweep (T 2, delta 0.4)" \
  --csv doc/swimming_sweep_G.csv --plot doc/swimming_sweep_G.png
$SWEEP --name delta "$@" --parameter "$STRETCH/Active length" \
  --values 0.7,0.6,0.5,0.3 \
  --label "active length delta" --title "Fig. 6c, f: active-length sweep (T 2, G 1000)" \
  --csv doc/swimming_sweep_delta.csv --plot doc/swimming_sweep_delta.png
