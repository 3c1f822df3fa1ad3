"""Render a 3D fdas swimmer in fluid with ParaView: body, vortex cores, omega section.

Reads an fdas output directory: solid.pvd (the `visualization` postprocessor;
deal.II writes the .vtu through a MappingQEulerian, so the points already are
the current configuration and are drawn as they are, not warped again by the
`displacement` field), fluid.pvd (`fluid visualization` with `Fields`
including `vorticity magnitude` and `lambda ci`) and, if written,
fluid-slice.pvd (`Slice normal`; with `vorticity` in `Fields`). For each
requested time it takes the nearest fluid snapshot, the solid and slice
snapshots nearest to that (warning if the solid's time differs), and draws
- the 3D view (the paper's Figs. 10a, 12a): the body's surface in its current
  shape and the iso-surface lambda_ci = ISO (the swirling strength, vortex
  cores) coloured by |omega|;
- the section (Figs. 10b, 12b-i): the vorticity component normal to the slice
  (omega_z for `Slice normal = z`) on the slice plane, blue-white-red, with the
  body's cut by that plane in grey and, with --glyphs, the in-plane velocity
  as arrows (needs `velocity` in `Fields`). Without fluid-slice.pvd the
  section is cut from the full grid at --slice-position.
Panels: --layout both (3D view and section side by side, default), 3d or
slice; several --time values make one row each (or --columns panels a row).

Runs in ParaView's Python (Debian: paraview, python3-paraview) on a virtual
X server (xvfb, xauth); scripts/install-dependencies installs them. Debian's
pvpython crashes (SIGSEGV in XSync) with --force-offscreen-rendering, and
plain 'xvfb-run -a' fails now and then (Xvfb resets whenever its last client
disconnects and refuses connections meanwhile; doc/rendering.md), so run it
with scripts/xvfb-pvpython:

  scripts/xvfb-pvpython scripts/render_3d_swimmer.py --output-dir DIR \\
      --time 1 --png plate.png --scene plate

Options: --time T[,T2,...] or last (default), --scene auto|plate|bell|ephyra
(camera, section window; auto: a plate if the body is long in x),
--layout both|3d|slice, --iso VALUE (lambda_ci iso value; default
--iso-fraction 0.2 of the largest lambda_ci of the requested snapshots),
--omega-range W (|omega| colours 0..W; default the 99th percentile on the
iso-surface of the first panel), --section-range W (section colours -W..W;
default the largest 99.5th percentile of |omega_n| over the panels'
sections), --size WxH (one panel), --columns N, --glyphs STRIDE, --edges
(draw the solid's cells), --zoom F, --title TEXT. Prints one line per panel
(snapshot times, the solid's bounds, the iso value and the iso-surface's
triangle count, the colour ranges) for scripts and tests.
"""
import argparse
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
try:
    from paraview import simple as pv
except ImportError:
    raise SystemExit("render_3d_swimmer.py: no ParaView Python module; run it "
                     "as 'xvfb-run -a pvpython scripts/render_3d_swimmer.py ...' "
                     "(scripts/install-dependencies installs paraview, "
                     "python3-paraview, xvfb and xauth)")
import numpy as np  # noqa: E402
from vtkmodules.numpy_interface import dataset_adapter as dsa  # noqa: E402
from vtkmodules.vtkFiltersCore import vtkImageAppend  # noqa: E402
from vtkmodules.util.numpy_support import numpy_to_vtk  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkImageData  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter  # noqa: E402

from fdas_output import pick, read_pvd  # noqa: E402

AXES = "xyz"
# Per scene: direction from the focal point to the 3D camera, view-up, the
# swimming direction (the wake lies behind it), how far the window reaches
# behind, ahead of and beside the body (in body sizes), the 3D camera's
# zoom onto that window (1: its bounding sphere fills the view) and how far
# behind the body's centre it aims (in body sizes).
SCENES = {
    "plate": dict(camera=(0.55, 0.75, 1.0), up=(0, 1, 0), swim=(-1, 0, 0),
                  behind=1.0, ahead=0.15, side=0.35, zoom=1.9, aim=0.2),
    "bell": dict(camera=(1.0, 0.45, 1.25), up=(0, 1, 0), swim=(0, 1, 0),
                 behind=0.9, ahead=0.25, side=0.2, zoom=1.5, aim=0.2),
    "ephyra": dict(camera=(1.0, 0.9, 1.25), up=(0, 1, 0), swim=(0, 1, 0),
                   behind=0.9, ahead=0.3, side=0.2, zoom=2.2, aim=0.0),
}


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--output-dir", required=True, help="fdas output directory")
    p.add_argument("--png", required=True, help="the PNG to write")
    p.add_argument("--time", default="last", help="T[,T2,...] or last")
    p.add_argument("--scene", default="auto",
                   choices=["auto"] + sorted(SCENES))
    p.add_argument("--layout", default="both", choices=["both", "3d", "slice"])
    p.add_argument("--iso", type=float, help="lambda_ci iso value")
    p.add_argument("--iso-fraction", type=float, default=0.2,
                   help="default iso value: this fraction of the largest "
                        "lambda_ci (default 0.2)")
    p.add_argument("--omega-range", type=float,
                   help="|omega| colour range 0..W on the iso-surface")
    p.add_argument("--section-range", type=float,
                   help="section colour range -W..W")
    p.add_argument("--slice-position", type=float,
                   help="without fluid-slice.pvd: cut the grid here "
                        "(normal z; default the body's centre)")
    p.add_argument("--size", default="900x700", help="one panel, WxH pixels")
    p.add_argument("--columns", type=int, default=0,
                   help="panels per row (default: one row per time)")
    p.add_argument("--glyphs", type=int, default=0,
                   help="in-plane velocity arrows on every STRIDE-th cell of "
                        "the section (0: none)")
    p.add_argument("--edges", action="store_true", help="draw the solid's cells")
    p.add_argument("--zoom", type=float, default=1.0)
    p.add_argument("--title", default="", help="text before 't = ...'")
    a = p.parse_args()
    try:
        a.width, a.height = (int(v) for v in a.size.lower().split("x"))
    except ValueError:
        p.error("--size must be WxH, e.g. 900x700, not '%s'" % a.size)
    if min(a.width, a.height) < 16:
        p.error("--size: panels of at least 16x16 pixels")
    if a.iso is not None and a.iso <= 0:
        p.error("--iso must be positive (lambda_ci >= 0 everywhere)")
    return a


def cell_array(proxy, name):
    """The values of cell array NAME of PROXY's output (all pieces)."""
    proxy.UpdatePipeline()
    data = dsa.WrapDataObject(
        proxy.GetClientSideObject().GetOutputDataObject(0))
    arr = data.CellData[name]
    if isinstance(arr, dsa.VTKNoneArray):
        return None
    if isinstance(arr, dsa.VTKCompositeDataArray):
        return np.concatenate([np.asarray(a) for a in arr.Arrays])
    return np.asarray(arr)


def point_array(proxy, name):
    proxy.UpdatePipeline()
    data = dsa.WrapDataObject(
        proxy.GetClientSideObject().GetOutputDataObject(0))
    arr = data.PointData[name]
    if isinstance(arr, dsa.VTKNoneArray):
        return np.zeros(0)
    if isinstance(arr, dsa.VTKCompositeDataArray):
        return np.concatenate([np.asarray(a) for a in arr.Arrays])
    return np.asarray(arr)


def open_file(path, needed=()):
    reader = pv.OpenDataFile(path)
    if reader is None:
        raise SystemExit("render_3d_swimmer.py: ParaView cannot read %s" % path)
    reader.UpdatePipeline()
    have = set(reader.CellData.keys()) | set(reader.PointData.keys())
    for n in needed:
        if n not in have:
            raise SystemExit(
                "render_3d_swimmer.py: %s has no '%s' (it has %s); add it to "
                "'Postprocess/fluid visualization/Fields'"
                % (path, n, ", ".join(sorted(have)) or "no fields"))
    return reader


class Panel:
    """The files of one time and the pipelines built on them."""

    def __init__(self, args, t):
        d = args.output_dir
        # The fluid snapshot nearest T, and the solid's nearest to it (the
        # series are written at different times).
        self.fluid_t, fluid_file = pick(read_pvd(d, "fluid.pvd"), t)
        self.solid_t, solid_file = pick(read_pvd(d, "solid.pvd"),
                                        repr(self.fluid_t))
        if abs(self.solid_t - self.fluid_t) > 1e-6 * max(1.0, self.fluid_t):
            print("render_3d_swimmer.py: warning: no solid snapshot at the "
                  "fluid's t = %.6g; drawing the solid at t = %.6g (set "
                  "'Postprocess/visualization/Interval = 0' to write the solid "
                  "with every fluid snapshot)" % (self.fluid_t, self.solid_t),
                  flush=True)
        has_slice = os.path.exists(os.path.join(d, "fluid-slice.pvd"))
        # The full grid only where it is drawn or cut (sections of a large
        # grid at many times need only the slice files).
        self.fluid = None
        if args.layout != "slice" or not has_slice:
            self.fluid = open_file(fluid_file,
                                   ("lambda_ci", "vorticity_magnitude"))
        self.solid = open_file(solid_file)
        self.bounds = self.solid.GetDataInformation().GetBounds()
        self.n_solid_cells = self.solid.GetDataInformation().GetNumberOfCells()
        if has_slice:
            self.slice_t, slice_file = pick(read_pvd(d, "fluid-slice.pvd"),
                                            repr(self.fluid_t))
            self.slice = open_file(slice_file, ("vorticity",))
            b = self.slice.GetDataInformation().GetBounds()
            self.normal = min(range(3), key=lambda i: b[2 * i + 1] - b[2 * i])
            self.position = b[2 * self.normal]
        else:
            self.slice_t = self.fluid_t
            self.normal = 2
            self.position = (args.slice_position
                             if args.slice_position is not None
                             else 0.5 * (self.bounds[4] + self.bounds[5]))
            if "vorticity" not in self.fluid.CellData.keys():
                raise SystemExit(
                    "render_3d_swimmer.py: no fluid-slice.pvd and no "
                    "'vorticity' in %s: add 'vorticity' to 'Postprocess/fluid "
                    "visualization/Fields' (and a 'Slice normal')" % fluid_file)
            self.slice = pv.Slice(Input=self.fluid)
            self.slice.SliceType = "Plane"
            self.slice.SliceType.Origin = [0, 0, self.position]
            self.slice.SliceType.Normal = [0, 0, 1]
        self.lambda_max = (float(np.max(cell_array(self.fluid, "lambda_ci")))
                           if self.fluid is not None else float("nan"))
        comp = AXES[self.normal]
        self.omega_n = pv.Calculator(Input=self.slice, AttributeType="Cell Data",
                                     ResultArrayName="omega_" + comp,
                                     Function="vorticity_" + comp.upper())


def scene_of(args, panel):
    if args.scene != "auto":
        return args.scene
    b = panel.bounds
    return "plate" if b[1] - b[0] > 2 * (b[5] - b[4]) else "bell"


def window(panel, scene):
    """[lo, hi] per axis: the body's box grown ahead, behind and aside."""
    s = SCENES[scene]
    b = panel.bounds
    size = max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
    lo, hi = [], []
    for i in range(3):
        a, c = b[2 * i] - s["side"] * size, b[2 * i + 1] + s["side"] * size
        if s["swim"][i] > 0:
            a, c = b[2 * i] - s["behind"] * size, b[2 * i + 1] + s["ahead"] * size
        elif s["swim"][i] < 0:
            a, c = b[2 * i] - s["ahead"] * size, b[2 * i + 1] + s["behind"] * size
        lo.append(a)
        hi.append(c)
    return lo, hi


def new_view(args):
    view = pv.CreateView("RenderView")
    view.ViewSize = [args.width, args.height]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    return view


def font_size(args, divisor):
    return max(10, args.height // divisor)


def scalar_bar(args, view, lut, title):
    bar = pv.GetScalarBar(lut, view)
    bar.Title = title
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.TitleFontSize = bar.LabelFontSize = font_size(args, 45)
    bar.ScalarBarLength = 0.35
    bar.WindowLocation = "Upper Right Corner"
    bar.Visibility = 1


def caption(args, view, text):
    t = pv.Text(Text=text)
    d = pv.Show(t, view)
    d.Color = [0, 0, 0]
    d.FontSize = font_size(args, 35)
    d.WindowLocation = "Upper Left Corner"


def render_3d(args, panel, scene, iso, omega_range, path):
    view = new_view(args)
    solid = pv.Show(panel.solid, view)
    solid.ColorArrayName = ['POINTS', '']
    solid.Representation = "Surface With Edges" if args.edges else "Surface"
    solid.DiffuseColor = [0.85, 0.8, 0.7]
    solid.EdgeColor = [0.35, 0.35, 0.35]
    c2p = pv.CellDatatoPointData(Input=panel.fluid)
    c2p.ProcessAllArrays = 1
    cores = pv.Contour(Input=c2p, ContourBy=["POINTS", "lambda_ci"],
                       Isosurfaces=[iso], ComputeScalars=1)
    cores.UpdatePipeline()
    n_tri = cores.GetDataInformation().GetNumberOfCells()
    mag = point_array(cores, "vorticity_magnitude")
    if omega_range is None:
        omega_range = float(np.percentile(mag, 99)) if mag.size else 1.0
    d = pv.Show(cores, view)
    pv.ColorBy(d, ("POINTS", "vorticity_magnitude"))
    lut = pv.GetColorTransferFunction("vorticity_magnitude")
    lut.ApplyPreset("Jet", True)
    lut.RescaleTransferFunction(0.0, omega_range)
    lut.AutomaticRescaleRangeMode = "Never"
    scalar_bar(args, view, lut, "vorticity magnitude")
    caption(args, view, "%st = %.3g" % (args.title, panel.fluid_t))
    pv.Render(view)  # the first render resets the camera; then set it
    # The camera at the distance where the window's bounding sphere fills
    # the view angle (30 degrees), zoomed in by the scene's and --zoom.
    # Aimed at the body's centre or a little behind it (towards the wake).
    s = SCENES[scene]
    lo, hi = window(panel, scene)
    b = panel.bounds
    size = max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
    focal = [0.5 * (b[2 * i] + b[2 * i + 1]) - s["aim"] * size * s["swim"][i]
             for i in range(3)]
    radius = 0.5 * math.dist(lo, hi)
    distance = radius / math.sin(math.radians(15)) / (s["zoom"] * args.zoom)
    direction = np.array(s["camera"], dtype=float)
    direction /= np.linalg.norm(direction)
    view.CameraFocalPoint = focal
    view.CameraPosition = list(np.array(focal) + distance * direction)
    view.CameraViewUp = list(s["up"])
    view.CameraViewAngle = 30
    view.CameraParallelProjection = 0
    pv.Render(view)
    pv.SaveScreenshot(path, view, ImageResolution=[args.width, args.height])
    pv.Delete(view)
    return n_tri, omega_range


def section_range(panel, args, scene):
    """99.5th percentile of |omega_n| on the whole section."""
    vals = cell_array(panel.omega_n, "omega_" + AXES[panel.normal])
    return float(np.percentile(np.abs(vals), 99.5)) if vals.size else 1.0


def render_slice(args, panel, scene, srange, path):
    view = new_view(args)
    n = panel.normal
    comp = "omega_" + AXES[n]
    d = pv.Show(panel.omega_n, view)
    pv.ColorBy(d, ("CELLS", comp))
    lut = pv.GetColorTransferFunction(comp)
    lut.ApplyPreset("Cool to Warm", True)
    lut.RescaleTransferFunction(-srange, srange)
    lut.AutomaticRescaleRangeMode = "Never"
    scalar_bar(args, view, lut, comp)
    # The body's cut by the section plane, lifted a little towards the
    # camera so that it is drawn over the plane it lies in.
    b = panel.bounds
    size = max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
    normal = [1.0 if i == n else 0.0 for i in range(3)]
    if b[2 * n] <= panel.position <= b[2 * n + 1]:
        cut = pv.Slice(Input=panel.solid)
        cut.SliceType = "Plane"
        cut.SliceType.Origin = [panel.position if i == n else 0 for i in range(3)]
        cut.SliceType.Normal = normal
        lift = pv.Transform(Input=cut)
        lift.Transform = "Transform"
        lift.Transform.Translate = [1e-3 * size * v for v in normal]
        cd = pv.Show(lift, view)
        cd.ColorArrayName = ['POINTS', '']
        cd.DiffuseColor = [0.55, 0.55, 0.55]
        cd.AmbientColor = [0.55, 0.55, 0.55]
    if args.glyphs > 0:
        if "velocity" not in panel.slice.CellData.keys():
            raise SystemExit("render_3d_swimmer.py: --glyphs needs 'velocity' "
                             "in 'Postprocess/fluid visualization/Fields'")
        inplane = "+".join("velocity_%s*%sHat" % ("XYZ"[i], "ijk"[i])
                           for i in range(3) if i != n)
        v = pv.Calculator(Input=panel.slice, AttributeType="Cell Data",
                          ResultArrayName="u_inplane", Function=inplane)
        # Every STRIDE-th cell along each axis of the written slice (a
        # rectilinear grid); every STRIDE-th cell of a cut of the full grid.
        structured = (panel.slice.GetDataInformation().GetDataClassName()
                      == "vtkRectilinearGrid")
        if structured:
            v = pv.ExtractSubset(Input=v, VOI=list(
                                     panel.slice.GetDataInformation().GetExtent()),
                                 SampleRateI=args.glyphs,
                                 SampleRateJ=args.glyphs,
                                 SampleRateK=args.glyphs)
        centres = pv.CellCenters(Input=v)
        g = pv.Glyph(Input=centres, GlyphType="Arrow")
        g.OrientationArray = ["POINTS", "u_inplane"]
        g.ScaleArray = ["POINTS", "u_inplane"]
        g.GlyphMode = "All Points" if structured else "Every Nth Point"
        g.Stride = args.glyphs
        umax = max(1e-12, max(abs(x) for x in
                              centres.PointData["u_inplane"].GetRange(-1)))
        g.ScaleFactor = 0.15 * size / umax
        gd = pv.Show(g, view)
        gd.ColorArrayName = ['POINTS', '']
        gd.DiffuseColor = [0, 0, 0]
    caption(args, view, "%st = %.3g, %s = %.3g" % (args.title, panel.slice_t,
                                               AXES[n], panel.position))
    pv.Render(view)  # the first render resets the camera; then set it
    lo, hi = window(panel, scene)
    inplane_axes = [i for i in range(3) if i != n]
    # Look along -normal with the scene's up if it lies in the plane.
    up = list(SCENES[scene]["up"])
    if up[n] != 0:
        up = [0, 0, 0]
        up[inplane_axes[1]] = 1
    focal = [0.5 * (lo[i] + hi[i]) if i != n else panel.position
             for i in range(3)]
    view.CameraFocalPoint = focal
    view.CameraPosition = [focal[i] + (10 * size if i == n else 0)
                           for i in range(3)]
    view.CameraViewUp = up
    view.CameraParallelProjection = 1
    right = [i for i in inplane_axes if up[i] == 0][0]
    w = hi[right] - lo[right]
    upaxis = [i for i in inplane_axes if i != right][0]
    h = hi[upaxis] - lo[upaxis]
    view.CameraParallelScale = 0.5 * max(h, w * args.height / args.width) \
        / args.zoom
    pv.Render(view)
    pv.SaveScreenshot(path, view, ImageResolution=[args.width, args.height])
    pv.Delete(view)


def blank_panel(args, tmp, k):
    image = vtkImageData()
    image.SetDimensions(args.width, args.height, 1)
    white = np.full((args.width * args.height, 3), 255, dtype=np.uint8)
    image.GetPointData().SetScalars(numpy_to_vtk(white))
    f = os.path.join(tmp, "p%03d-blank.png" % k)
    w = vtkPNGWriter()
    w.SetFileName(f)
    w.SetInputData(image)
    w.Write()
    return f


def tile(files, columns, out):
    """Panels (row-major) into one PNG; VTK images start at the bottom."""
    rows = [files[i:i + columns] for i in range(0, len(files), columns)]
    vertical = vtkImageAppend()
    vertical.SetAppendAxis(1)
    keep = []
    for row in reversed(rows):
        horizontal = vtkImageAppend()
        horizontal.SetAppendAxis(0)
        for f in row:
            r = vtkPNGReader()
            r.SetFileName(f)
            r.Update()
            keep.append(r)
            horizontal.AddInputConnection(r.GetOutputPort())
        keep.append(horizontal)
        vertical.AddInputConnection(horizontal.GetOutputPort())
    w = vtkPNGWriter()
    w.SetFileName(out)
    w.SetInputConnection(vertical.GetOutputPort())
    w.Write()


def main():
    args = parse_args()
    times = [t.strip() for t in args.time.split(",") if t.strip()]
    for t in times:
        if t != "last":
            try:
                float(t)
            except ValueError:
                raise SystemExit("render_3d_swimmer.py: --time: '%s' is "
                                 "neither a number nor 'last'" % t)
    panels = [Panel(args, t) for t in times]
    scene = scene_of(args, panels[0])
    iso = args.iso
    if iso is None and args.layout != "slice":
        iso = args.iso_fraction * max(p.lambda_max for p in panels)
        if iso <= 0:
            raise SystemExit("render_3d_swimmer.py: lambda_ci is 0 everywhere "
                             "in the requested snapshots (a fluid at rest?): "
                             "no vortex cores to draw; pass --iso or a later "
                             "--time")
    srange = args.section_range
    if srange is None and args.layout != "3d":
        srange = max(section_range(p, args, scene) for p in panels) or 1.0
    tmp = tempfile.mkdtemp(prefix="render3d-")
    files = []
    omega_range = args.omega_range
    for k, p in enumerate(panels):
        n_tri = None
        if args.layout in ("both", "3d"):
            f = os.path.join(tmp, "p%03d-3d.png" % k)
            n_tri, omega_range = render_3d(args, p, scene, iso, omega_range, f)
            files.append(f)
        if args.layout in ("both", "slice"):
            f = os.path.join(tmp, "p%03d-slice.png" % k)
            render_slice(args, p, scene, srange, f)
            files.append(f)
        b = p.bounds
        print("panel %d: solid t = %.6g (%d cells, bounds %s), fluid t = %.6g, "
              "slice t = %.6g (normal %s at %.6g), lambda_ci max %.6g, iso %s, "
              "iso-surface %s triangles, |omega| colours 0..%s, "
              "section colours -%s..%s"
              % (k, p.solid_t, p.n_solid_cells,
                 ",".join("%.6g" % v for v in b), p.fluid_t, p.slice_t,
                 AXES[p.normal], p.position, p.lambda_max,
                 "-" if iso is None else "%.6g" % iso,
                 "-" if n_tri is None else n_tri,
                 "-" if n_tri is None else "%.6g" % omega_range,
                 "-" if srange is None else "%.6g" % srange,
                 "-" if srange is None else "%.6g" % srange), flush=True)
    per_time = 2 if args.layout == "both" else 1
    columns = args.columns if args.columns > 0 else per_time
    if columns % per_time:
        raise SystemExit("render_3d_swimmer.py: --columns must be a multiple "
                         "of 2 with --layout both")
    while len(files) % columns:  # pad the last row with white panels
        files.append(blank_panel(args, tmp, len(files)))
    tile(files, columns, args.png)
    for f in files:
        os.remove(f)
    os.rmdir(tmp)
    print("wrote %s" % args.png)


if __name__ == "__main__":
    main()
