#!/usr/bin/python3
"""Write the parameter reference (build/doc/parameters.md) from `fdas --print-parameters`.

The build runs this after fdas (target `parameters-doc`, part of `make all`), so the
reference always matches the code and a new plugin needs no committed file changed;
the test `parameters_doc` checks what it writes (tests/python/parameters_doc.py)."""
import argparse
import os
import subprocess

HEADER = """# fdas parameters

Every parameter of a 2D and of a 3D scene, with its default value and its
documentation, as printed by `fdas --print-parameters 2` and `fdas --print-parameters 3`
(deal.II's `ParameterHandler::print_parameters`; a value outside an entry's pattern is
refused with the allowed values). Each listing is a valid scene file of its dimension.
Generated in the build (`make parameters-doc`, part of `make all`) by
`scripts/generate_parameter_doc.py`; not committed. Plugin lists (geometries, material
models, actuation fields, postprocessors, delta kernels) come from the plugin
registries, so a new plugin appears here by itself.
"""


def listing(fdas, dim):
    """The output of `fdas --print-parameters DIM`."""
    return subprocess.run([fdas, "--print-parameters", str(dim)], check=True,
                          capture_output=True, text=True).stdout


def generate(fdas):
    text = HEADER
    for dim in (2, 3):
        text += "\n## %dD scenes\n\n```\n%s\n```\n" % (dim, listing(fdas, dim).rstrip())
    return text


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--fdas", default="build/fdas", help="the fdas executable")
    parser.add_argument("--output", default="build/doc/parameters.md")
    args = parser.parse_args()
    text = generate(args.fdas)
    os.makedirs(os.path.dirname(os.path.abspath(args.output)), exist_ok=True)
    with open(args.output, "w") as f:
        f.write(text)


if __name__ == "__main__":
    main()
