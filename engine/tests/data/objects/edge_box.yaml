format: visaccess/object-1
# A 20 x 30 x 10 pixel box at 1/1024 m per pixel (all coordinates exact in binary).
id: edge_box
shape:
  box: {size: [0.01953125, 0.029296875, 0.009765625]}
accessibility:
  - name: "-z"
    direction: [0, 0, -1]
    contact_curve: {points: [[0, 0, 0.0048828125]], closing: [1, 0, 0]}
