format: visaccess/object-1
# A 6 x 7 x 10 cm block for the Panda's fingers (panda_fingers_past_ledges): grasped from
# above (-z), the jaws closing across its 7 cm (y), three contact samples 1 cm apart along
# the top face's middle line.
id: ledge_block
shape:
  box: {size: [0.06, 0.07, 0.10]}
accessibility:
  - name: "-z"
    direction: [0, 0, -1]
    priority: 1
    contact_curve:
      points: [[-0.01, 0, 0.05], [0.01, 0, 0.05]]
      closing: [0, 1, 0]
      samples: 3
