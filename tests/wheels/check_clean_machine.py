"""The wheel alone, on a machine that has none of the build's libraries (a Debian minbase root
with python3 and python3-numpy): install it, import `_spheremesh`, approximate the bundled
elephant, and find every shared library that this loaded (beyond what Python and NumPy had
loaded before) either in the wheel or in the C runtime that manylinux allows.

    python3 check_clean_machine.py WHEEL_DIR PYTHON_TAG ELEPHANT.off      (PYTHON_TAG: cp311, cp313)
"""
import pathlib
import sys
import tempfile
import zipfile

import numpy as np

# What manylinux lets a wheel take from the system (the rest must come with the wheel).
SYSTEM_LIBRARIES = ("libc.so", "libm.so", "libgcc_s.so", "libpthread.so", "libdl.so", "librt.so",
                    "ld-linux-x86-64.so", "libstdc++.so", "libz.so", "libexpat.so", "libbz2.so",
                    "liblzma.so", "libffi.so", "libmpdec.so", "libcrypto.so", "libssl.so")


def read_off(path):
    words = pathlib.Path(path).read_text().split()
    assert words[0] == "OFF", path
    vertex_count, face_count = int(words[1]), int(words[2])
    vertices = np.array(words[4:4 + 3 * vertex_count], dtype=np.float64).reshape(-1, 3)
    faces = np.array(words[4 + 3 * vertex_count:], dtype=np.int64).reshape(face_count, 4)
    assert (faces[:, 0] == 3).all(), "a triangle mesh"
    return vertices, faces[:, 1:].astype(np.int32)


def loaded_libraries():
    maps = pathlib.Path("/proc/self/maps").read_text().splitlines()
    return {line.split()[-1] for line in maps if ".so" in line.split()[-1]}


def main(wheel_dir, python_tag, elephant):
    (wheel,) = pathlib.Path(wheel_dir).glob(f"spheremesh-*-{python_tag}-{python_tag}-manylinux*.whl")
    with tempfile.TemporaryDirectory() as site:
        with zipfile.ZipFile(wheel) as archive:
            archive.extractall(site)
        sys.path.insert(0, site)
        before = loaded_libraries()
        import _spheremesh

        assert pathlib.Path(_spheremesh.__file__).parent == pathlib.Path(site), _spheremesh.__file__
        vertices, triangles = read_off(elephant)
        level = _spheremesh.Hierarchy(vertices, triangles, sigma=1.0).level(45, refine=8)
        spheres = np.asarray(level.spheres)
        low, high = vertices.min(axis=0), vertices.max(axis=0)
        diagonal = np.linalg.norm(high - low)
        assert spheres.shape == (45, 4), spheres.shape
        assert np.isfinite(spheres).all() and (spheres[:, 3] >= 0).all() and (spheres[:, 3] < diagonal).all()
        assert ((spheres[:, :3] > low - 0.1 * diagonal) & (spheres[:, :3] < high + 0.1 * diagonal)).all()
        assert len(level.edges) + len(level.triangles) > 0
        foreign = sorted(path for path in loaded_libraries() - before
                         if not path.startswith(site) and not pathlib.Path(path).name.startswith(SYSTEM_LIBRARIES))
        assert not foreign, f"libraries from outside the wheel: {foreign}"
        print(f"check_clean_machine: {pathlib.Path(wheel).name} on Python {sys.version.split()[0]}, NumPy "
              f"{np.__version__}: 45 spheres, {len(level.edges)} edges, {len(level.triangles)} triangles; OK")


if __name__ == "__main__":
    main(*sys.argv[1:])
