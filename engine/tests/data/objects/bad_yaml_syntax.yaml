format: visaccess/object-1
# Breaks: YAML syntax (a stray `}` after the flow mapping on line 5).
id: box
shape:
  box: {size: [0.1, 0.1, 0.1]}}  # <- line 5, column 31: the stray `}`
accessibility:
  - name: "-x"
    direction: [-1, 0, 0]
    contact_curve: {points: [[0.05, 0, 0]], closing: [0, 0, 1]}
