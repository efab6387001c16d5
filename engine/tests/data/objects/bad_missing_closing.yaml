format: visaccess/object-1
# Breaks: the contact curve lacks its required key `closing`.
id: box
shape:
  box: {size: [0.1, 0.1, 0.1]}
accessibility:
  - name: "-x"
    direction: [-1, 0, 0]
    contact_curve:               # <- line 9: the mapping that lacks `closing`
      points: [[0.05, -0.04, 0], [0.05, 0.04, 0]]
      samples: 3
