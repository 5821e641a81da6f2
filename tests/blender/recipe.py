# The Blender recipe of docs/simulator.md ("In Blender"), step by step as
# its menus do it, headless (Blender 3.4):
#   blender -b --factory-startup --python tests/blender/recipe.py -- DIR/NAME_SURFACE W H OUT.png
# imports DIR/NAME_SURFACE_curls.obj, lays a plane of W x H (metres) under
# it with the mask and the normal map, renders a small Cycles picture into
# OUT.png and prints "curls over the base: K of N vertices, mirrored M, in
# front F" (the curls' vertices whose place on the plane the mask shows as
# base, as it does under a curl; M with the plane's u mirrored; F those on
# the paint's side of the plane, towards the camera).
import math
import sys

import bpy

args = sys.argv[sys.argv.index("--") + 1:]
prefix, W, H, out_path = args[0], float(args[1]), float(args[2]), args[3]
bpy.ops.wm.read_factory_settings(use_empty=True)

# 1. File > Import > Wavefront (.obj): the curls, the importer's defaults (Forward -Z, Up Y)
bpy.ops.wm.obj_import(filepath=prefix + "_curls.obj")
curls = bpy.context.selected_objects[0]
# 2. Add > Mesh > Plane; Location (W/2, 0, H/2), Rotation X 90, Scale (W/2, H/2, 1):
#    the surface, its paint towards -Y (the Front view)
bpy.ops.mesh.primitive_plane_add(size=2, location=(W / 2, 0, H / 2), rotation=(math.radians(90), 0, 0))
plane = bpy.context.active_object
plane.scale = (W / 2, H / 2, 1)


def image(path):
    node = nodes.new("ShaderNodeTexImage")
    node.image = bpy.data.images.load(path)
    node.image.colorspace_settings.name = "Non-Color"
    return node


# 3. the plane's material: Base Color mixes wood (0) and paint (1) by the
#    mask, Non-Color; the normal map, Non-Color, through a Normal Map node
mat = bpy.data.materials.new("surface")
mat.use_nodes = True
nodes, links = mat.node_tree.nodes, mat.node_tree.links
bsdf = nodes["Principled BSDF"]
mask = image(prefix + "_mask.png")
mix = nodes.new("ShaderNodeMixRGB")
mix.inputs[1].default_value = (0.35, 0.22, 0.12, 1)
mix.inputs[2].default_value = (0.15, 0.4, 0.2, 1)
links.new(mask.outputs["Color"], mix.inputs["Fac"])
links.new(mix.outputs["Color"], bsdf.inputs["Base Color"])
normal_map = nodes.new("ShaderNodeNormalMap")
links.new(image(prefix + "_normal.png").outputs["Color"], normal_map.inputs["Color"])
links.new(normal_map.outputs["Normal"], bsdf.inputs["Normal"])
plane.data.materials.append(mat)
# 4. the curls' material: the paint's colour
paint = bpy.data.materials.new("paint")
paint.use_nodes = True
paint.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = (0.15, 0.4, 0.2, 1)
curls.data.materials.append(paint)

# where the curls stand on the plane: u = x / W, v = z / H
img = mask.image
px, w, h = img.pixels[:], img.size[0], img.size[1]


def base_at(u, v):
    i, j = min(w - 1, max(0, int(u * w))), min(h - 1, max(0, int(v * h)))
    return px[4 * (j * w + i)] < 0.5


n = over = mirrored = front = 0
for vert in curls.data.vertices:
    p = curls.matrix_world @ vert.co
    n += 1
    over += base_at(p.x / W, p.z / H)
    mirrored += base_at(1 - p.x / W, p.z / H)
    front += p.y <= 0
print("curls over the base: %d of %d vertices, mirrored %d, in front %d" % (over, n, mirrored, front))

# a camera in front, a sun from the upper left, a small Cycles picture
scene = bpy.context.scene
cam = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
scene.collection.objects.link(cam)
cam.location = (W / 2, -2.2 * max(W, H), H / 2)
cam.rotation_euler = (math.radians(90), 0, 0)
scene.camera = cam
sun = bpy.data.objects.new("sun", bpy.data.lights.new("sun", "SUN"))
scene.collection.objects.link(sun)
sun.rotation_euler = (math.radians(60), 0, math.radians(-30))
sun.data.energy = 4
scene.world = bpy.data.worlds.new("world")
scene.world.color = (0.2, 0.2, 0.2)
scene.render.engine = "CYCLES"
scene.cycles.samples = 16
scene.cycles.use_denoising = False
scene.render.resolution_x, scene.render.resolution_y = 240, 180
scene.render.resolution_percentage = 100
scene.render.filepath = out_path
bpy.ops.render.render(write_still=True)
