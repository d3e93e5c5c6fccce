#!/usr/bin/python3
"""Check that the default last fit never ends worse than the decimation's spheres.

For every mesh of tools/reproduce_table1.py (at its sphere count) and the meshes beyond the table
that tools/fetch_meshes.py also fetches (at 50 spheres): `spheremesh approximate` by default and
with `--refine 0`, both measured by `spheremesh evaluate`; prints H, M12 and M21 of each and the
time of each approximation, and exits 1 if the default is above `--refine 0` on any figure.

    tools/check_last_fit.py [--build build] [--meshes DIR] [NAME.off ...]
"""
import argparse
import json
import pathlib
import sys
import tempfile

from fetch_meshes import MESHES as CACHED
from reproduce_table1 import MESHES as TABLE, ROOT, run

BEYOND_TABLE = [name for name in CACHED if name not in {file for file, _, _ in TABLE} and name != "armadillo.off"]
FIGURES = ("hausdorff", "m12", "m21")


def approximate_and_measure(tool, mesh, spheres, extra, output):
    _, seconds = run([tool, "approximate", mesh, "--spheres", spheres, "-o", output, *extra])
    figures, _ = run([tool, "evaluate", mesh, output, "--json"])
    return json.loads(figures), seconds


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=str(ROOT / "build"))
    parser.add_argument("--meshes", default=str(pathlib.Path.home() / ".cache/spheremesh/meshes"))
    parser.add_argument("names", nargs="*", help="meshes to check (default: all)")
    args = parser.parse_args()
    tool, meshes = pathlib.Path(args.build) / "spheremesh", pathlib.Path(args.meshes)
    cases = [(file, spheres) for file, spheres, _ in TABLE] + [(name, 50) for name in BEYOND_TABLE]
    if args.names:
        cases = [(file, spheres) for file, spheres in cases if file in args.names]
    worse = []
    print(f"{'mesh':<24} {'spheres':>7}  {'--refine 0: H':>13} {'M12':>6} {'M21':>6} {'s':>5}"
          f"  {'default: H':>10} {'M12':>6} {'M21':>6} {'s':>5}")
    with tempfile.TemporaryDirectory() as workdir:
        for file, spheres in cases:
            mesh = meshes / file
            if not mesh.is_file():
                sys.exit(f"{mesh} missing: run tools/fetch_meshes.py --dir {meshes}")
            output = pathlib.Path(workdir) / "approximation.json"
            decimation, decimation_seconds = approximate_and_measure(tool, mesh, spheres, ["--refine", "0"], output)
            fitted, fitted_seconds = approximate_and_measure(tool, mesh, spheres, [], output)
            above = [key for key in FIGURES if fitted[key] > decimation[key]]
            print(f"{file:<24} {spheres:>7}  {decimation['hausdorff']:>13.3f} {decimation['m12']:>6.3f} "
                  f"{decimation['m21']:>6.3f} {decimation_seconds:>5.1f}  {fitted['hausdorff']:>10.3f} "
                  f"{fitted['m12']:>6.3f} {fitted['m21']:>6.3f} {fitted_seconds:>5.1f}"
                  + (f"  WORSE: {', '.join(above)}" if above else ""), flush=True)
            worse += [(file, above)] if above else []
    print(f"{len(cases) - len(worse)} of {len(cases)} no worse than --refine 0")
    return 1 if worse else 0


if __name__ == "__main__":
    sys.exit(main())
