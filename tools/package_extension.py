"""Builds the add-on's two packages from the add-on's sources and the repaired wheels:

- the Blender 4.2+ extension, `sphere_meshes-<version>-linux_x64.zip`: the manifest (its `wheels`
  list filled in), the add-on and the wheels, built and then validated by Blender's own extension
  tool (`blender_ext.py`, what `blender --command extension build` runs);
- the legacy add-on zip for Blender 3.x-4.1, `sphere_meshes-legacy-<version>.zip`: the add-on
  folder with the cp311 wheel's module and bundled libraries unpacked beside it.

    python3.11 tools/package_extension.py --addon addon --manifest blender_manifest.toml \\
        --stubs bindings/_spheremesh.pyi --wheels build/wheels --extension-tool .../blender_ext.py \\
        --output-dir build/extension

Both zips are written under temporary names and renamed when complete.
"""
import argparse
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import tomllib
import zipfile

LEGACY_PYTHON_TAG = "cp311"  # Debian 12's Blender 3.4 and the official 4.1 embed Python 3.11


def manifest_with_wheels(manifest, wheels):
    """The manifest's text with `wheels = [...]` naming `wheels` (paths in the package)."""
    text = manifest.read_text()
    if "wheels" in tomllib.loads(text):
        raise SystemExit(f"package_extension: {manifest} lists wheels already; they are filled in here")
    listed = "".join(f'  "./wheels/{wheel.name}",\n' for wheel in wheels)
    # A top-level key: before the first table, or it would belong to that table.
    head, table, tables = text.partition("\n[")
    return f"{head.rstrip()}\n\nwheels = [\n{listed}]\n{table}{tables}"


def stage_extension(addon, manifest, stubs, wheels, stage):
    shutil.copytree(addon, stage, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    shutil.copy(stubs, stage)
    (stage / "wheels").mkdir()
    for wheel in wheels:
        shutil.copy(wheel, stage / "wheels")
    (stage / "blender_manifest.toml").write_text(manifest_with_wheels(manifest, wheels))


def run_extension_tool(tool, *arguments):
    result = subprocess.run([sys.executable, str(tool), *arguments], capture_output=True, text=True)
    if result.returncode != 0:
        raise SystemExit(f"package_extension: blender_ext.py {arguments[0]} failed:\n{result.stdout}{result.stderr}")


def build_extension(tool, stage, output_dir, scratch):
    built = scratch / "built"
    built.mkdir()
    run_extension_tool(tool, "build", "--source-dir", str(stage), "--output-dir", str(built), "--split-platforms")
    (archive,) = built.glob("*.zip")
    run_extension_tool(tool, "validate", str(archive))
    return publish(archive, output_dir / archive.name)


def build_legacy_zip(addon, stubs, wheels, version, output_dir, scratch):
    (wheel,) = [w for w in wheels if f"-{LEGACY_PYTHON_TAG}-" in w.name]
    archive = scratch / f"sphere_meshes-legacy-{version}.zip"
    with zipfile.ZipFile(archive, "w", zipfile.ZIP_DEFLATED) as legacy, zipfile.ZipFile(wheel) as source:
        for path in sorted(addon.rglob("*.py")):
            legacy.write(path, f"sphere_meshes/{path.relative_to(addon).as_posix()}")
        legacy.write(stubs, f"sphere_meshes/{stubs.name}")
        for member in source.infolist():
            if ".dist-info/" in member.filename:
                continue
            info = zipfile.ZipInfo(f"sphere_meshes/{member.filename}", member.date_time)
            info.external_attr = member.external_attr
            legacy.writestr(info, source.read(member), zipfile.ZIP_DEFLATED)
    return publish(archive, output_dir / archive.name)


def publish(built, target):
    partial = target.with_name(target.name + ".partial")
    shutil.copyfile(built, partial)
    os.replace(partial, target)
    return target


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    for name in ("addon", "manifest", "stubs", "wheels", "extension-tool", "output-dir"):
        parser.add_argument(f"--{name}", type=pathlib.Path, required=True)
    args = parser.parse_args()
    version = tomllib.loads(args.manifest.read_text())["version"]
    wheels = sorted(args.wheels.glob(f"spheremesh-{version}-*manylinux*.whl"))
    if not wheels:
        raise SystemExit(f"package_extension: no spheremesh {version} wheel in {args.wheels}")
    args.output_dir.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as scratch:
        scratch = pathlib.Path(scratch)
        stage = scratch / "sphere_meshes"
        stage_extension(args.addon, args.manifest, args.stubs, wheels, stage)
        print(build_extension(args.extension_tool, stage, args.output_dir, scratch))
        print(build_legacy_zip(args.addon, args.stubs, wheels, version, args.output_dir, scratch))


if __name__ == "__main__":
    main()
