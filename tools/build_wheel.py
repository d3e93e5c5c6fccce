"""Makes the self-contained wheel of a built native module: packs it (PEP 427), then has
`auditwheel repair` copy in the shared libraries it needs that the manylinux policy does not
allow, and tag the wheel with the lowest policy it meets. No network is needed.

    python3 tools/build_wheel.py MODULE.so --version 0.1.0 --python-tag cp311 \
        --auditwheel VENV/bin/python --output-dir build/wheels

Prints the repaired wheel's path. Earlier wheels of the same version and tag in the output folder
are replaced; nothing lands there unless packing and repair both succeeded.
"""
import argparse
import base64
import hashlib
import os
import pathlib
import re
import subprocess
import tempfile
import zipfile

DISTRIBUTION = "spheremesh"
SUMMARY = "Sphere-mesh shape approximation and skinning (the native engine of the Sphere Meshes add-on)"


def record_line(name, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return f"{name},sha256={digest},{len(data)}"


def wheel_files(module, version, tag):
    """(name in the wheel, bytes) of every file, RECORD last."""
    dist_info = f"{DISTRIBUTION}-{version}.dist-info"
    files = [
        (module.name, module.read_bytes()),
        (f"{dist_info}/METADATA", (
            f"Metadata-Version: 2.1\nName: {DISTRIBUTION}\nVersion: {version}\n"
            f"Summary: {SUMMARY}\nLicense: GPL-3.0-or-later\nRequires-Dist: numpy\n").encode()),
        (f"{dist_info}/WHEEL", (
            f"Wheel-Version: 1.0\nGenerator: spheremesh build_wheel.py\nRoot-Is-Purelib: false\n"
            f"Tag: {tag}\n").encode()),
    ]
    record = "\n".join([record_line(name, data) for name, data in files] + [f"{dist_info}/RECORD,,", ""])
    return files + [(f"{dist_info}/RECORD", record.encode())]


def pack(module, version, tag, folder):
    path = folder / f"{DISTRIBUTION}-{version}-{tag}.whl"
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as wheel:
        for name, data in wheel_files(module, version, tag):
            wheel.writestr(name, data)
    return path


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("module", type=pathlib.Path)
    parser.add_argument("--version", required=True)
    parser.add_argument("--python-tag", required=True, help="cp311, cp313, ...")
    parser.add_argument("--auditwheel", required=True, help="a Python that has auditwheel installed")
    parser.add_argument("--output-dir", type=pathlib.Path, required=True)
    args = parser.parse_args()
    suffix = f".cpython-{args.python_tag[2:]}-x86_64-linux-gnu.so"
    if not args.module.name.endswith(suffix) or not re.fullmatch(r"\d+(\.\d+)*", args.version):
        parser.error(f"{args.module.name} is not a {args.python_tag} module, or {args.version} is not a version")
    tag = f"{args.python_tag}-{args.python_tag}-linux_x86_64"
    with tempfile.TemporaryDirectory() as scratch:
        scratch = pathlib.Path(scratch)
        raw = pack(args.module, args.version, tag, scratch)
        repaired = scratch / "repaired"
        # auditwheel runs the patchelf found on PATH: the venv's own, from PyPI.
        venv_bin = str(pathlib.Path(args.auditwheel).parent)
        environment = dict(os.environ, PATH=venv_bin + os.pathsep + os.environ.get("PATH", ""))
        subprocess.run([args.auditwheel, "-m", "auditwheel", "repair", "--wheel-dir", str(repaired), str(raw)],
                       check=True, stdout=subprocess.DEVNULL, env=environment)
        (wheel,) = repaired.glob("*.whl")
        if "manylinux" not in wheel.name:
            raise SystemExit(f"build_wheel: auditwheel gave {wheel.name}, which names no manylinux policy")
        args.output_dir.mkdir(parents=True, exist_ok=True)
        for older in args.output_dir.glob(f"{DISTRIBUTION}-{args.version}-{args.python_tag}-{args.python_tag}-*.whl"):
            older.unlink()
        target = args.output_dir / wheel.name
        partial = target.with_suffix(".partial")
        partial.write_bytes(wheel.read_bytes())
        os.replace(partial, target)
    print(target)


if __name__ == "__main__":
    main()
