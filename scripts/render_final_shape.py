#!/usr/bin/python3
"""Render the deformed solid of an fdas run (ParaView output) into a PNG.

Reads OUTPUT_DIR/solid.pvd (written by the `visualization` postprocessor; the
.vtu files hold the solid in its current configuration), picks one or more
snapshots, and renders each with VTK off screen, coloured by a cell field
(strain_energy_density by default) or by the displacement magnitude, with the
reference configuration as a light wireframe outline. Several snapshots become
panels side by side (e.g. a transient and the final shape).

Needs VTK's Python module (Debian python3-paraview installs it, as does
python3-vtk9) and python3-matplotlib, and an X server for VTK's OpenGL: run it
under xvfb-run (packages xvfb, xauth; scripts/install-dependencies installs all
of these), with pvpython or /usr/bin/python3, e.g.

  xvfb-run -a pvpython scripts/render_final_shape.py \
      fig7-horizontal-output --output doc/figures/fig7_square_plate_horizontal.png

Options: --times 0.5,last (snapshot times; `last` = final state, default),
--field strain_energy_density|displacement, --view iso|front|side|top|bottom,
--title TEXT, --no-reference, --size WxH (per panel).
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
try:
    import vtk  # noqa: E402
except ImportError:
    raise SystemExit("render_final_shape.py: no VTK Python module; run it as "
                     "'xvfb-run -a pvpython scripts/render_final_shape.py ...' "
                     "(scripts/install-dependencies installs paraview, "
                     "python3-paraview, xvfb and xauth)")
from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402

from fdas_output import pick, read_pvd  # noqa: E402

VIEWS = {
    # direction from the focal point to the camera, view-up vector
    "iso": ((1.0, 0.9, 1.3), (0, 1, 0)),
    "iso2": ((-1.0, 0.9, 1.3), (0, 1, 0)),
    "front": ((0, 0, 1), (0, 1, 0)),
    "side": ((1, 0, 0), (0, 1, 0)),
    "top": ((0, 1, 0), (0, 0, -1)),
    "bottom": ((0, -1, 0), (0, 0, 1)),
    "low": ((1.0, -0.45, 1.3), (0, 1, 0)),
    "diagonal": ((1.0, 0.05, -1.0), (0, 1, 0)),  # along the x = -z diagonal
}


def read_grid(pvtu):
    reader = vtk.vtkXMLPUnstructuredGridReader()
    reader.SetFileName(pvtu)
    reader.Update()
    return reader.GetOutput()


def surface_of(grid):
    geo = vtk.vtkGeometryFilter()
    geo.SetInputData(grid)
    geo.Update()
    return geo.GetOutput()


def add_magnitude(poly, name):
    arr = poly.GetPointData().GetArray(name)
    mag = np.linalg.norm(vtk_to_numpy(arr).reshape(-1, 3), axis=1)
    out = vtk.vtkDoubleArray()
    out.SetName(name + "_magnitude")
    for v in mag:
        out.InsertNextValue(v)
    poly.GetPointData().AddArray(out)
    return out.GetName()


def reference_of(grid):
    """The reference configuration: the current one warped by -displacement."""
    g = vtk.vtkUnstructuredGrid()
    g.DeepCopy(grid)
    g.GetPointData().SetActiveVectors("displacement")
    warp = vtk.vtkWarpVector()
    warp.SetInputData(g)
    warp.SetScaleFactor(-1.0)
    warp.Update()
    return surface_of(warp.GetOutput())


def render_panel(pvtu, time, field, view, size, show_reference, value_range,
                 title):
    grid = read_grid(pvtu)
    surf = surface_of(grid)
    if field == "displacement":
        name = add_magnitude(surf, "displacement")
        label = "|u|"
    else:
        name = field
        label = {"strain_energy_density": "w"}.get(field, field)
    arr = surf.GetPointData().GetArray(name)
    if arr is None:
        raise SystemExit("render_final_shape: no field %s in %s" % (name, pvtu))
    lo, hi = arr.GetRange()
    if value_range is not None:
        lo, hi = value_range
    if hi <= lo:
        hi = lo + 1e-12

    lut = vtk.vtkLookupTable()
    lut.SetHueRange(0.667, 0.0)  # blue -> red
    lut.SetNumberOfTableValues(256)
    lut.Build()

    renderer = vtk.vtkRenderer()
    renderer.SetBackground(1, 1, 1)

    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputData(surf)
    mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectColorArray(name)
    mapper.SetLookupTable(lut)
    mapper.SetScalarRange(lo, hi)
    mapper.ScalarVisibilityOn()
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetInterpolationToFlat()
    actor.GetProperty().SetAmbient(0.35)
    actor.GetProperty().SetDiffuse(0.75)
    actor.GetProperty().SetSpecular(0.1)
    renderer.AddActor(actor)

    if show_reference == "surface" and view not in ("front", "side", "diagonal"):
        show_reference = True  # translucent surfaces only in profile views
    if show_reference == "surface":
        ref = reference_of(grid)
        rm = vtk.vtkPolyDataMapper()
        rm.SetInputData(ref)
        rm.ScalarVisibilityOff()
        ra = vtk.vtkActor()
        ra.SetMapper(rm)
        ra.GetProperty().SetColor(0.6, 0.6, 0.6)
        ra.GetProperty().SetOpacity(0.3)
        renderer.AddActor(ra)
    elif show_reference:
        ref = reference_of(grid)
        edges = vtk.vtkFeatureEdges()
        edges.SetInputData(ref)
        edges.BoundaryEdgesOn()
        edges.FeatureEdgesOn()
        edges.SetFeatureAngle(60)
        edges.ManifoldEdgesOff()
        edges.NonManifoldEdgesOff()
        edges.ColoringOff()
        edges.Update()
        # Merge the duplicated (per-cell) vertices so that only the outline
        # of the body remains, not every cell's edges.
        clean = vtk.vtkCleanPolyData()
        clean.SetInputData(ref)
        clean.SetTolerance(1e-6)
        clean.Update()
        edges.SetInputData(clean.GetOutput())
        edges.Update()
        rm = vtk.vtkPolyDataMapper()
        rm.SetInputData(edges.GetOutput())
        rm.ScalarVisibilityOff()
        ra = vtk.vtkActor()
        ra.SetMapper(rm)
        ra.GetProperty().SetColor(0.45, 0.45, 0.45)
        ra.GetProperty().SetLineWidth(1.0)
        renderer.AddActor(ra)

    bar = vtk.vtkScalarBarActor()
    bar.SetLookupTable(mapper.GetLookupTable())
    bar.SetTitle(label)
    bar.SetNumberOfLabels(4)
    bar.SetWidth(0.09)
    bar.SetHeight(0.5)
    bar.SetPosition(0.86, 0.25)
    for tp in (bar.GetTitleTextProperty(), bar.GetLabelTextProperty()):
        tp.SetColor(0, 0, 0)
        tp.SetFontSize(16)
        tp.BoldOff()
        tp.ItalicOff()
        tp.ShadowOff()
    bar.SetLabelFormat("%-#6.3g")
    bar.UnconstrainedFontSizeOn()
    bar.SetTitleRatio(0.5)
    renderer.AddActor2D(bar)

    direction, up = VIEWS[view]
    cam = renderer.GetActiveCamera()
    cam.SetFocalPoint(0, 0, 0)
    cam.SetPosition(*direction)
    cam.SetViewUp(*up)
    cam.OrthogonalizeViewUp()
    renderer.ResetCamera()
    cam.Zoom(1.15)


    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(8)
    window.AddRenderer(renderer)
    window.SetSize(*size)
    window.Render()
    w2i = vtk.vtkWindowToImageFilter()
    w2i.SetInput(window)
    w2i.ReadFrontBufferOff()
    w2i.Update()
    img = w2i.GetOutput()
    nx, ny, _ = img.GetDimensions()
    pixels = vtk_to_numpy(img.GetPointData().GetScalars())
    pixels = pixels.reshape(ny, nx, -1)[::-1]
    return pixels, "%s t = %.3g" % (title + ":" if title else "", time)


def main():
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("directory", help="fdas output directory (has solid.pvd)")
    parser.add_argument("--output", required=True, help="PNG file to write")
    parser.add_argument("--times", default="last",
                        help="comma-separated snapshot times, or 'last'")
    parser.add_argument("--field", default="strain_energy_density",
                        help="strain_energy_density (default), displacement, "
                             "active_stretch, stress_trace")
    parser.add_argument("--view", default="iso",
                        help="comma-separated views, one per panel or one for all: "
                             + ", ".join(VIEWS))
    parser.add_argument("--title", default="", help="suptitle of the figure")
    parser.add_argument("--labels", default="",
                        help="comma-separated panel labels (default: none)")
    parser.add_argument("--range", default="",
                        help="lo,hi colour range (default: per panel)")
    parser.add_argument("--size", default="700x560", help="panel size WxH")
    parser.add_argument("--no-reference", action="store_true",
                        help="do not draw the reference configuration")
    parser.add_argument("--reference", default="outline",
                        help="outline (default: its edges) or surface (a "
                             "translucent grey surface) for the reference "
                             "configuration")
    args = parser.parse_args()

    records = read_pvd(args.directory)
    specs = args.times.split(",")
    views = args.view.split(",")
    if len(views) == 1:
        views = views * len(specs)
    if len(specs) == 1 and len(views) > 1:
        specs = specs * len(views)
    labels = args.labels.split(",") if args.labels else [""] * len(specs)
    size = tuple(int(v) for v in args.size.split("x"))
    value_range = (tuple(float(v) for v in args.range.split(","))
                   if args.range else None)

    panels = []
    for spec, view, label in zip(specs, views, labels):
        time, pvtu = pick(records, spec)
        panels.append(render_panel(pvtu, time, args.field, view, size,
                                   False if args.no_reference else
                                   ("surface" if args.reference == "surface"
                                    else True),
                                   value_range, label))

    n = len(panels)
    fig, axes = plt.subplots(1, n, figsize=(size[0] / 100. * n, size[1] / 100. + 0.5),
                             squeeze=False)
    for ax, (pixels, caption) in zip(axes[0], panels):
        ax.imshow(pixels)
        ax.set_title(caption, fontsize=11)
        ax.axis("off")
    if args.title:
        fig.suptitle(args.title, fontsize=12)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(args.output)), exist_ok=True)
    fig.savefig(args.output, dpi=100)
    print("render_final_shape: wrote %s (%s)" % (
        args.output, ", ".join("t = %.4g" % pick(records, s)[0] for s in specs)))


if __name__ == "__main__":
    main()
