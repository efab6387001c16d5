format: visaccess/object-1
# The mug of PCL's table_scene_mug_stereo_textured.pcd as a cylinder fitted to its points
# (scripts/fit-real-fixtures): outer radius 4.13 cm (the inside of the far wall, seen over the rim, is at
# 3.58 cm: a 5.5 mm wall), 10.0 cm tall. Axis z, centred (pose z = 0.05 puts its base on the
# table). The handle is not modelled: in the scene it stays in the point cloud (world +x side).
# 48 segments with a vertex at angle 0: the side lines at x = +-r and y = +-r lie on the surface.
#
# Priorities: "-z" first (down over the mug, the jaws closing along y, away from the handle),
# then "+x" and "-x" (jaws closing along y), then "+y" and "-y" (jaws closing along x, the +x
# finger passing the handle's roots). The mug is 0.0826 m across: small_parallel's 0.09 m jaws
# clear it by 3.7 mm each side.
id: real_mug
shape:
  cylinder: {radius: 0.0413, height: 0.100, segments: 48}
accessibility:
  - name: "-z"
    direction: [0, 0, -1]
    priority: 3
    contact_curve:
      points: [[0, 0, 0.05]]
      closing: [0, 1, 0]
      samples: 1
  - name: "+x"
    direction: [1, 0, 0]
    priority: 2
    contact_curve:
      points: [[-0.0413, 0, -0.02], [-0.0413, 0, 0.02]]
      closing: [0, 1, 0]
      samples: 3
  - name: "-x"
    direction: [-1, 0, 0]
    priority: 2
    contact_curve:
      points: [[0.0413, 0, -0.02], [0.0413, 0, 0.02]]
      closing: [0, 1, 0]
      samples: 3
  - name: "+y"
    direction: [0, 1, 0]
    priority: 1
    contact_curve:
      points: [[0, -0.0413, -0.02], [0, -0.0413, 0.02]]
      closing: [1, 0, 0]
      samples: 3
  - name: "-y"
    direction: [0, -1, 0]
    priority: 1
    contact_curve:
      points: [[0, 0.0413, -0.02], [0, 0.0413, 0.02]]
      closing: [1, 0, 0]
      samples: 3
