"""The add-on's main job, headless, on the bundled elephant: approximate, rig, pose a sphere,
save the rigged .blend, render the sphere-mesh and the posed result, export glTF.

    BLENDER_USER_SCRIPTS=$PWD/build/blender blender -b --factory-startup --addons sphere_meshes \
        --python-exit-code 1 --python tools/addon_demo.py -- [--out out/demo] [--spheres 45]

Writes into the output folder: elephant_rigged.blend, sphere_mesh.png (spheres, edges,
triangles), surface.png (the interpolated surface), posed.png, elephant.glb.
"""
import argparse
import math
import pathlib
import sys

REPOSITORY = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPOSITORY / "tests" / "addon"))
import blender_scene  # noqa: E402  (the OFF reader and scene helpers the tests use)
import bpy  # noqa: E402
import numpy as np  # noqa: E402
from mathutils import Vector  # noqa: E402


def parse_arguments():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(REPOSITORY / "out" / "demo"), help="output folder")
    parser.add_argument("--spheres", type=int, default=45, help="spheres of the approximation")
    parser.add_argument("--mesh", default=str(blender_scene.BUNDLED_ELEPHANT), help="OFF mesh to rig")
    arguments = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    return parser.parse_args(arguments)


def frame_camera(target):
    """An orthographic camera looking at `target` from its side, a little above."""
    corners = np.array([target.matrix_world @ Vector(corner) for corner in target.bound_box])
    centre = corners.mean(axis=0)
    size = float(np.ptp(corners, axis=0).max())
    camera = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
    camera.data.type = "ORTHO"
    camera.data.ortho_scale = 1.6 * size
    direction = Vector((0.35, -1.0, 0.3)).normalized()
    camera.location = Vector(centre) + 3.0 * size * direction
    camera.rotation_euler = (-direction).to_track_quat("-Z", "Y").to_euler()
    bpy.context.scene.collection.objects.link(camera)
    bpy.context.scene.camera = camera


def render(path, visible, colour_type="MATERIAL"):
    """Renders with Workbench (material colours by default), showing only `visible`."""
    scene = bpy.context.scene
    for obj in scene.objects:
        obj.hide_render = obj not in visible
    scene.render.engine = "BLENDER_WORKBENCH"
    scene.display.shading.light = "STUDIO"
    scene.display.shading.color_type = colour_type
    scene.display.shading.show_cavity = True
    scene.render.resolution_x, scene.render.resolution_y = 960, 720
    scene.render.film_transparent = False
    scene.render.filepath = str(path)
    bpy.ops.render.render(write_still=True)


def main():
    arguments = parse_arguments()
    out = pathlib.Path(arguments.out).resolve()  # Blender wants absolute paths
    out.mkdir(parents=True, exist_ok=True)
    blender_scene.require_addon()
    bpy.context.preferences.filepaths.save_version = 0  # no .blend1 next to the result
    blender_scene.empty_scene()
    elephant = blender_scene.load_mesh(arguments.mesh, name="elephant")
    elephant.rotation_euler.x = math.pi / 2  # the OFF file is Y-up; Blender is Z-up
    bpy.context.view_layer.update()

    bpy.ops.sphere_meshes.approximate(spheres=arguments.spheres, sigma=1.0)
    bpy.ops.sphere_meshes.build_rig()

    # Pose: lift the sphere farthest from the centre (a foot or the trunk's tip) and turn it.
    handles = blender_scene.sphere_handles(elephant)
    centres = np.array([handle.location for handle in handles])
    tip = handles[int(np.linalg.norm(centres - centres.mean(axis=0), axis=1).argmax())]
    size = blender_scene.bounding_box_diagonal(centres)
    lifted = tip.matrix_world.copy()
    lifted.translation.z += 0.25 * size
    tip.matrix_world = lifted
    tip.rotation_euler.x += 0.8
    bpy.context.view_layer.update()

    bpy.ops.wm.save_as_mainfile(filepath=str(out / "elephant_rigged.blend"))
    frame_camera(elephant)
    settings = elephant.sphere_meshes
    render(out / "sphere_mesh.png", list(settings.display.objects))
    settings.boundary_resolution = 96
    settings.show_boundary = True  # the interpolated surface, built when first shown
    surface = [obj for obj in settings.display.objects if obj["sphere_meshes_display"] == "boundary"]
    render(out / "surface.png", surface, colour_type="SINGLE")  # opaque, unlike the viewport's
    render(out / "posed.png", [elephant])
    blender_scene.make_active(elephant)
    bpy.ops.sphere_meshes.export(filepath=str(out / "elephant.glb"), file_format="GLTF")
    print(f"addon_demo: wrote {', '.join(sorted(p.name for p in out.iterdir()))} in {out}")


main()
