# Blender (3.4, headless): imports a curls OBJ that peel exported, lights it
# from the side its vn point to and renders a small Cycles picture of it on
# a transparent film, as a right-handed tool reads the file; then prints
# "curls: N pixels, M black" (N the pixels the curls cover, M those darker
# than 0.05 in every channel: faces whose winding disagrees with their vn
# render black in Cycles).
#   blender -b --factory-startup --python tests/blender/curls.py -- CURLS.obj OUT.png
# (tests/e2e/exports.sh)
import sys

import bpy
from mathutils import Vector

obj_path, out_path = sys.argv[sys.argv.index("--") + 1:][:2]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.wm.obj_import(filepath=obj_path)
ob = bpy.context.selected_objects[0]
me = ob.data
me.calc_normals_split()
# the paint's side: the mean of the file's normals, in the scene's axes
n = Vector((0, 0, 0))
for loop in me.loops:
    n += loop.normal
# round a closed or a round thing (the vase's) they cancel: Blender's front view
n = (ob.matrix_world.to_3x3() @ n).normalized() if n.length > 0.2 * len(me.loops) else Vector((0, -1, 0))
corners = [ob.matrix_world @ Vector(c) for c in ob.bound_box]
centre = sum(corners, Vector((0, 0, 0))) / 8
size = max((a - b).length for a in corners for b in corners)

mat = bpy.data.materials.new("paint")
mat.use_nodes = True
mat.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = (0.8, 0.8, 0.8, 1)
me.materials.append(mat)

scene = bpy.context.scene
cam = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
scene.collection.objects.link(cam)
cam.location = centre + n * 1.5 * size
cam.rotation_euler = (centre - cam.location).to_track_quat("-Z", "Y").to_euler()
cam.data.lens = 40
scene.camera = cam
sun = bpy.data.objects.new("sun", bpy.data.lights.new("sun", "SUN"))
scene.collection.objects.link(sun)
sun.rotation_euler = (-n).to_track_quat("-Z", "Y").to_euler()
sun.data.energy = 3
scene.world = bpy.data.worlds.new("world")
scene.world.color = (0, 0, 0)

scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = 8
scene.cycles.use_denoising = False
scene.render.film_transparent = True
# 256: the wall's few, thin peels (a tenth of it) cover some 90 pixels at 128
scene.render.resolution_x = scene.render.resolution_y = 256
scene.render.resolution_percentage = 100
scene.render.image_settings.file_format = "PNG"
scene.render.image_settings.color_mode = "RGBA"
scene.render.filepath = out_path
bpy.ops.render.render(write_still=True)

img = bpy.data.images.load(out_path)
px = img.pixels[:]
covered = black = 0
for i in range(0, len(px), 4):
    if px[i + 3] > 0.5:
        covered += 1
        black += max(px[i:i + 3]) < 0.05
print("curls: %d pixels, %d black" % (covered, black))
