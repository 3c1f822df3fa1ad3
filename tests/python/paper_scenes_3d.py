#!/usr/bin/python3
"""ctest paper_scenes_3d: the seed paper's 3D scenes in fluid are valid input
and are the paper's scenes (prm/paper/fig10_plate_undulation.prm,
fig12_jellyfish_bell.prm, fig15_ephyra_radial_azimuthal.prm,
fig15_ephyra_radial_only.prm).

Each scene runs twice:
- as written, with 'End time = 0' (setup only; planning 'estimate', only the
  swimming postprocessor): the header must give the scene's box, grid and
  Reynolds number, the solid's cell count at the file's own resolution (which
  also passes the setup checks there: cells of at most 2 h, marker density),
  the boundaries, the frame following the body along its swimming axis, and
  the swimming period;
- two steps at a coarse grid (the plate and the ephyra keep their meshes;
  the bell is coarsened to 3 refinements and 2 layers), with the solid
  written at every step: the run must finish with finite statistics, and
  the active stretch written at each cell centre must equal
  lambda_a = 1 - alpha g(t)
  exp(-distance/d0) computed here from the paper's values (amplitude, time
  profile and period, the passive head and active segment, the contracting
  surface; d0 = thickness/3) and the cell's body coordinates, to 1e-4 (the
  positions are written in single precision; a wrong amplitude, region or
  surface is off by 1e-2 or more).
The direction fields, which the output does not show, are checked in the
scene's values: fixed along the plate, azimuthal about the bell's axis, radial
about the ephyra's axis, and for the radial + azimuthal ephyra the expression
(evaluated here) radial on the arms and azimuthal in the disk's rim layer.
Usage: paper_scenes_3d.py FDAS_BINARY WORKDIR
"""
import math
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
sys.path.insert(0, os.path.join(ROOT, "benchmarks"))
import fdas_output  # noqa: E402
from swimming_sweep import override_block, prm_values  # noqa: E402

FDAS, WORK = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
STRETCH = "Solid/Actuation/Stretch fields/alternating surfaces/"
failed = []


def check(ok, what):
    print(("ok:     " if ok else "FAILED: ") + what, flush=True)
    if not ok:
        failed.append(what)


# The paper's values (Sect. 3.2.2 for the plate, 3.2.3 for the bell) and the
# scenes' documented choices (the ephyra: Sect. 4 gives no values).
PLATE = dict(
    file="fig10_plate_undulation", body="swimmer", axis="x",
    Re=1000, grid=(256, 256, 64), lower=(0, 0, 0), size=(2.8, 2.8, 0.7),
    solid_cells=84 * 3 * 21, geometry="box",
    boundaries="x- velocity, x+ outflow, y- velocity, y+ velocity, "
               "z- periodic, z+ periodic",
    G=1000, profile="sinusoidal", alpha=0.2, T=1, head=0.1, delta=0.5,
    surfaces="alternating", area=0.25,
    coarse={"Fluid/Grid/Cells along x": 64})
BELL = dict(
    file="fig12_jellyfish_bell", body="bell", axis="y",
    Re=500, grid=(100, 120, 100), lower=(-1.25, -2, -1.25), size=(2.5, 3, 2.5),
    solid_cells=5 * 4 ** 4 * 3, geometry="bell",
    boundaries="x- velocity, x+ velocity, y- outflow, y+ velocity, "
               "z- velocity, z+ velocity",
    G=100, profile="constant", alpha=0.8, T=2, head=0.6667, delta=0.21,
    surfaces="bottom", area=math.pi * 0.25,
    coarse={"Fluid/Grid/Cells along x": 50,
            "Solid/Geometry/bell/Global refinements": 3,
            "Solid/Geometry/bell/Cells across thickness": 2})
EPHYRA = dict(
    body="ephyra", axis="y",
    Re=500, grid=(100, 120, 100), lower=(-1.25, -2, -1.25), size=(2.5, 3, 2.5),
    solid_cells=8 * (8 + 2 * 4) * 4 ** 2 * 2, geometry="ephyra",
    boundaries="x- velocity, x+ velocity, y- outflow, y+ velocity, "
               "z- velocity, z+ velocity",
    G=100, profile="constant", alpha=0.25, T=2, surfaces="bottom", area=0.4387,
    coarse={"Fluid/Grid/Cells along x": 50})
SCENES = [PLATE, BELL,
          dict(EPHYRA, file="fig15_ephyra_radial_azimuthal", head=1 / 3, delta=1 / 3,
               direction="radial on the arms, azimuthal in the rim layer"),
          dict(EPHYRA, file="fig15_ephyra_radial_only", head=0.5, delta=0.25,
               direction="radial")]


def run(name, text, overrides):
    for path, value in overrides.items():
        text += override_block(path, value)
    prm = os.path.join(WORK, name + ".prm")
    with open(prm, "w") as f:
        f.write(text)
    p = subprocess.run([FDAS, prm], env=ENV, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True)
    with open(os.path.join(WORK, name + ".log"), "w") as f:
        f.write(p.stdout)
    return p, prm_values(text)


def header(out):
    """The values of the run header, or None where a line is missing."""
    h = {}
    m = re.search(r"^  fluid: Re = (\S+), grid (\d+) x (\d+) x (\d+) = \d+ cells, "
                  r"h = \S+, box \[([^\]]*)\] \+ \[([^\]]*)\]", out, re.M)
    if m:
        h["Re"] = float(m.group(1))
        h["grid"] = tuple(int(m.group(i)) for i in (2, 3, 4))
        h["lower"] = tuple(float(v) for v in m.group(5).split(","))
        h["size"] = tuple(float(v) for v in m.group(6).split(","))
    m = re.search(r"^  solid: (\d+) cells, \d+ dofs; geometry '([^']*)'", out, re.M)
    if m:
        h["solid_cells"], h["geometry"] = int(m.group(1)), m.group(2)
    m = re.search(r"^  boundaries: (.*)$", out, re.M)
    h["boundaries"] = m.group(1).strip() if m else None
    m = re.search(r"^  frame: follows body '([^']*)' .* along (.*)$", out, re.M)
    h["frame"] = (m.group(1), m.group(2).strip()) if m else None
    m = re.search(r"^swimming: \d+ complete period\(s\) of T = (\S+)$", out, re.M)
    h["T"] = float(m.group(1)) if m else None
    return h


def close(a, b):
    return a is not None and len(a) == len(b) and all(
        abs(x - y) <= 1e-9 * max(1, abs(y)) for x, y in zip(a, b))


def solid_cells(path):
    """Cell centres (mean of the 8 vertices: the Q1 centre at which fdas
    evaluates the stretch) and the cell values of active_stretch."""
    points, stretch = [], []
    for piece in fdas_output._pieces(path):
        root = ET.parse(piece).getroot()
        htype = root.get("header_type", "UInt32")
        order = root.get("byte_order", "LittleEndian")
        p = root.find("UnstructuredGrid/Piece")
        points.append(fdas_output._array(p.find("Points/DataArray"), htype,
                                         order).reshape(-1, 8, 3))
        arrays = {a.get("Name"): a for a in p.find("PointData")}
        stretch.append(fdas_output._array(arrays["active_stretch"], htype,
                                          order).reshape(-1, 8)[:, 0])
    return (np.concatenate(points).astype(float).mean(axis=1),
            np.concatenate(stretch).astype(float))


def bell_coordinates(X, v):
    """(s, distance from the inner surface, local thickness) of points X of
    the 'bell' geometry (R1 = R3): the foot of the normal on the outer
    ellipse, its arc length from the apex, the bell's thickening profile."""
    g = "Solid/Geometry/bell/"
    R1, R2 = float(v[g + "Semi-axis R1"]), float(v[g + "Semi-axis R2"])
    h = float(v[g + "Thickness"])
    eps = float(v[g + "Top thickening"])
    frac = float(v[g + "Thickened fraction"])
    rim = math.radians(float(v[g + "Opening angle"]))
    theta = np.linspace(0, rim, 400001)
    speed = np.sqrt((R1 * np.cos(theta)) ** 2 + (R2 * np.sin(theta)) ** 2)
    arc = np.concatenate([[0], np.cumsum(0.5 * (speed[1:] + speed[:-1]) *
                                         np.diff(theta))])
    r, y = np.hypot(X[:, 0], X[:, 2]), X[:, 1]
    t = np.arctan2(r / R1, y / R2)  # start: exact on the outer surface
    for _ in range(50):  # Newton on the foot-point condition (X - P) x n = 0
        P = np.stack([R1 * np.sin(t), R2 * np.cos(t)], 1)
        dP = np.stack([R1 * np.cos(t), -R2 * np.sin(t)], 1)
        n = np.stack([np.sin(t) / R1, np.cos(t) / R2], 1)
        dn = np.stack([np.cos(t) / R1, -np.sin(t) / R2], 1)
        D = np.stack([r, y], 1) - P
        f = D[:, 0] * n[:, 1] - D[:, 1] * n[:, 0]
        df = (-dP[:, 0] * n[:, 1] + dP[:, 1] * n[:, 0] + D[:, 0] * dn[:, 1]
              - D[:, 1] * dn[:, 0])
        t = t - f / df
    P = np.stack([R1 * np.sin(t), R2 * np.cos(t)], 1)
    depth = np.hypot(r - P[:, 0], y - P[:, 1])
    s = np.interp(t, theta, arc)
    s_t = frac * arc[-1]
    q = np.clip(1 - (s / s_t) ** 2, 0, None)
    thickness = h + eps * q * q * (s < s_t)
    return s, thickness - depth, thickness, arc[-1]


def expected_stretch(scene, v, X, time):
    alpha, T = scene["alpha"], scene["T"]
    head, delta = scene["head"], scene["delta"]
    if scene["geometry"] == "box":
        x0, y0, _ = (float(c) for c in v["Solid/Geometry/box/Origin"].split(","))
        thickness = float(v["Solid/Geometry/box/Thickness"])
        length = float(v["Solid/Geometry/box/Length"])
        s, zeta = X[:, 0] - x0, X[:, 1] - y0
        thickness = np.full(len(X), thickness)
    elif scene["geometry"] == "bell":
        s, zeta, thickness, length = bell_coordinates(X, v)
    else:  # ephyra: the coordinates of 'disk', length R + L
        g = "Solid/Geometry/ephyra/"
        c = [float(x) for x in v[g + "Center"].split(",")]
        h = float(v[g + "Thickness"])
        length = float(v[g + "Disk radius"]) + float(v[g + "Arm length"])
        s = np.hypot(X[:, 0] - c[0], X[:, 2] - c[2])
        zeta, thickness = X[:, 1] - c[1] + h / 2, np.full(len(X), h)
    phase = (time % T) / T
    g = abs(math.sin(2 * math.pi * time / T)) if scene["profile"] == "sinusoidal" else 1
    if scene["surfaces"] == "alternating":
        distance = thickness - zeta if phase < 0.5 else zeta
    else:  # bottom, first half period
        distance = zeta
        if phase >= 0.5:
            g = 0
    active = (s >= head * length) & (s <= head * length + delta)
    return np.where(active, 1 - alpha * g * np.exp(-distance / (thickness / 3)), 1.0)


def muparser_to_python(expression):
    return expression.replace("^", "**").replace("if(", "iff(")


def direction_at(v, points):
    """The 'expression' direction field of scene values v at points."""
    base = "Solid/Actuation/Direction fields/expression/"
    names = {"iff": lambda c, a, b: a if c else b, "pi": math.pi}
    for pair in v.get(base + "Function constants", "").split(","):
        if "=" in pair:
            k, val = pair.split("=")
            names[k.strip()] = float(val)
    comps = [muparser_to_python(e) for e in v[base + "Function expression"].split(";")]
    out = []
    for x, y, z in points:
        a = np.array([eval(c, {"__builtins__": {}}, dict(names, x=x, y=y, z=z))
                      for c in comps], dtype=float)
        out.append(a / np.linalg.norm(a))
    return np.array(out)


def check_direction(scene, v):
    field = v.get("Solid/Actuation/Direction field")
    base = "Solid/Actuation/Direction fields/"

    def vector(entry):
        return [float(c) for c in v.get(base + entry, "nan,nan,nan").split(",")]

    def axis_ok(name):
        return (close(vector(name + "/Axis point"), (0, 0, 0)) and
                close(vector(name + "/Axis direction"), (0, 1, 0)))

    if scene["geometry"] == "box":
        return (field == "fixed" and close(vector("fixed/Direction"), (1, 0, 0)) and
                v.get(base + "fixed/Specify by", "direction") == "direction",
                "fixed along the length (x)")
    if scene["geometry"] == "bell":
        return field == "azimuthal" and axis_ok("azimuthal"), "azimuthal about the y axis"
    if scene["direction"] == "radial":
        return field == "radial" and axis_ok("radial"), "radial from the y axis"
    if field != "expression":
        return False, scene["direction"]
    # Points on the arms (distance from the axis > R) and in the rim layer
    # (R - R/3 < distance <= R), at several angles: radial resp. azimuthal.
    R = float(v["Solid/Geometry/ephyra/Disk radius"])
    ok = True
    for phi in np.linspace(0, 2 * math.pi, 16, endpoint=False):
        e_r = np.array([math.cos(phi), 0, math.sin(phi)])
        e_phi = np.array([-math.sin(phi), 0, math.cos(phi)])
        for dist, want in ((1.05 * R, e_r), (1.9 * R, e_r), (0.7 * R, e_phi),
                           (0.99 * R, e_phi)):
            a = direction_at(v, [dist * e_r])[0]
            ok = ok and abs(abs(a @ want) - 1) < 1e-9
    return ok, scene["direction"]


shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
for scene in SCENES:
    name = scene["file"]
    with open(os.path.join(ROOT, "prm", "paper", name + ".prm")) as f:
        text = f.read()

    # 1. The file as written: setup only.
    p, v = run(name + "-setup", text, {
        "End time": 0, "Fluid/FFTW planning": "estimate",
        "Postprocess/List of postprocessors": "swimming",
        "Output/Directory": os.path.join(WORK, name + "-setup")})
    h = header(p.stdout)
    check(p.returncode == 0, "%s: the file's setup runs (exit %d)" % (name,
                                                                       p.returncode))
    check(h.get("Re") == scene["Re"], "%s: Re = %g (%s)" % (name, scene["Re"],
                                                            h.get("Re")))
    check(close(h.get("lower"), scene["lower"]) and close(h.get("size"), scene["size"]),
          "%s: box %s + %s (%s + %s)" % (name, scene["lower"], scene["size"],
                                         h.get("lower"), h.get("size")))
    check(h.get("grid") == scene["grid"], "%s: grid %s (%s)" % (name, scene["grid"],
                                                                h.get("grid")))
    check(h.get("solid_cells") == scene["solid_cells"] and
          h.get("geometry") == scene["geometry"],
          "%s: geometry '%s' of %d cells (%s, %s)" % (
              name, scene["geometry"], scene["solid_cells"], h.get("geometry"),
              h.get("solid_cells")))
    check(h.get("boundaries") == scene["boundaries"],
          "%s: boundaries %s (%s)" % (name, scene["boundaries"], h.get("boundaries")))
    check(h.get("frame") == (scene["body"], scene["axis"]),
          "%s: the frame follows '%s' along %s (%s)" % (name, scene["body"],
                                                         scene["axis"], h.get("frame")))
    check(h.get("T") == scene["T"] and
          float(v.get(STRETCH + "Period", "nan")) == scene["T"],
          "%s: swimming and actuation period T = %g (%s, %s)" % (
              name, scene["T"], h.get("T"), v.get(STRETCH + "Period")))
    swim = "Postprocess/swimming/"
    check("swimming" in v.get("Postprocess/List of postprocessors", "") and
          abs(float(v.get(swim + "Reference area", "nan")) - scene["area"]) < 1e-4,
          "%s: swimming postprocessor with reference area %.4g (%s)" % (
              name, scene["area"], v.get(swim + "Reference area")))
    mat = "Solid/Material model/neo-Hookean/"
    check(v.get("Solid/Material model/Model name") == "neo-Hookean" and
          float(v.get(mat + "Shear modulus", "nan")) == scene["G"] and
          float(v.get("Solid/Density ratio", "nan")) == 1,
          "%s: neo-Hookean, G = %g, rho_r = 1" % (name, scene["G"]))
    ok, what = check_direction(scene, v)
    check(ok, "%s: contraction direction %s" % (name, what))

    # 2. Two steps at a coarse resolution, the solid written at every step.
    directory = os.path.join(WORK, name)
    dt = float(v["Time step"])
    p, v = run(name, text, dict(scene["coarse"], **{
        "End time": 1.5 * dt, "Fluid/FFTW planning": "estimate",
        "Output/Directory": directory, "Output/Statistics interval": 1,
        "Postprocess/List of postprocessors": "fluid statistics, solid statistics, "
                                              "swimming, visualization",
        "Postprocess/visualization/Interval": 0}))
    m = re.search(r"^fluid: (\d+) steps to t = ", p.stdout, re.M)
    with open(os.path.join(directory, "statistics.txt")) as f:
        rows = [l.split() for l in f if not l.startswith("#")][1:]
    finite = all(math.isfinite(float(x)) for r in rows for x in r)
    check(p.returncode == 0 and m is not None and int(m.group(1)) == 2 and
          len(rows) == 3 and finite,
          "%s: two coarse steps run, finite statistics (exit %d)" % (name, p.returncode))
    if p.returncode != 0:
        print(p.stdout[-2000:])
        continue
    records = fdas_output.read_pvd(directory, "solid.pvd")
    X, _ = solid_cells(records[0][1])  # reference configuration at t = 0
    worst = 0
    for time, path in records:
        _, stretch = solid_cells(path)
        expected = expected_stretch(scene, v, X, time)
        worst = max(worst, np.abs(stretch - expected).max())
    # The last snapshot contracts by far more than the tolerance (the plate's
    # sinusoidal profile is still small there: 1 - lambda_a = 0.0076).
    check(len(records) == 3 and worst < 1e-4 and 1 - expected.min() > 5e-3,
          "%s: active stretch %s, alpha %g, period %g, passive head %.4g, active "
          "length %.4g, %s surface (largest difference %.2g in %d snapshots)" % (
              name, scene["profile"], scene["alpha"], scene["T"], scene["head"],
              scene["delta"], scene["surfaces"], worst, len(records)))

print("paper_scenes_3d: %s" % ("all checks passed" if not failed else
                               "%d check(s) failed" % len(failed)))
sys.exit(1 if failed else 0)
