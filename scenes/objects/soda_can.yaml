format: visaccess/object-1
# A can (paper VII-A footnote): cylinder r = 3.3 cm, 12 cm tall, axis z, 48 segments (a
# vertex at angle 0, so the side line x = r lies on the surface). "-z" comes down the axis:
# its contact curve is one point, the centre of the lid. "-x" comes from +x onto the side
# line, three samples 3 cm apart.
id: soda_can
shape:
  cylinder: {radius: 0.033, height: 0.12, segments: 48}
accessibility:
  - name: "-z"
    direction: [0, 0, -1]
    priority: 2
    contact_curve:
      points: [[0, 0, 0.06]]
      closing: [1, 0, 0]
      samples: 1
  - name: "-x"
    direction: [-1, 0, 0]
    priority: 1
    contact_curve:
      points: [[0.033, 0, -0.03], [0.033, 0, 0.03]]
      closing: [0, 1, 0]
      samples: 3
