#!/usr/bin/python3
"""Calibrates the rigid-body 'Retraction' on plane Couette flow over an immersed wall.

The flow of tests/fluid_scene_couette_wall.prm: periodic in x (L_x = 0.25), no-slip face
y = 0, lid y = 1 moving with u = 1, Re = 1; the wall is the rigid box [0, L_x] x
[y_lo, y_top]. At steady state the profile is linear between the effective no-slip
plane y_w and the lid, so the wall force F = L_x / (Re (1 - y_w)) gives y_w. The script
runs 8 wall positions y_top = 0.3 + k h / 8 and prints the offset (y_w - y_top) / h of
each and their mean: with 'Retraction' 0 the mean is the value to calibrate with; with
the calibrated retraction it should be close to 0 (doc/validation_fluid.md).

Usage: scripts/calibrate_retraction.py [--kernel K] [--quadrature Q] [--cells N]
       [--retraction R] [--dt DT] [--fdas build/fdas]
(defaults: smoothed 2-point, surface, 32 cells along x = h 1/128, retraction 0).
"""
import argparse
import os
import re
import subprocess
import tempfile

TEMPLATE = """set Dimension    = 2
set End time     = {end}
set Time step    = {dt}
set Enable solid = false
set Enable fluid = true
subsection Output
  set Directory           = {out}
  set Verbosity           = quiet
  set Statistics interval = 100000
end
subsection Fluid
  set Reynolds number = 1
  set FFTW planning   = estimate
  subsection Grid
    set Box size      = 0.25, 1
    set Cells along x = {cells}
  end
  subsection Boundary y-
    set Type = velocity
  end
  subsection Boundary y+
    set Type     = velocity
    set Velocity = 1; 0
  end
end
subsection Coupling
  set Delta kernel = {kernel}
end
subsection Rigid bodies
  set Number of bodies = 1
  subsection Body 1
    set Name             = wall
    set Shape            = box
    set Lower corner     = 0, {ylo}
    set Upper corner     = 0.25, {ytop}
    set Quadrature       = {quadrature}
    set Retraction       = {retraction}
    set Reference length = 2
  end
end
subsection Postprocess
  set List of postprocessors = fluid statistics, reference comparison
  subsection reference comparison
    set Quantities = c_D(wall) final none
  end
end
"""


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--kernel", default="smoothed 2-point")
    p.add_argument("--quadrature", default="surface")
    p.add_argument("--cells", type=int, default=32, help="cells along x (L_x = 0.25)")
    p.add_argument("--retraction", default="0")
    p.add_argument("--dt", type=float, default=None,
                   help="time step (default 0.32 h, CFL about 0.3)")
    p.add_argument("--y-lo", type=float, default=0.15, help="lower face of the wall")
    p.add_argument("--fdas", default=os.path.join(os.path.dirname(__file__), "..",
                                                  "build", "fdas"))
    a = p.parse_args()
    h = 0.25 / a.cells
    dt = a.dt if a.dt else 0.32 * h
    offsets = []
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(8):
            ytop = 0.3 + k * h / 8
            prm = os.path.join(tmp, "couette.prm")
            with open(prm, "w") as f:
                f.write(TEMPLATE.format(end=2, dt=dt, out=os.path.join(tmp, "out"),
                                        cells=a.cells, kernel=a.kernel, ylo=a.y_lo,
                                        ytop=ytop, quadrature=a.quadrature,
                                        retraction=a.retraction))
            run = subprocess.run([a.fdas, prm], capture_output=True, text=True,
                                 check=True)
            force = float(re.search(r"c_D\(wall\) final = (\S+)", run.stdout).group(1))
            y_w = 1 - 0.25 / force
            offsets.append((y_w - ytop) / h)
            print("wall at y = %.6f (%.3f h past a grid line): F = %.6f, offset %.4f h"
                  % (ytop, (ytop / h) % 1, force, offsets[-1]))
    print("%s, %s markers, retraction %s, h = 1/%g: mean offset %.4f h"
          % (a.kernel, a.quadrature, a.retraction, 1 / h, sum(offsets) / len(offsets)))


if __name__ == "__main__":
    main()
