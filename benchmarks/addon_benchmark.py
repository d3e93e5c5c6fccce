"""Wall time of the add-on's main operations on real meshes, in `blender -b` (figures, not a test).

    BLENDER_USER_SCRIPTS=$PWD/build/blender blender -b --factory-startup --addons sphere_meshes \
        --python benchmarks/addon_benchmark.py -- [--mesh bunny00.off --spheres 50 --level 80]

With the add-on's defaults (Fit to Mesh off; --fit turns it on). Without --mesh, two cases:
bunny00.off (37,706 vertices) at 50 spheres, goals approximate + build_rig under 2 s and a level
switch (refit + display + rig at the new level) under 0.5 s; and a real scan, the Stanford dragon
"res2" (Stanford 3D Scanning Repository; 100,250 vertices, holes and several parts) at 100
spheres. The meshes come from the cache of tools/fetch_meshes.py (the dragon with --dragon).
"""
import argparse
import pathlib
import sys
import time

import numpy as np

REPOSITORY = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPOSITORY / "tests" / "addon"))
import blender_scene  # noqa: E402
import bpy  # noqa: E402


def timed(label, operator, **arguments):
    start = time.perf_counter()
    result = operator(**arguments)
    elapsed = time.perf_counter() - start
    assert result == {"FINISHED"}, (label, result)
    print(f"  {label:<34} {elapsed:7.3f} s")
    return elapsed


def read_ascii_ply(path):
    """(vertices, triangles) of an ASCII PLY of x y z vertices and triangle faces (the dragon's)."""
    with open(path) as f:
        counts = {}
        for line in f:
            words = line.split()
            if words[:1] == ["element"]:
                counts[words[1]] = int(words[2])
            if words[:1] == ["end_header"]:
                break
        vertices = np.loadtxt(f, max_rows=counts["vertex"], usecols=(0, 1, 2))
        faces = np.loadtxt(f, max_rows=counts["face"], dtype=np.int64)
    if faces.ndim != 2 or not (faces[:, 0] == 3).all():
        raise ValueError(f"{path}: faces other than triangles")
    return vertices, faces[:, 1:].tolist()


def load(path):
    if path.suffix == ".ply":
        vertices, faces = read_ascii_ply(path)
        return blender_scene.add_mesh_object(path.stem, vertices, faces)
    return blender_scene.load_mesh(path)


def run_case(mesh_name, spheres, level, goals, fit):
    path = pathlib.Path(mesh_name)
    path = path if path.exists() else blender_scene.MESH_CACHE / mesh_name
    if not path.exists():
        print(f"addon_benchmark: {path} missing (tools/fetch_meshes.py)")
        return
    blender_scene.empty_scene()
    mesh = load(path)
    mesh.sphere_meshes.fit_to_mesh = fit
    print(f"addon_benchmark: {path.name}, {len(mesh.data.vertices):,} vertices, "
          f"{len(mesh.data.polygons):,} faces, {spheres} spheres, Fit to Mesh {'on' if fit else 'off'}")
    ops = bpy.ops.sphere_meshes
    approximate = timed("approximate", ops.approximate, spheres=spheres)
    rig = timed("build_rig (first: factors solver)", ops.build_rig)
    handle = blender_scene.sphere_handles(mesh)[0]
    handle.location.z += 0.05
    switch = timed(f"set_level {spheres} -> {level}", ops.set_level, spheres=level)
    back = timed(f"set_level {level} -> {spheres}", ops.set_level, spheres=spheres)
    rig_goal, switch_goal = goals
    print(f"  approximate + build_rig            {approximate + rig:7.3f} s" + (f"  (goal < {rig_goal} s)" if rig_goal else ""))
    print(f"  level switch (worst of two)        {max(switch, back):7.3f} s" + (f"  (goal < {switch_goal} s)" if switch_goal else ""))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--mesh", help="file in the mesh cache, or a path (.off, or an ASCII .ply)")
    parser.add_argument("--spheres", type=int, default=50)
    parser.add_argument("--level", type=int, default=80, help="level to switch to")
    parser.add_argument("--fit", action="store_true", help="turn Fit to Mesh on")
    arguments = parser.parse_args(sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else [])
    blender_scene.require_addon()
    if arguments.mesh:
        run_case(arguments.mesh, arguments.spheres, arguments.level, (None, None), arguments.fit)
        return
    run_case("bunny00.off", 50, 80, (2, 0.5), arguments.fit)
    run_case("dragon_vrip_res2.ply", 100, 150, (None, None), arguments.fit)


main()
