#!/usr/bin/python3
"""ctest render_3d_swimmer: the ParaView rendering scripts run as documented
(scripts/xvfb-pvpython SCRIPT: xvfb-run -a with Xvfb -noreset, pvpython of
Debian's paraview) on a fresh 3D coupled run.

A tiny 3D swimmer (a plate of 16 x 1 x 6 cells contracting its top surface
in a 28 x 28 x 10 fluid grid, 6 steps, binary output with a z slice) is run,
then scripts/render_3d_swimmer.py renders its last state (3D view and
section, two panels of 320 x 240). Checked:
- the PNG (decoded here with zlib) is 640 x 240;
- the 3D panel shows the iso-surface coloured by |omega| (the Jet map): at
  least 1 % of its pixels are green (3 % here; 0.2 % if the surface takes
  ParaView's default map), which the body's colour never is;
- the section shows omega_z of both signs in blue-white-red: at least 0.2 %
  red and 0.2 % blue pixels, none green;
- what the script reports drawing is what the files hold, computed here
  without ParaView: the solid's bounds equal those of the points of the last
  solid.pvd file (the current configuration: they differ from the reference
  box, so warping the points by the displacement again would fail), the iso
  value is 0.2 x the largest lambda_ci of the last fluid.pvd file, the
  iso-surface has triangles, the section's colour range is the 99.5th
  percentile of |omega_z| of the last fluid-slice.pvd file;
- a directory without fluid output stops with a message naming fluid.pvd;
- scripts/render_final_shape.py (VTK, run the same way) writes a PNG that is
  not blank.
Without pvpython or xvfb-run the test fails and says to run
scripts/install-dependencies.
Usage: render_3d_swimmer.py FDAS_BINARY WORKDIR
"""
import os
import re
import shutil
import struct
import subprocess
import sys
import zlib

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import fdas_output  # noqa: E402

FDAS, WORK = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
failed = []


def check(ok, what):
    print(("ok:     " if ok else "FAILED: ") + what, flush=True)
    if not ok:
        failed.append(what)


SCENE = """
set Dimension    = 3
set End time     = 0.06
set Time step    = 0.01
set Enable fluid = true
subsection Output
  set Directory           = %s
  set Terminal interval   = 100
  set Statistics interval = 1
end
subsection Solid
  set Time integrator = implicit
  set Density ratio   = 1
  subsection Geometry
    set Model name = box
    subsection box
      set Origin                 = 0.3, 0.685, 0.1
      set Length                 = 0.8
      set Thickness              = 0.03
      set Width                  = 0.3
      set Cells along length     = 16
      set Cells across thickness = 1
      set Cells across width     = 6
    end
  end
  subsection Immersed body
    set Name = swimmer
  end
  subsection Material model
    set Model name = neo-Hookean
    subsection neo-Hookean
      set Shear modulus      = 100
      set Volumetric penalty = 1e3
    end
  end
  subsection Actuation
    set Stretch field   = alternating surfaces
    set Direction field = fixed
    subsection Stretch fields
      subsection alternating surfaces
        set Profile               = constant
        set Amplitude             = 0.3
        set Period                = 1
        set Passive head fraction = 0.1
        set Active length         = 0.5
        set Surfaces              = alternating
      end
    end
    subsection Direction fields
      subsection fixed
        set Direction = 1, 0, 0
      end
    end
  end
end
subsection Fluid
  set Reynolds number = 100
  set CFL number      = 0.4
  subsection Grid
    set Lower corner  = 0, 0, 0
    set Box size      = 1.4, 1.4, 0.5
    set Cells along x = 28
  end
  subsection Boundary x-
    set Type = velocity
  end
  subsection Boundary x+
    set Type = outflow
  end
  subsection Boundary y-
    set Type = velocity
  end
  subsection Boundary y+
    set Type = velocity
  end
  subsection Boundary z-
    set Type = velocity
  end
  subsection Boundary z+
    set Type = velocity
  end
end
subsection Postprocess
  set List of postprocessors = solid statistics, visualization, fluid visualization
  subsection visualization
    set Interval = 0
  end
  subsection fluid visualization
    set Fields          = velocity, vorticity, vorticity magnitude, lambda ci
    set Output format   = binary
    set Output interval = 0
    set Slice normal    = z
    set Slice position  = 0.25
    set Write markers   = false
  end
end
"""


def read_png(path):
    """(width, height, uint8 array [h, w, channels]) of an 8-bit RGB/RGBA PNG."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("%s is not a PNG" % path)
    pos, idat, header = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        chunk = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", chunk)
        elif kind == b"IDAT":
            idat += chunk
        pos += 12 + n
    w, h, depth, colour, _, _, interlace = header
    if depth != 8 or colour not in (2, 6) or interlace:
        raise ValueError("%s: only 8-bit RGB(A), non-interlaced" % path)
    c = 3 if colour == 2 else 4
    raw = zlib.decompress(idat)
    stride = w * c
    out = np.zeros((h, stride), dtype=np.int32)
    prev = np.zeros(stride, dtype=np.int32)
    for y in range(h):
        ftype = raw[y * (stride + 1)]
        line = np.frombuffer(raw, np.uint8, stride, y * (stride + 1) + 1).astype(np.int32)
        if ftype == 0:
            cur = line
        elif ftype == 2:
            cur = (line + prev) & 255
        else:  # 1 (sub), 3 (average), 4 (Paeth) depend on the left pixel
            cur = np.zeros(stride, dtype=np.int32)
            for i in range(stride):
                a = cur[i - c] if i >= c else 0
                b = prev[i]
                if ftype == 1:
                    p = a
                elif ftype == 3:
                    p = (a + b) // 2
                else:
                    d = prev[i - c] if i >= c else 0
                    pa, pb, pc = abs(b - d), abs(a - d), abs(a + b - 2 * d)
                    p = a if pa <= pb and pa <= pc else (b if pb <= pc else d)
                cur[i] = (line[i] + p) & 255
        out[y] = cur
        prev = cur
    return w, h, out.reshape(h, w, c)[..., :3].astype(np.uint8)


def colour_fractions(rgb):
    """(green, red, blue, distinct colours) of an RGB panel: green pixels are
    of the Jet map of |omega| only, the section's blue-white-red has none."""
    p = rgb.reshape(-1, 3).astype(int)
    r, g, b = p[:, 0], p[:, 1], p[:, 2]
    green = (g > r + 60) & (g > b + 60)
    red = (r > g + 60) & (r > b + 60)
    blue = (b > r + 60) & (b > g + 20)
    distinct = len(np.unique(p[:, 0] * 65536 + p[:, 1] * 256 + p[:, 2]))
    return green.mean(), red.mean(), blue.mean(), distinct


def main():
    xvfb_pvpython = os.path.join(ROOT, "scripts", "xvfb-pvpython")
    if None in [shutil.which(n) for n in ("pvpython", "xvfb-run", "xauth")]:
        print("FAILED: %s not found: run scripts/install-dependencies (installs "
              "paraview, python3-paraview, xvfb, xauth from Debian)"
              % " and ".join(n for n in ("pvpython", "xvfb-run", "xauth")
                             if shutil.which(n) is None))
        sys.exit(1)
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    out = os.path.join(WORK, "out")
    prm = os.path.join(WORK, "tiny.prm")
    with open(prm, "w") as f:
        f.write(SCENE % out)
    r = subprocess.run([FDAS, prm], cwd=WORK, env=ENV, capture_output=True, text=True)
    if r.returncode != 0:
        print(r.stdout[-3000:], r.stderr[-3000:])
        print("FAILED: the tiny 3D scene did not run")
        sys.exit(1)

    png = os.path.join(WORK, "both.png")
    cmd = [xvfb_pvpython, os.path.join(ROOT, "scripts", "render_3d_swimmer.py"),
           "--output-dir", out, "--time", "last", "--png", png, "--size", "320x240"]
    r = subprocess.run(cmd, cwd=WORK, capture_output=True, text=True)
    print(r.stdout.strip())
    check(r.returncode == 0, "render_3d_swimmer.py exits with 0 (%d%s)"
          % (r.returncode, "" if r.returncode == 0 else ": " + r.stderr[-2000:]))
    m = re.search(r"panel 0: solid t = (\S+) \(\d+ cells, bounds (\S+)\), .*"
                  r"lambda_ci max (\S+), iso (\S+), iso-surface (\d+) triangles, "
                  r"\|omega\| colours 0\.\.(\S+), section colours -(\S+)\.\.", r.stdout)
    check(m is not None, "it reports the panel it drew")
    if m is None or not os.path.exists(png):
        check(os.path.exists(png), "it wrote %s" % png)
        sys.exit(1)

    w, h, rgb = read_png(png)
    check((w, h) == (640, 240), "the PNG is 640 x 240 (two panels of 320 x 240): %d x %d"
          % (w, h))
    green3, _, _, distinct3 = colour_fractions(rgb[:, :w // 2])
    green2, red, blue, distinct2 = colour_fractions(rgb[:, w // 2:])
    check(green3 > 0.01 and distinct3 > 50,
          "3D panel: the iso-surface coloured by |omega| (Jet) shows (%.1f %% "
          "green pixels, %d colours)" % (100 * green3, distinct3))
    check(red > 0.002 and blue > 0.002 and green2 == 0 and distinct2 > 50,
          "section: omega_z of both signs in blue-white-red (%.1f %% red, %.1f %% "
          "blue, %.2f %% green pixels, %d colours)"
          % (100 * red, 100 * blue, 100 * green2, distinct2))

    # What the files hold, read without ParaView.
    solid_t, solid_file = fdas_output.pick(fdas_output.read_pvd(out, "solid.pvd"), "last")
    points, _ = fdas_output.read_unstructured(solid_file)
    want = np.ravel([[points[:, d].min(), points[:, d].max()] for d in range(3)])
    got = np.array([float(v) for v in m.group(2).split(",")])
    reference = np.array([0.3, 1.1, 0.685, 0.715, 0.1, 0.4])
    check(np.allclose(got, want, rtol=0, atol=1e-5),
          "the solid is drawn in its current shape: bounds %s (the file's points: %s)"
          % (m.group(2), ",".join("%.6g" % v for v in want)))
    check(np.abs(want - reference).max() > 5e-3,
          "the current shape differs from the reference box (by %.3g)"
          % np.abs(want - reference).max())
    _, fluid_file = fdas_output.pick(fdas_output.read_pvd(out, "fluid.pvd"), "last")
    lam = fdas_output.read_rectilinear(fluid_file, "lambda_ci")[3]
    check(abs(float(m.group(4)) - 0.2 * lam.max()) <= 1e-5 * lam.max() and lam.max() > 0,
          "iso value %s = 0.2 x the largest lambda_ci %.6g" % (m.group(4), lam.max()))
    check(int(m.group(5)) > 0, "the iso-surface has %s triangles" % m.group(5))
    _, slice_file = fdas_output.pick(fdas_output.read_pvd(out, "fluid-slice.pvd"), "last")
    omega = fdas_output.read_rectilinear(slice_file, "vorticity")[3][..., 2]
    p995 = np.percentile(np.abs(omega), 99.5)
    check(abs(float(m.group(7)) - p995) <= 1e-4 * p995 and p995 > 0,
          "section colours -%s..%s: the 99.5th percentile of |omega_z| is %.6g"
          % (m.group(7), m.group(7), p995))

    # A directory without fluid output: one message, no picture.
    solid_only = os.path.join(WORK, "solid-only")
    os.makedirs(solid_only)
    for name in os.listdir(out):
        if name.startswith("solid"):
            shutil.copy(os.path.join(out, name), solid_only)
    bad = os.path.join(WORK, "bad.png")
    r = subprocess.run(cmd[:cmd.index("--output-dir") + 1] + [solid_only, "--png", bad],
                       cwd=WORK, capture_output=True, text=True)
    msg = (r.stdout + r.stderr).strip().splitlines()
    check(r.returncode != 0 and any("fluid.pvd" in line for line in msg)
          and not os.path.exists(bad),
          "without fluid output it stops naming fluid.pvd: %s"
          % (msg[-1] if msg else "(no message)"))

    # The VTK script of the solid, run the same way.
    shape = os.path.join(WORK, "shape.png")
    r = subprocess.run([xvfb_pvpython, os.path.join(ROOT, "scripts",
                                                    "render_final_shape.py"),
                        out, "--output", shape, "--size", "300x200"],
                       cwd=WORK, capture_output=True, text=True)
    check(r.returncode == 0 and os.path.exists(shape),
          "render_final_shape.py under scripts/xvfb-pvpython writes a PNG (%d%s)"
          % (r.returncode, "" if r.returncode == 0 else ": " + r.stderr[-1500:]))
    if os.path.exists(shape):
        w, h, rgb = read_png(shape)
        _, _, _, distinct = colour_fractions(rgb)
        check(distinct > 50, "its picture (%d x %d) is not blank: %d colours"
              % (w, h, distinct))

    if failed:
        print("%d check(s) failed" % len(failed))
        sys.exit(1)
    print("all checks passed")


main()
