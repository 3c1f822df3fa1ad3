#!/usr/bin/python3
"""ctest parameters_doc: the parameter reference that the build writes
(scripts/generate_parameter_doc.py, target parameters-doc) is complete and correct.

- the generator runs and writes one listing for 2D and one for 3D scenes;
- each listing is a valid scene of its dimension: `fdas --print-parameters LISTING`
  reads it back (every entry declared, every default within its pattern) and prints
  it unchanged, with 'Dimension' the listing's;
- every entry is documented (a comment above its 'set' line);
- every plugin that source/ registers (FDAS_REGISTER_GEOMETRY, ..._MATERIAL_MODEL,
  ..._STRETCH_FIELD, ..._DIRECTION_FIELD, ..._POSTPROCESSOR, ..._DELTA_KERNEL) has its
  subsection under its registry's section and a line in the registry's 'Available:'
  list, in both listings. The names are read from the sources, not listed here: a new
  plugin is covered without editing this test.

Usage: parameters_doc.py FDAS_BINARY WORKDIR
"""
import glob
import os
import re
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FDAS, WORK = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
failed = []

# Each registry's macro and the section that holds one subsection per plugin.
REGISTRIES = {
    "FDAS_REGISTER_GEOMETRY": "Solid/Geometry",
    "FDAS_REGISTER_MATERIAL_MODEL": "Solid/Material model",
    "FDAS_REGISTER_STRETCH_FIELD": "Solid/Actuation/Stretch fields",
    "FDAS_REGISTER_DIRECTION_FIELD": "Solid/Actuation/Direction fields",
    "FDAS_REGISTER_POSTPROCESSOR": "Postprocess",
    "FDAS_REGISTER_DELTA_KERNEL": "Coupling",
}


def check(ok, what, detail=""):
    print("%s %s%s" % ("OK" if ok else "FAILED", what,
                       "" if ok or not detail else ": " + detail))
    if not ok:
        failed.append(what)


def registered_names(macro):
    """The names registered with @p macro in source/**/*.cc."""
    call = re.compile(macro + r"\(\s*[^,]+,\s*\"([^\"]*)\"")
    names = set()
    for path in glob.glob(os.path.join(ROOT, "source", "**", "*.cc"), recursive=True):
        with open(path) as f:
            names.update(call.findall(f.read()))
    return sorted(names)


def subsection_paths(listing):
    """Every subsection of a PRM listing as 'A/B/C'."""
    paths, stack = set(), []
    for line in listing.splitlines():
        s = line.strip()
        if s.startswith("subsection "):
            stack.append(s[len("subsection "):])
            paths.add("/".join(stack))
        elif s == "end":
            stack.pop()
    return paths


doc = os.path.join(WORK, "parameters.md")
run = subprocess.run(["/usr/bin/python3",
                      os.path.join(ROOT, "scripts", "generate_parameter_doc.py"),
                      "--fdas", FDAS, "--output", doc], capture_output=True, text=True)
check(run.returncode == 0 and os.path.exists(doc), "the generator writes the reference",
      run.stderr)
text = open(doc).read() if os.path.exists(doc) else ""
sections = re.findall(r"^## (\d)D scenes\n\n```\n(.*?)\n```$", text, re.S | re.M)
check([d for d, _ in sections] == ["2", "3"], "one listing for 2D and one for 3D scenes",
      str([d for d, _ in sections]))

for dim, listing in sections:
    check(re.search(r"^set Dimension\s*= %s\b" % dim, listing, re.M) is not None,
          "%sD listing: 'Dimension = %s'" % (dim, dim))
    scene = os.path.join(WORK, "listing_%sd.prm" % dim)
    with open(scene, "w") as f:
        f.write(listing + "\n")
    back = subprocess.run([FDAS, "--print-parameters", scene], capture_output=True,
                          text=True)
    # Only the first line (which says where the values come from) differs.
    same = back.stdout.rstrip().splitlines()[1:] == listing.splitlines()[1:]
    check(back.returncode == 0 and same,
          "%sD listing is a valid scene: fdas reads it back unchanged" % dim,
          back.stderr.strip()[:400])

    lines = listing.splitlines()
    undocumented = [l.strip() for i, l in enumerate(lines)
                    if l.strip().startswith("set ") and
                    not lines[i - 1].strip().startswith("#")]
    check(not undocumented, "%sD listing: every entry documented" % dim,
          "; ".join(undocumented[:5]))

    paths = subsection_paths(listing)
    for macro, section in REGISTRIES.items():
        names = registered_names(macro)
        missing = [n for n in names if section + "/" + n not in paths or
                   re.search(r"^\s*# %s: " % re.escape(n), listing, re.M) is None]
        check(names and not missing,
              "%sD listing: the %d plugins of %s, each with its subsection in '%s' and "
              "in 'Available:'" % (dim, len(names), macro, section),
              "missing: %s" % ", ".join(missing) if names else "no plugin found")

print("FAILED: %s" % "; ".join(failed) if failed else "all checks passed")
sys.exit(1 if failed else 0)
