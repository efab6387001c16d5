format: visaccess/scene-1
# Issue 11 defect 5: the object's contact point at 1e19 m aborted the ray caster (Embree's
# ray.valid() assertion) and GL answered "accessible ... contact point (1e19, 0, 0.1)".
workspace: {min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.3]}
gripper: ../../data/grippers/small.yaml
target: far
objects:
  - id: far
    model: huge_contact_point_object.yaml
