#!/bin/sh
# The seed paper's Figs. 4 and 5 at the sweep resolution h = 1/128 (2048 x 256
# grid, beam 128 x 4; the scenes' own is the paper's 1/256): constant against
# sinusoidal actuation (Fig. 4: Re 500, T 2) and Re 100 against Re 500 (Fig. 5:
# sinusoidal, T 1), 10 periods each, with benchmarks/swimming_sweep.py (so
# resumable). The sinusoidal Re 500 runs at T = 2 and T = 1 are points of the
# period sweep (benchmarks/fig6_sweeps.sh) and are not run again here.
# doc/swimming_sweeps.md compares them with the paper. About 15 CPU minutes.
set -e
cd "$(dirname "$0")/.."
SWEEP=benchmarks/swimming_sweep.py
set -- --override "Fluid/Grid/Cells along x=2048" \
  --override "Solid/Geometry/box/Cells along length=128" \
  --override "Solid/Geometry/box/Cells across thickness=4" \
  --override "Postprocess/List of postprocessors=swimming"
/usr/bin/python3 $SWEEP prm/paper/fig4_beam_sinusoidal.prm --name fig4 "$@" \
  --parameter "Solid/Actuation/Stretch fields/alternating surfaces/Profile" \
  --values constant --label "actuation profile" \
  --title "Fig. 4: constant actuation (Re 500, T 2)" --csv doc/swimming_fig4.csv
/usr/bin/python3 $SWEEP prm/paper/fig5_beam_re500.prm --name fig5 "$@" \
  --parameter "Fluid/Reynolds number" --values 100 --label "Reynolds number" \
  --title "Fig. 5: Re 100 (sinusoidal, T 1)" --csv doc/swimming_fig5.csv
