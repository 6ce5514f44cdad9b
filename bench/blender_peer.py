# Blender's side of bench/blender_peer.sh: imports a glTF city, then renders each camera of a list with
# Cycles (1 sample, no bounces, depth and object-index passes) and prints one line per frame:
#   import S           the glTF import, seconds
#   frame K S          frame K's render and write, seconds
# Run as: blender -b --factory-startup -P blender_peer.py -- CITY.glb CAMERAS.txt OUT_DIR SIZE THREADS
# CAMERAS.txt holds one camera a line: eye x y z, look-at x y z, horizontal field of view in degrees, in
# MAPSim's world frame (z up), which is Blender's after its glTF import (file (x, y, z) -> (x, -z, y)).
import math
import sys
import time

import bpy
import numpy
from mathutils import Vector

# Debian 12's Blender 3.4 glTF importer still names numpy.bool, which its numpy 1.24 removed.
if not hasattr(numpy, "bool"):
    numpy.bool = bool

city, cameras_file, out_dir, size, threads = sys.argv[sys.argv.index("--") + 1:]
size, threads = int(size), int(threads)

bpy.ops.wm.read_factory_settings(use_empty=True)
start = time.perf_counter()
bpy.ops.import_scene.gltf(filepath=city)
print(f"import {time.perf_counter() - start:.3f}", flush=True)

scene = bpy.context.scene
scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = 1
scene.cycles.use_denoising = False
scene.cycles.use_adaptive_sampling = False
for bounces in ("max_bounces", "diffuse_bounces", "glossy_bounces", "transmission_bounces",
                "volume_bounces", "transparent_max_bounces"):
    setattr(scene.cycles, bounces, 0)
scene.render.threads_mode = "FIXED"
scene.render.threads = threads
scene.render.resolution_x = scene.render.resolution_y = size
scene.render.resolution_percentage = 100
# The BVH is built once and kept between frames, as MAPSim builds its own once per scene.
scene.render.use_persistent_data = True
view_layer = scene.view_layers[0]
view_layer.use_pass_z = True
view_layer.use_pass_object_index = True
for index, obj in enumerate(o for o in scene.objects if o.type == "MESH"):
    obj.pass_index = index + 1
scene.render.image_settings.file_format = "OPEN_EXR_MULTILAYER"
scene.render.image_settings.color_depth = "32"

camera_data = bpy.data.cameras.new("peer")
camera_data.sensor_fit = "HORIZONTAL"
camera_data.clip_start = 0.05
camera_data.clip_end = 10000
camera = bpy.data.objects.new("peer", camera_data)
scene.collection.objects.link(camera)
scene.camera = camera

with open(cameras_file) as f:
    lines = [line.split() for line in f if line.strip()]
for k, values in enumerate(lines):
    ex, ey, ez, lx, ly, lz, fov = map(float, values)
    eye = Vector((ex, ey, ez))
    camera.location = eye
    camera.rotation_mode = "QUATERNION"
    camera.rotation_quaternion = (Vector((lx, ly, lz)) - eye).to_track_quat("-Z", "Y")
    camera_data.angle = math.radians(fov)
    scene.render.filepath = f"{out_dir}/frame{k:03d}.exr"
    start = time.perf_counter()
    bpy.ops.render.render(write_still=True)
    print(f"frame {k} {time.perf_counter() - start:.3f}", flush=True)
