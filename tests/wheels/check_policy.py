"""Every wheel in the folder is tagged with the manylinux policy that `auditwheel show` finds it
consistent with, needs no shared library outside that policy, and no newer glibc than official
Blender itself.

    check_policy.py AUDITWHEEL_PYTHON WHEEL_DIR VERSION
"""
import os
import pathlib
import re
import subprocess
import sys

EXPECTED_PYTHON_TAGS = {"cp311", "cp313"}  # Blender 4.2-5.0 and 5.1+
BLENDER_GLIBC = (2, 28)  # what official Linux builds of Blender 4.2+ need themselves


def main(auditwheel_python, wheel_dir, version):
    wheels = sorted(pathlib.Path(wheel_dir).glob(f"spheremesh-{version}-*.whl"))
    tags = {wheel.name.split("-")[2] for wheel in wheels}
    assert tags == EXPECTED_PYTHON_TAGS, f"wheels for {sorted(tags)}, expected {sorted(EXPECTED_PYTHON_TAGS)}"
    venv_bin = str(pathlib.Path(auditwheel_python).parent)
    environment = dict(os.environ, PATH=venv_bin + os.pathsep + os.environ["PATH"])
    for wheel in wheels:
        shown = subprocess.run([auditwheel_python, "-m", "auditwheel", "show", str(wheel)], env=environment,
                               capture_output=True, text=True, check=True).stdout
        text = " ".join(shown.split())
        policy = re.search(r'consistent with the following platform tag: "(manylinux_\d+_\d+_x86_64)"', text)
        assert policy, f"{wheel.name}: no manylinux policy in:\n{shown}"
        platform_tags = wheel.name.removesuffix(".whl").split("-")[-1].split(".")
        assert policy.group(1) in platform_tags, f"{wheel.name} is not tagged {policy.group(1)}"
        glibc = tuple(int(part) for part in policy.group(1).split("_")[1:3])
        assert glibc <= BLENDER_GLIBC, f"{wheel.name} needs glibc {glibc}, more than Blender's {BLENDER_GLIBC}"
        assert "external shared libraries" not in text, f"{wheel.name} needs libraries it does not bundle:\n{shown}"
        print(f"check_policy: {wheel.name}: {policy.group(1)}")


if __name__ == "__main__":
    main(*sys.argv[1:])
