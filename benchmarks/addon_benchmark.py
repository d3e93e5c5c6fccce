"""Wall time of the add-on's main operations on a real mesh, in `blender -b` (figures, not a test).

    BLENDER_USER_SCRIPTS=$PWD/build/blender blender -b --factory-startup --addons sphere_meshes \
        --python benchmarks/addon_benchmark.py -- [--mesh bunny00.off] [--spheres 50] [--level 80]

Goals (issue 5): approximate + build_rig under 5 s for bunny00.off (37,706 vertices) at 50
spheres; a level switch (refit + display + rig at the new level) under 1 s. The mesh comes from
the cache of tools/fetch_meshes.py.
"""
import argparse
import pathlib
import sys
import time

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


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--mesh", default="bunny00.off", help="file in the mesh cache, or a path")
    parser.add_argument("--spheres", type=int, default=50)
    parser.add_argument("--level", type=int, default=80, help="level to switch to")
    arguments = parser.parse_args(sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else [])
    path = pathlib.Path(arguments.mesh)
    path = path if path.exists() else blender_scene.MESH_CACHE / arguments.mesh
    blender_scene.require_addon()
    blender_scene.empty_scene()
    mesh = blender_scene.load_mesh(path)
    print(f"addon_benchmark: {path.name}, {len(mesh.data.vertices):,} vertices, "
          f"{len(mesh.data.polygons):,} faces, {arguments.spheres} spheres")
    ops = bpy.ops.sphere_meshes
    approximate = timed("approximate", ops.approximate, spheres=arguments.spheres)
    rig = timed("build_rig (first: factors solver)", ops.build_rig)
    handle = blender_scene.sphere_handles(mesh)[0]
    handle.location.z += 0.05
    switch = timed(f"set_level {arguments.spheres} -> {arguments.level}", ops.set_level, spheres=arguments.level)
    back = timed(f"set_level {arguments.level} -> {arguments.spheres}", ops.set_level, spheres=arguments.spheres)
    print(f"  approximate + build_rig            {approximate + rig:7.3f} s  (goal < 5 s)")
    print(f"  level switch (worst of two)        {max(switch, back):7.3f} s  (goal < 1 s)")


main()
