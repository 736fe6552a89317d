# Run by blender_import_test.cpp inside Debian's Blender, headless:
#   blender -b --factory-startup --python blender_check.py -- DIR
# DIR holds take.glb, take.pc2 + take.obj, take.bvh and expected.json (the studio's own
# deformed, posed avatar at some frames, and the head joint's motion). Imports each file with
# Blender's own importers (glTF add-on, OBJ importer + Mesh Cache modifier, BVH add-on),
# evaluates the scene at those frames and writes DIR/result.json with the largest errors.
# Frames: the glTF file is mesh frame = glTF's (+Y up); Blender is +Z up, so a point p of the
# mesh frame is (p.x, -p.z, p.y) in Blender.
import bpy
import json
import math
import os
import sys

from mathutils import Matrix, Vector

out_dir = sys.argv[sys.argv.index("--") + 1]
exp = json.load(open(os.path.join(out_dir, "expected.json")))
Y_UP_TO_BLENDER = Matrix(((1, 0, 0), (0, 0, -1), (0, 1, 0)))


def to_blender(p):
    return Y_UP_TO_BLENDER @ Vector(p)


def empty_scene():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    return bpy.context.scene


def set_time(scene, frame):
    whole = math.floor(frame)
    scene.frame_set(int(whole), subframe=float(frame - whole))


def world_vertices(obj):
    dg = bpy.context.evaluated_depsgraph_get()
    ev = obj.evaluated_get(dg)
    mesh = ev.to_mesh()
    pts = [ev.matrix_world @ v.co for v in mesh.vertices]
    ev.to_mesh_clear()
    return pts


def worst_vertex_error(obj, frames_and_expected, time_of):
    worst = 0.0
    scene = bpy.context.scene
    for f in frames_and_expected:
        set_time(scene, time_of(f))
        got = world_vertices(obj)
        if len(got) != len(f["positions"]):
            return float("inf"), "vertex count %d, expected %d" % (len(got), len(f["positions"]))
        for g, e in zip(got, f["positions"]):
            worst = max(worst, (g - to_blender(e)).length)
    return worst, ""


result = {}

# --- glTF: Blender's importer; weights become shape-key curves, the node's TRS an object action.
scene = empty_scene()
# Shading "SMOOTH": Debian's Blender 3.4 importer's default ("NORMALS") calls np.bool, which
# Debian 12's numpy 1.24 no longer has; the choice only sets polygon smooth flags.
bpy.ops.import_scene.gltf(filepath=os.path.join(out_dir, "take.glb"), import_shading="SMOOTH")
meshes = [o for o in scene.objects if o.type == "MESH"]
fps = scene.render.fps / scene.render.fps_base
keys = meshes[0].data.shape_keys
result["glb_shape_keys"] = len(keys.key_blocks) - 1 if keys else 0
err, why = worst_vertex_error(meshes[0], exp["frames"], lambda f: f["time"] * fps)
result["glb_max_error"] = err
result["glb_note"] = why

# --- PC2 on the rest OBJ through the Mesh Cache modifier (frame i of the cache at scene frame i).
scene = empty_scene()
bpy.ops.wm.obj_import(filepath=os.path.join(out_dir, "take.obj"))
obj = [o for o in scene.objects if o.type == "MESH"][0]
mod = obj.modifiers.new("take", "MESH_CACHE")
mod.cache_format = "PC2"
mod.filepath = os.path.join(out_dir, "take.pc2")
mod.frame_start = 0.0
# The cache holds mesh-frame (+Y up) positions. The OBJ importer turns +Y up into Blender's +Z
# up either on the object (then the cache needs no conversion) or in the vertices (then the
# cache must be turned the same way).
if obj.matrix_world.to_3x3().is_identity:
    mod.forward_axis = "NEG_Z"
    mod.up_axis = "POS_Y"
err, why = worst_vertex_error(obj, exp["frames"], lambda f: f["index"])
result["pc2_max_error"] = err
result["pc2_note"] = why

# --- BVH: the Head joint's rotation and position per frame (frame i at scene frame 1 + i).
# Debian's Blender 3.4 BVH add-on opens files with mode "rU", which Debian 12's Python 3.11
# refuses: its module-level `open` is pointed at one that drops the "U" (what "rU" meant).
import builtins
import io_anim_bvh.import_bvh as import_bvh
import_bvh.open = lambda path, mode="r", *a, **k: builtins.open(path, mode.replace("U", ""), *a, **k)
scene = empty_scene()
bpy.ops.import_anim.bvh(filepath=os.path.join(out_dir, "take.bvh"), axis_forward="-Z", axis_up="Y",
                        rotate_mode="NATIVE", global_scale=1.0, frame_start=1, use_fps_scale=False)
arm = [o for o in scene.objects if o.type == "ARMATURE"][0]
pb = arm.pose.bones["Head"]
worst_deg, worst_pos, largest_turn = 0.0, 0.0, 0.0
for i, j in enumerate(exp["bvh"]):
    scene.frame_set(1 + i)
    pose = arm.matrix_world @ pb.matrix
    rest = arm.matrix_world @ pb.bone.matrix_local
    rel = pose.to_3x3() @ rest.to_3x3().inverted()  # world rotation the joint made from its rest
    want = Y_UP_TO_BLENDER @ Matrix(j["rotation"]) @ Y_UP_TO_BLENDER.transposed()
    diff = (want.transposed() @ rel).to_quaternion()
    worst_deg = max(worst_deg, math.degrees(diff.angle) if diff.angle <= math.pi else 360 - math.degrees(diff.angle))
    worst_pos = max(worst_pos, (pose.translation - to_blender(j["position"])).length)
    largest_turn = max(largest_turn, math.degrees(rel.to_quaternion().angle))
result["bvh_frames"] = len(arm.animation_data.action.fcurves[0].keyframe_points) if arm.animation_data else 0
result["bvh_max_angle_deg"] = worst_deg
result["bvh_max_position_error"] = worst_pos
result["bvh_largest_turn_deg"] = largest_turn  # the head did turn: the check is not vacuous

with open(os.path.join(out_dir, "result.json"), "w") as f:
    json.dump(result, f, indent=1)
print("blender_check:", json.dumps(result))
