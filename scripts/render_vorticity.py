#!/usr/bin/python3
"""Render a vorticity snapshot of an fdas run with the body outline to PNG.

Reads OUTPUT_DIR/fluid.pvd (the `fluid visualization` postprocessor with
`Fields` including vorticity; the grid is written where it is, so a frame that
follows the swimmer is drawn in the lab frame) and every solid series
(solid.pvd or solid_NAME.pvd from `visualization`, the body in its current
shape), picks the snapshot nearest to each requested time, and draws the
vorticity (2D: omega_z; 3D: omega_z on the grid's cell layer nearest to
--slice, or the plane of a z slice: --series fluid-slice.pvd, the default
when the run wrote only the slice) as a blue-white-red map with the bodies filled grey and outlined.
Several times become panels one above the other (the paper's Fig. 4c-d).

Needs only python3-matplotlib and numpy (the files are read by fdas_output.py,
no VTK and no X server), e.g.

  /usr/bin/python3 scripts/render_vorticity.py fig4-beam-sinusoidal-output \
      --times 19,20 --window -2,6,0,2 --output doc/figures/fig4_vorticity.png

Options: --times t1,t2,... or last (default), --range W (colour limits -W..W;
default the 99th percentile of |omega| in the window), --window
xmin,xmax,ymin,ymax (default: the body's box plus 1 ahead and 4 behind,
clipped to the grid; 'all' for the whole grid), --slice z (3D), --series
NAME (the fluid series, default fluid.pvd).
"""
import argparse
import glob
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection, PolyCollection  # noqa: E402

from fdas_output import (pick, read_pvd, read_rectilinear,  # noqa: E402
                         read_unstructured)


def read_fluid(path, z_slice):
    """(x edges, y edges, omega_z[ny, nx]) of one .pvtr (or .vtr) snapshot."""
    x, y, z, w = read_rectilinear(path, "vorticity")
    if w.ndim == 4 and (len(x) == 1 or len(y) == 1):
        raise SystemExit("%s is a slice normal to x or y; render_vorticity "
                         "draws x-y planes (the full grid or a z slice)" % path)
    if w.ndim == 4 and len(z) == 1:  # a z slice: its one plane of cells
        return x, y, w[0, :, :, 2]
    if w.ndim == 4:  # 3D: the z component on the layer nearest to z_slice
        zc = 0.5 * (z[1:] + z[:-1])
        k = int(np.argmin(abs(zc - (zc.mean() if z_slice is None
                                    else z_slice))))
        return x, y, w[k, :, :, 2]
    return x, y, w[0]


HEX_FACES = [(0, 1, 2, 3), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5),
             (2, 3, 7, 6), (3, 0, 4, 7)]


def read_body(path):
    """(polygons, outline segments) of one solid snapshot in the x-y plane:
    2D the cells and the boundary edges (edges of one cell only); 3D the
    projected faces of the cells (a silhouette) and no outline."""
    points, cells = read_unstructured(path)
    xy = points[:, :2]
    polys, count = [], {}
    for c in cells:
        if len(c) == 8:
            polys += [xy[list(c[list(f)])] for f in HEX_FACES]
            continue
        polys.append(xy[c])
        for a, b in zip(c, np.roll(c, -1)):
            key = (min(a, b), max(a, b))
            count[key] = count.get(key, 0) + 1
    segs = [xy[list(k)] for k, n in count.items() if n == 1]
    return polys, segs


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.
                                     RawDescriptionHelpFormatter)
    parser.add_argument("directory")
    parser.add_argument("--output", required=True, help="PNG file to write")
    parser.add_argument("--times", default="last")
    parser.add_argument("--range", type=float, default=None)
    parser.add_argument("--window", default=None)
    parser.add_argument("--slice", type=float, default=None)
    parser.add_argument("--series", default=None,
                        help="fluid series to draw (default fluid.pvd, or "
                        "fluid-slice.pvd if the run wrote only that)")
    parser.add_argument("--title", default=None)
    parser.add_argument("--width", type=float, default=9.0,
                        help="figure width in inches")
    args = parser.parse_args()

    series = args.series
    if series is None:
        series = ("fluid-slice.pvd" if not os.path.exists(
            os.path.join(args.directory, "fluid.pvd")) and os.path.exists(
                os.path.join(args.directory, "fluid-slice.pvd")) else "fluid.pvd")
    fluid = read_pvd(args.directory, series)
    solids = sorted(os.path.basename(p) for p in
                    glob.glob(os.path.join(args.directory, "solid*.pvd")))
    solid_records = [read_pvd(args.directory, s) for s in solids]
    specs = args.times.split(",")

    panels = []
    for spec in specs:
        t, path = pick(fluid, spec)
        x, y, w = read_fluid(path, args.slice)
        bodies = [read_body(pick(r, str(t))[1]) for r in solid_records]
        panels.append((t, x, y, w, bodies))

    if args.window == "all":
        window = None
    elif args.window:
        window = [float(v) for v in args.window.split(",")]
    else:  # around the bodies of the last panel
        window = None
        pts = [p for b in panels[-1][4] for poly in b[0] for p in poly]
        if pts:
            pts = np.array(pts)
            x, y = panels[-1][1], panels[-1][2]
            window = [max(x[0], pts[:, 0].min() - 1),
                      min(x[-1], pts[:, 0].max() + 4), y[0], y[-1]]

    def inside(x, y):
        xc, yc = 0.5 * (x[1:] + x[:-1]), 0.5 * (y[1:] + y[:-1])
        if window is None:
            return np.ones((len(yc), len(xc)), bool)
        return ((xc[None, :] >= window[0]) & (xc[None, :] <= window[1]) &
                (yc[:, None] >= window[2]) & (yc[:, None] <= window[3]))

    wmax = args.range
    if wmax is None:
        vals = np.concatenate([abs(p[3][inside(p[1], p[2])]) for p in panels])
        wmax = float(np.percentile(vals, 99)) if vals.size else 1.0
        wmax = wmax if wmax > 0 else 1.0

    xr = (window[1] - window[0]) if window else panels[0][1][-1] - panels[0][1][0]
    yr = (window[3] - window[2]) if window else panels[0][2][-1] - panels[0][2][0]
    fig, axes = plt.subplots(len(panels), 1, squeeze=False,
                             figsize=(args.width, len(panels) *
                                      (args.width * yr / xr + 0.6) + 0.3))
    for ax, (t, x, y, w, bodies) in zip(axes[:, 0], panels):
        mesh = ax.pcolormesh(x, y, w, cmap="RdBu_r", vmin=-wmax, vmax=wmax,
                             shading="flat", rasterized=True)
        for polys, segs in bodies:
            ax.add_collection(PolyCollection(polys, facecolors="0.55",
                                             edgecolors="none"))
            ax.add_collection(LineCollection(segs, colors="k",
                                             linewidths=0.8))
        if window:
            ax.set_xlim(window[0], window[1])
            ax.set_ylim(window[2], window[3])
        ax.set_aspect("equal")
        ax.set_title((args.title + ", " if args.title else "") +
                     "t = %.4g" % t, fontsize=10)
        fig.colorbar(mesh, ax=ax, label="vorticity", fraction=0.025,
                     pad=0.01)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(args.output)), exist_ok=True)
    fig.savefig(args.output, dpi=150)
    print("render_vorticity: wrote %s (%s)" % (
        args.output, ", ".join("t = %.4g" % p[0] for p in panels)))


if __name__ == "__main__":
    main()
