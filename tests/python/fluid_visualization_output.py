#!/usr/bin/python3
"""ctest fluid_visualization_output: the files of `fluid visualization`.

A 3D Taylor-Green scene (16^3 cells, two steps) with every field (velocity,
pressure, vorticity, vorticity magnitude, lambda ci), read back with
scripts/fdas_output.py:
- binary (zlib) and ascii output hold the same values (ascii has 8 digits),
  and the binary files are smaller;
- vorticity_magnitude is |vorticity| and lambda_ci >= 0, positive somewhere
  (the Taylor-Green cells rotate);
- a slice (`Slice normal` z, then x) is the plane of cell centres of the layer
  that contains `Slice position`, with the values of that layer of the full
  grid, bit for bit; on 2 ranks too (z: the layer lies in one rank's slab;
  x: every rank writes its part of the plane);
- `Write full grid = false` writes the slice series only;
- `Slice fields` gives the slice its own fields; lambda_ci alone is
  lambda_ci beside vorticity_magnitude (one gradient per cell for both);
- every .vtr piece carries its time as the field TIME, the time of its entry
  in the .pvd;
- `Compression level` 0 (stored) and 9 hold the values of level 1 (the
  default) bit for bit, in more bytes (0) and no more bytes (9);
- `Output precision = single` writes Float32 fields, the double fields
  rounded to float bit for bit, in fewer bytes.
Usage: fluid_visualization_output.py FDAS_BINARY WORKDIR
"""
import glob
import math
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from fdas_output import pick, read_pvd, read_rectilinear  # noqa: E402

FDAS, WORK = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
FIELDS = ["velocity", "pressure", "vorticity", "vorticity_magnitude", "lambda_ci"]
N, H = 16, 2 * math.pi / 16
failed = []


def check(ok, what):
    print(("ok:     " if ok else "FAILED: ") + what, flush=True)
    if not ok:
        failed.append(what)


def run(name, ranks=1, **settings):
    """Runs the scene into WORK/NAME with these fluid visualization settings."""
    directory = os.path.join(WORK, name)
    with open(os.path.join(ROOT, "prm", "benchmarks", "taylor_green_3d.prm")) as f:
        text = f.read()
    text += ("set End time = 0.2\nsubsection Output\n  set Directory = %s\n"
             "  set Statistics interval = 1\nend\nsubsection Fluid\n"
             "  set CFL number = 0\n  subsection Grid\n    set Cells along x = %d\n"
             "  end\nend\nsubsection Postprocess\n"
             "  set List of postprocessors = fluid visualization\n"
             "  subsection fluid visualization\n"
             "    set Fields = velocity, pressure, vorticity, vorticity magnitude, "
             "lambda ci\n" % (directory, N))
    for key, value in settings.items():
        text += "    set %s = %s\n" % (key.replace("_", " ").capitalize(), value)
    text += "  end\nend\n"
    prm = directory + ".prm"
    with open(prm, "w") as f:
        f.write(text)
    cmd = [FDAS, prm] if ranks == 1 else ["mpirun", "-np", str(ranks),
                                          "--oversubscribe", FDAS, prm]
    subprocess.run(cmd, check=True, env=ENV, stdout=subprocess.DEVNULL)
    return directory


def fields(directory, series="fluid.pvd"):
    """(time, x, y, z, {field: values}) of the last snapshot of SERIES."""
    t, path = pick(read_pvd(directory, series), "last")
    values = {}
    for f in FIELDS:
        x, y, z, values[f] = read_rectilinear(path, f)
    return t, x, y, z, values


def size(directory, pattern):
    return sum(os.path.getsize(p) for p in glob.glob(os.path.join(directory, pattern)))


shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)

binary = run("binary", Slice_normal="z", Slice_position="3.0")
ascii_ = run("ascii", Output_format="ascii")
t, x, y, z, b = fields(binary)
ta, xa, ya, za, a = fields(ascii_)
check(b["velocity"].shape == (N, N, N, 3) and len(x) == N + 1 and
      abs(x[1] - H) < 1e-15, "binary: 16^3 cells of velocity at h = 2 pi/16")
worst = max(np.abs(b[f] - a[f]).max() / np.abs(b[f]).max() for f in FIELDS)
check(t == ta and worst < 1e-7 and np.abs(z - za).max() < 1e-7,
      "binary and ascii hold the same fields (largest difference %.1e of the "
      "field's maximum)" % worst)
sb, sa = size(binary, "fluid-0*"), size(ascii_, "fluid-0*")
check(sb < 0.8 * sa, "binary files are smaller: %d vs %d bytes ascii" % (sb, sa))
w = b["vorticity"]
check(np.abs(np.sqrt((w ** 2).sum(axis=-1)) - b["vorticity_magnitude"]).max()
      < 1e-14 * np.abs(w).max(), "vorticity_magnitude = |vorticity|")
check(b["lambda_ci"].min() >= 0 and b["lambda_ci"].max() > 0.1,
      "lambda_ci >= 0, positive in the vortices (max %.3g)" % b["lambda_ci"].max())

# The slice: layer k = floor(3.0 / h) = 7, centre z = 7.5 h.
k = int(3.0 // H)
ts, xs, ys, zs, s = fields(binary, "fluid-slice.pvd")
check(ts == t and len(zs) == 1 and abs(zs[0] - (k + 0.5) * H) < 1e-12 and
      np.array_equal(xs, x) and s["velocity"].shape == (1, N, N, 3),
      "slice z = 3.0: the plane z = %.4f of layer %d, 16 x 16 cells" % (zs[0], k))
check(all(np.array_equal(s[f][0], b[f][k]) for f in FIELDS),
      "slice z: the values of layer %d of the full grid, bit for bit" % k)

two_z = run("two-z", 2, Slice_normal="z", Slice_position="3.0")
t2, _, _, _, b2 = fields(two_z)
_, _, _, zs2, s2 = fields(two_z, "fluid-slice.pvd")
_, slice_file = pick(read_pvd(two_z, "fluid-slice.pvd"), "last")
check(open(slice_file).read().count("<Piece") == 1 and
      all(np.array_equal(s2[f][0], b2[f][k]) for f in FIELDS) and
      all(np.abs(b2[f] - b[f]).max() < 1e-12 * np.abs(b[f]).max() for f in FIELDS),
      "2 ranks, slice z: one piece (the layer's slab), the full grid's layer; "
      "the grid agrees with 1 rank")

two_x = run("two-x", 2, Slice_normal="x", Slice_position="1", Write_full_grid="false")
i = int(1 // H)
xs3, ys3, zs3 = fields(two_x, "fluid-slice.pvd")[1:4]
s3 = fields(two_x, "fluid-slice.pvd")[4]
_, slice_file = pick(read_pvd(two_x, "fluid-slice.pvd"), "last")
check(not os.path.exists(os.path.join(two_x, "fluid.pvd")) and
      open(slice_file).read().count("<Piece") == 2 and len(xs3) == 1 and
      abs(xs3[0] - (i + 0.5) * H) < 1e-12 and
      all(np.array_equal(s3[f][:, :, 0], b2[f][:, :, i]) for f in FIELDS),
      "2 ranks, slice x = 1 only: no fluid.pvd, two pieces assembling layer %d "
      "of the grid" % i)

# `Slice fields`: the slice carries its own list (omega on the plane, only the
# vortex cores on the grid).
own = run("slice-fields", Fields="lambda ci", Slice_fields="vorticity",
          Slice_normal="z", Slice_position="3.0")


def arrays(directory, series):
    _, path = pick(read_pvd(directory, series), "last")
    piece = glob.glob(path.replace(".pvtr", ".*.vtr"))[0]
    text = open(piece, errors="replace").read()
    return sorted(set(n.split('"')[0] for n in text.split('Name="')[1:]) & set(FIELDS))


_, own_slice = pick(read_pvd(own, "fluid-slice.pvd"), "last")
own_vorticity = read_rectilinear(own_slice, "vorticity")[3]
check(arrays(own, "fluid.pvd") == ["lambda_ci"] and
      arrays(own, "fluid-slice.pvd") == ["vorticity"] and
      np.array_equal(own_vorticity[0], b["vorticity"][k]),
      "'Slice fields = vorticity' with 'Fields = lambda ci': the grid has "
      "lambda_ci only, the slice vorticity only, the grid's layer bit for bit")


# lambda_ci alone (the pass of its own) and beside |omega| (from the same
# gradient as |omega|) are the same numbers.
_, own_grid = pick(read_pvd(own, "fluid.pvd"), "last")
check(np.array_equal(read_rectilinear(own_grid, "lambda_ci")[3], b["lambda_ci"]),
      "lambda_ci written alone and beside vorticity_magnitude: bit for bit")

# TIME in every piece: the .pvd's time of that file.
series = read_pvd(binary, "fluid.pvd")
ok = len(series) >= 2
for tp, path in series:
    for piece in glob.glob(path.replace(".pvtr", ".*.vtr")):
        text = open(piece, errors="replace").read()
        m = text.split('Name="TIME" NumberOfTuples="1" format="ascii">')
        # The .pvd has 10 digits, TIME 17.
        ok = ok and len(m) == 2 and abs(float(m[1].split("<")[0]) - tp) <= 1e-9 * max(1, tp)
check(ok, "every .vtr piece holds TIME, the time of its .pvd entry to 1e-9 (%d snapshots)"
      % len(series))


def raw_arrays(directory):
    """{field: values} of the last full-grid snapshot, with the array types."""
    _, path = pick(read_pvd(directory, "fluid.pvd"), "last")
    piece = glob.glob(path.replace(".pvtr", ".*.vtr"))[0]
    types = dict((a.get("Name"), a.get("type")) for a in
                 ET.parse(piece).getroot().iter("DataArray"))
    return {f: read_rectilinear(path, f)[3] for f in FIELDS}, types


level0, level9 = run("level-0", Compression_level="0"), run("level-9", Compression_level="9")
b1, _ = raw_arrays(binary)
b0, _ = raw_arrays(level0)
b9, _ = raw_arrays(level9)
s1, s0, s9 = (size(d, "fluid-0*") for d in (binary, level0, level9))
check(all(np.array_equal(b0[f], b1[f]) and np.array_equal(b9[f], b1[f]) for f in FIELDS)
      and s0 > 1.05 * s1 and s9 <= s1,
      "Compression level 0, 1, 9: the same values bit for bit; %d, %d, %d bytes"
      % (s0, s1, s9))

single = run("single", Output_precision="single")
bs, types = raw_arrays(single)
_, types_double = raw_arrays(binary)
ss = size(single, "fluid-0*")
check(all(types[f] == "Float32" and types_double[f] == "Float64" for f in FIELDS) and
      all(np.array_equal(bs[f], b1[f].astype(np.float32)) for f in FIELDS) and
      ss < 0.75 * s1,
      "Output precision = single: Float32 fields, the double ones rounded to float "
      "bit for bit, %d bytes against %d" % (ss, s1))

print("fluid_visualization_output: %s" % ("all checks passed" if not failed else
                                          "%d check(s) failed" % len(failed)))
sys.exit(1 if failed else 0)
