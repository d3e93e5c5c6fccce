"""Every wheel in the folder is tagged with the manylinux policy that `auditwheel show` finds it
consistent with, and needs no shared library outside that policy.

    check_policy.py AUDITWHEEL_PYTHON WHEEL_DIR VERSION
"""
import os
import pathlib
import re
import subprocess
import sys

EXPECTED_PYTHON_TAGS = {"cp311", "cp313"}  # Blender 4.2-5.0 and 5.1+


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
        assert wheel.name.endswith(f"-{policy.group(1)}.whl"), f"{wheel.name} is not tagged {policy.group(1)}"
        assert "external shared libraries" not in text, f"{wheel.name} needs libraries it does not bundle:\n{shown}"
        print(f"check_policy: {wheel.name}: {policy.group(1)}")


if __name__ == "__main__":
    main(*sys.argv[1:])
