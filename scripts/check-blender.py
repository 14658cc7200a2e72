"""Imports a replay.glb into Blender and writes, as JSON, what tests/python/test_replay.py checks of it
(docs/replay.md §4): the frame range of the animations, and at the given frames every animated object's world
translation and scale and each shape-keyed mesh's key values and deformed world vertices.

    blender --background --factory-startup --python scripts/check-blender.py -- REPLAY_GLB OUT_JSON FRAME...

The scene is set to the replay's 25 frames per second before the import, so a key at t s lands on frame 25 t."""
import json
import sys
import warnings

import numpy

# Debian 12's Blender 3.4 glTF importer still uses numpy.bool, which its numpy (1.24) no longer has
with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    if not hasattr(numpy, "bool"):
        numpy.bool = bool

import bpy  # noqa: E402 (Blender's own module, after the numpy alias its importer needs)

FPS = 25


def world_vertices(obj, depsgraph):
    evaluated = obj.evaluated_get(depsgraph)
    mesh = evaluated.to_mesh()
    vertices = [list(evaluated.matrix_world @ v.co) for v in mesh.vertices]
    evaluated.to_mesh_clear()
    return vertices


def main(glb, out, frames):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.fps, scene.render.fps_base = FPS, 1.0
    bpy.ops.import_scene.gltf(filepath=glb)
    ranges = [a.frame_range[:] for a in bpy.data.actions]
    animated = [o for o in bpy.data.objects if o.animation_data and o.animation_data.action]
    keyed = [o for o in bpy.data.objects if o.type == "MESH" and o.data.shape_keys]
    report = {
        "frame_range": [min(r[0] for r in ranges), max(r[1] for r in ranges)],
        "objects": {o.name: {} for o in animated},
        "shape_keys": {o.name: {"count": len(o.data.shape_keys.key_blocks) - 1,
                                "animated": bool(o.data.shape_keys.animation_data
                                                 and o.data.shape_keys.animation_data.action),
                                "frames": {}} for o in keyed},
    }
    for f in frames:
        scene.frame_set(f)
        depsgraph = bpy.context.evaluated_depsgraph_get()
        for o in animated:
            m = o.matrix_world
            report["objects"][o.name][f] = {"translation": list(m.translation), "scale": list(m.to_scale())}
        for o in keyed:
            blocks = o.data.shape_keys.key_blocks[1:]
            report["shape_keys"][o.name]["frames"][f] = {"values": [k.value for k in blocks],
                                                         "vertices": world_vertices(o, depsgraph)}
    with open(out, "w") as file:
        json.dump(report, file)


args = sys.argv[sys.argv.index("--") + 1:]
main(args[0], args[1], [int(f) for f in args[2:]])
