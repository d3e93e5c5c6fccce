"""Runs one headless add-on test in a Blender with the add-on installed as an artist installs it:
- `--extension ZIP` (Blender 4.2+): Blender's own extension machinery installs the zip into a
  fresh user repository, so the package is `bl_ext.<repository>.sphere_meshes` and its native
  module comes from the zip's wheel;
- `--legacy ZIP` (Blender 3.x-4.1): Preferences > Add-ons > Install, then enable.

    PYTHON run_installed.py --extension ZIP TEST.py                      official Blender as a module (bpy)
    python3 run_installed.py --blender BLENDER --legacy ZIP TEST.py       a Blender program

Runs TEST.py as __main__ (which says which Blender, Python and NumPy run it); any failure exits
non-zero. The user resources (preferences, repositories, installed wheels and add-ons) live in a
temporary folder, so nothing of the machine's own Blender set-up is read or changed.
"""
import argparse
import os
import pathlib
import runpy
import subprocess
import sys
import tempfile

REPOSITORY_MODULE = "spheremesh_tests"


def arguments():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else sys.argv[1:]
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    package = parser.add_mutually_exclusive_group(required=True)
    package.add_argument("--extension", type=pathlib.Path, help="the extension zip (Blender 4.2+)")
    package.add_argument("--legacy", type=pathlib.Path, help="the legacy add-on zip (Blender 3.x-4.1)")
    parser.add_argument("--blender", help="a Blender program to start headless (default: import bpy)")
    parser.add_argument("test", type=pathlib.Path)
    return parser.parse_args(argv)


def install_extension(bpy, archive, folder):
    repository = bpy.context.preferences.extensions.repos.new(
        name="Sphere Meshes tests", module=REPOSITORY_MODULE, custom_directory=str(folder / "repository"),
        source="USER")
    result = bpy.ops.extensions.package_install_files(
        filepath=str(archive), repo=repository.module, enable_on_install=True)
    return result, f"bl_ext.{REPOSITORY_MODULE}.sphere_meshes"


def install_legacy(bpy, archive, folder):
    result = bpy.ops.preferences.addon_install(filepath=str(archive))
    if result == {"FINISHED"}:
        result = bpy.ops.preferences.addon_enable(module="sphere_meshes")
    return result, "sphere_meshes"


def start_blender(args, folder):
    """Runs this script again inside `args.blender`, whose user folders are `folder`."""
    package = ["--extension", str(args.extension)] if args.extension else ["--legacy", str(args.legacy)]
    command = [args.blender, "-b", "--factory-startup", "--python-exit-code", "1", "--python", __file__,
               "--", *package, str(args.test)]
    # 4.2+ reads BLENDER_USER_RESOURCES; older ones only the scripts and config folders.
    environment = dict(os.environ, BLENDER_USER_RESOURCES=folder, BLENDER_USER_SCRIPTS=f"{folder}/scripts",
                       BLENDER_USER_CONFIG=f"{folder}/config")
    return subprocess.run(command, env=environment).returncode


def run_test(args, folder):
    import bpy

    install = install_extension if args.extension else install_legacy
    archive = (args.extension or args.legacy).resolve()
    result, package = install(bpy, archive, pathlib.Path(folder))
    module = sys.modules.get(package)
    if result != {"FINISHED"} or module is None or not module.__file__.startswith(folder):
        raise SystemExit(f"run_installed: installing {archive} gave {result}; {package} is not loaded from {folder}")
    sys.argv = [str(args.test)]
    runpy.run_path(str(args.test), run_name="__main__")


def main():
    args = arguments()
    if "bpy" in sys.modules:  # inside a Blender program, started by start_blender()
        run_test(args, os.environ["BLENDER_USER_RESOURCES"])
        return
    with tempfile.TemporaryDirectory(prefix="spheremesh-blender-") as folder:
        if args.blender:
            sys.exit(start_blender(args, folder))
        os.environ["BLENDER_USER_RESOURCES"] = folder  # read by the bpy module when it is imported
        run_test(args, folder)


if __name__ == "__main__":
    main()
