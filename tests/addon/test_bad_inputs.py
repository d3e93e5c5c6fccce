"""Bad inputs give reports (RuntimeError in a script), change nothing and never crash Blender."""
import os
import pathlib
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).parent))
import blender_scene  # noqa: E402
import bpy  # noqa: E402

blender_scene.require_addon()
blender_scene.empty_scene()


def fails(operator, expected_words, **arguments):
    """Runs `operator`, asserting it raises RuntimeError mentioning expected_words and leaves
    the objects as they were."""
    objects_before = sorted(obj.name for obj in bpy.data.objects)
    try:
        operator(**arguments)
    except RuntimeError as error:
        message = str(error).lower()
        assert all(word in message for word in expected_words), (expected_words, message)
    else:
        raise AssertionError(f"{operator.idname()} {arguments} did not fail")
    assert sorted(obj.name for obj in bpy.data.objects) == objects_before


ops = bpy.ops.sphere_meshes

# No active object at all.
bpy.context.view_layer.objects.active = None
fails(ops.approximate, ["select a mesh"], spheres=10)
fails(ops.build_rig, ["mesh"])
fails(ops.set_level, ["mesh"], spheres=10)

# An active object that is not a mesh.
camera = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
bpy.context.scene.collection.objects.link(camera)
blender_scene.make_active(camera)
fails(ops.approximate, ["camera", "not a mesh"], spheres=10)

# Empty meshes: nothing at all, or points and edges without faces.
blender_scene.add_mesh_object("Empty", [], [])
fails(ops.approximate, ["no faces"], spheres=10)
wire = bpy.data.meshes.new("Wire")
wire.from_pydata([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 1), (1, 2)], [])
wire_object = bpy.data.objects.new("Wire", wire)
bpy.context.scene.collection.objects.link(wire_object)
blender_scene.make_active(wire_object)
fails(ops.approximate, ["no faces"], spheres=2)

# Meshes the engine refuses: its ValueError becomes the report.
blender_scene.add_mesh_object("NotANumber", [(0, 0, 0), (1, 0, 0), (float("nan"), 1, 0)], [(0, 1, 2)])
fails(ops.approximate, ["nan"], spheres=1)
blender_scene.add_mesh_object("Collapsed", [(0, 0, 0)] * 3, [(0, 1, 2)])
fails(ops.approximate, ["degenerate"], spheres=1)
# An object scaled to zero along an axis shows no volume: the world-space mesh is flat.
flat = blender_scene.add_mesh_object("Flat", [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)],
                                     [(0, 1, 2), (0, 3, 1), (0, 2, 3), (1, 3, 2)])
flat.scale = (1.0, 0.0, 1.0)
bpy.context.view_layer.update()
fails(ops.approximate, ["'flat' is scaled to zero along an axis"], spheres=2)

# More spheres than vertices; then levels outside the hierarchy, and no session yet.
bpy.ops.mesh.primitive_ico_sphere_add(subdivisions=2)
ico = bpy.context.active_object
fails(ops.approximate, ["42 vertices"], spheres=43)
fails(ops.build_rig, ["compute"])
fails(ops.set_level, ["compute"], spheres=10)
fails(ops.export, ["rig"], filepath="/tmp/never.glb", file_format="GLTF")
assert ops.approximate(spheres=10) == {"FINISHED"}
settings = ico.sphere_meshes
fails(ops.set_level, ["not 43"], spheres=43)
assert settings.current_level == 10
fails(ops.export, ["build rig"], filepath="/tmp/never.glb", file_format="GLTF")
fails(ops.remove_rig, ["no rig"])
assert ops.build_rig() == {"FINISHED"}
fails(ops.export, ["could not export"], filepath="/nonexistent-folder/rig.fbx", file_format="FBX")
# A folder is no file name: nothing may land as FOLDER/.glb.
with tempfile.TemporaryDirectory() as folder:
    fails(ops.export, ["is a folder"], filepath=folder, file_format="GLTF")
    fails(ops.export, ["is a folder"], filepath=folder + "/", file_format="FBX")
    assert not os.listdir(folder), os.listdir(folder)
    # The file cannot be put in place (a folder holds its name): the exporter's output is removed.
    os.mkdir(os.path.join(folder, "rig.glb"))
    fails(ops.export, [f"could not export 'icosphere' to {folder}/rig.glb: is a directory".lower()],
          filepath=os.path.join(folder, "rig"), file_format="GLTF")
    assert os.listdir(folder) == ["rig.glb"] and not os.listdir(os.path.join(folder, "rig.glb"))
# A folder nobody may write in (procfs refuses even root, here and in the Debian 13 root): an
# error, and nothing written.
fails(ops.export, ["could not export 'icosphere' to /proc/rig.fbx: no such file or directory"],
      filepath="/proc/rig.fbx", file_format="FBX")
assert not os.path.exists("/proc/rig.fbx")

# Out-of-range values are refused with their range, never clamped: scripts assign them as they are.
fails(ops.approximate, ["spheres = 0 is out of range: it must be 1 or more"], spheres=0)
fails(ops.approximate, ["sigma = -1 is out of range: it must be 0 or more"], spheres=10, sigma=-1.0)
fails(ops.approximate, ["enrichment = 1.5 is out of range: it must be from 0 to 1"], spheres=10, enrichment=1.5)
for name, value, message in (("max_influences", 0, "max_influences = 0 is out of range: it must be from 1 to 16"),
                             ("boundary_resolution", 4, "boundary_resolution = 4 is out of range: it must be from 8 to 256")):
    setattr(settings, name, value)
    assert getattr(settings, name) == value, f"{name} was clamped"
    fails(ops.build_rig, [message])
    fails(ops.set_level, [message], spheres=10)
    settings.property_unset(name)
settings.spheres, settings.sigma = 0, -1.0
assert (settings.spheres, settings.sigma) == (0, -1.0), "the settings were clamped"
settings.property_unset("spheres")
settings.property_unset("sigma")

# Edit mode is not a state to build objects in.
bpy.ops.object.mode_set(mode="EDIT")
fails(ops.approximate, ["object mode"], spheres=10)
bpy.ops.object.mode_set(mode="OBJECT")
print("test_bad_inputs: OK")
