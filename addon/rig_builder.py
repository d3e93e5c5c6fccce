"""The skinning rig of one sphere-mesh level, as Blender objects.

An Armature object with a root bone and one deform bone per control primitive, named like
`sphere.003`, `edge.012`, `triangle.007` (primitive order: spheres, wire edges, triangles; the
skinning solver's order); one Empty handle per sphere (drawn as a sphere of its radius) that the
artist moves, rotates and scales; sphere bones copy their handle's transform, edge bones
stretch from one handle to the other, triangle bones sit at their handles' centroid and turn
with them. The mesh gets one vertex group per deform bone and an Armature modifier.
"""
import re

import bpy
import numpy as np

from .display_builder import SOURCE_PROPERTY

SPHERE_PROPERTY = "sphere_meshes_sphere"  # docs/interfaces.md: on each handle, its sphere's index
MODIFIER_NAME = "Sphere Meshes Rig"
ROOT_BONE = "root"
PRIMITIVE_GROUP = re.compile(r"^(sphere|edge|triangle)\.\d+$")


def primitive_names(sphere_count, edge_count, triangle_count):
    """Bone and vertex-group names of the control primitives, in the solver's order."""
    return ([f"sphere.{i:03d}" for i in range(sphere_count)]
            + [f"edge.{i:03d}" for i in range(edge_count)]
            + [f"triangle.{i:03d}" for i in range(triangle_count)])


def remove_rig(source):
    """Deletes the rig of `source` (armature, handles), its modifier and its vertex groups."""
    settings = source.sphere_meshes
    rig = settings.rig
    if rig is not None:
        for handle in list(rig.children):
            bpy.data.objects.remove(handle)
        armature = rig.data
        bpy.data.objects.remove(rig)
        if armature.users == 0:
            bpy.data.armatures.remove(armature)
    for modifier in [m for m in source.modifiers if m.type == "ARMATURE" and m.name == MODIFIER_NAME]:
        source.modifiers.remove(modifier)
    for group in [g for g in source.vertex_groups if PRIMITIVE_GROUP.match(g.name)]:
        source.vertex_groups.remove(group)


def _add_bones(rig, names, spheres, edges, triangles, min_length):
    """Creates the edit bones; returns, per triangle, the X-axis track sign (see _add_constraints)."""
    bones = rig.data.edit_bones
    lowest = spheres[:, :3].min(axis=0)
    centre = 0.5 * (lowest + spheres[:, :3].max(axis=0))
    root = bones.new(ROOT_BONE)
    root.head = (centre[0], centre[1], lowest[2])
    root.tail = (centre[0], centre[1] + min_length * 100.0, lowest[2])

    def add(name, head, tail):
        bone = bones.new(name)
        bone.head = head
        if np.linalg.norm(tail - head) < min_length:
            tail = head + (0.0, min_length, 0.0)  # Blender deletes zero-length bones
        bone.tail = tail
        bone.parent = root
        bone.use_deform = True
        return bone

    centres, radii = spheres[:, :3], spheres[:, 3]
    sphere_count, edge_count = len(spheres), len(edges)
    for i in range(sphere_count):
        # Pointing along +Y with roll 0, the bone's rest frame is the handle's: identity rotation.
        add(names[i], centres[i], centres[i] + (0.0, max(radii[i], min_length), 0.0))
    for e, (i, j) in enumerate(edges):
        add(names[sphere_count + e], centres[i], centres[j])
    track_signs = []
    for t, (a, b, c) in enumerate(triangles):
        centroid = centres[[a, b, c]].mean(axis=0)
        bone = add(names[sphere_count + edge_count + t], centroid, centres[a])
        normal = np.cross(centres[b] - centres[a], centres[c] - centres[a])
        if np.linalg.norm(normal) > 0.0:
            bone.align_roll(normal)
        track_signs.append(1.0 if np.dot(np.array(bone.x_axis), centres[b] - centroid) >= 0.0 else -1.0)
    return track_signs


def _add_constraints(rig, names, handles, edges, triangles, track_signs):
    pose_bones = rig.pose.bones
    sphere_count, edge_count = len(handles), len(edges)
    for i, handle in enumerate(handles):
        pose_bones[names[i]].constraints.new("COPY_TRANSFORMS").target = handle
    for e, (i, j) in enumerate(edges):
        bone = pose_bones[names[sphere_count + e]]
        bone.constraints.new("COPY_LOCATION").target = handles[i]
        stretch = bone.constraints.new("STRETCH_TO")
        stretch.target = handles[j]
        stretch.volume = "NO_VOLUME"
    for t, (a, b, c) in enumerate(triangles):
        bone = pose_bones[names[sphere_count + edge_count + t]]
        # Blending three copies with influences 1, 1/2, 1/3 puts the head at the centroid.
        for corner, influence in ((a, 1.0), (b, 0.5), (c, 1.0 / 3.0)):
            copy = bone.constraints.new("COPY_LOCATION")
            copy.target = handles[corner]
            copy.influence = influence
        bone.constraints.new("DAMPED_TRACK").target = handles[a]
        turn = bone.constraints.new("LOCKED_TRACK")
        turn.target = handles[b]
        turn.lock_axis = "LOCK_Y"
        turn.track_axis = "TRACK_X" if track_signs[t] > 0 else "TRACK_NEGATIVE_X"


def _add_handles(source, rig, spheres, collection, min_length):
    handles = []
    for i, (x, y, z, radius) in enumerate(spheres):
        handle = bpy.data.objects.new(f"{source.name} sphere.{i:03d}", None)
        handle.empty_display_type = "SPHERE"
        handle.empty_display_size = max(radius, min_length)
        handle.parent = rig
        handle.location = (x, y, z)
        handle[SPHERE_PROPERTY] = i
        handle[SOURCE_PROPERTY] = source
        collection.objects.link(handle)
        handles.append(handle)
    return handles


def write_weights(obj, group_names, influence_indices, influence_weights):
    """Adds one vertex group per name and writes the (#V, m) influences (primitive indices into
    group_names, weights; entries with index < 0 or weight <= 0 are skipped). Blender has no
    bulk setter for weights; one VertexGroup.add per entry, sorted by group, measured faster
    than a bmesh pass (which also copies the whole mesh twice)."""
    groups = [obj.vertex_groups.new(name=name) for name in group_names]
    indices = np.asarray(influence_indices, dtype=np.int64)
    weights = np.asarray(influence_weights, dtype=np.float64)
    vertices = np.broadcast_to(np.arange(len(indices))[:, None], indices.shape)
    used = (indices >= 0) & (weights > 0.0)
    indices, vertices, weights = indices[used], vertices[used], weights[used]
    order = np.argsort(indices, kind="stable")
    bounds = np.searchsorted(indices[order], np.arange(len(groups) + 1)).tolist()
    vertex_list, weight_list = vertices[order].tolist(), weights[order].tolist()
    for group, begin, end in zip(groups, bounds[:-1], bounds[1:]):
        add = group.add
        for entry in range(begin, end):
            add((vertex_list[entry],), weight_list[entry], "REPLACE")


def build_rig(source, spheres, edges, triangles, influence_indices, influence_weights):
    """Replaces the rig of `source` with one for the level (spheres (k, 4), edges (e, 2),
    triangles (t, 3), in the mesh's local space) and the solver's (#V, m) influences.
    Must be called in Object mode. Returns the Armature object."""
    spheres = np.asarray(spheres, dtype=np.float64).reshape(-1, 4)
    edges = np.asarray(edges, dtype=np.int64).reshape(-1, 2)
    triangles = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
    remove_rig(source)
    diagonal = np.linalg.norm(np.ptp(spheres[:, :3], axis=0)) if len(spheres) > 1 else 1.0
    min_length = 1e-3 * max(diagonal, spheres[:, 3].max(initial=0.0), 1e-6)
    names = primitive_names(len(spheres), len(edges), len(triangles))

    collection = source.users_collection[0] if source.users_collection else bpy.context.scene.collection
    rig = bpy.data.objects.new(source.name + " Sphere Rig", bpy.data.armatures.new(source.name + " Sphere Rig"))
    rig.matrix_world = source.matrix_world
    rig.data.display_type = "STICK"
    rig.show_in_front = True
    rig[SOURCE_PROPERTY] = source
    collection.objects.link(rig)
    source.sphere_meshes.rig = rig

    view_layer = bpy.context.view_layer
    active = view_layer.objects.active
    view_layer.objects.active = rig
    bpy.ops.object.mode_set(mode="EDIT")
    try:
        track_signs = _add_bones(rig, names, spheres, edges, triangles, min_length)
    finally:
        bpy.ops.object.mode_set(mode="OBJECT")
        view_layer.objects.active = active

    handles = _add_handles(source, rig, spheres, collection, min_length)
    _add_constraints(rig, names, handles, edges, triangles, track_signs)
    write_weights(source, names, influence_indices, influence_weights)
    modifier = source.modifiers.new(MODIFIER_NAME, "ARMATURE")
    modifier.object = rig
    modifier.use_vertex_groups = True
    return rig
