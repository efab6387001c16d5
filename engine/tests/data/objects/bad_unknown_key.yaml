format: visaccess/object-1
# Breaks: an unknown key (`colour`) in the object entry.
id: box
colour: red                    # <- line 4: the error
shape:
  box: {size: [0.1, 0.1, 0.1]}
accessibility:
  - name: "-x"
    direction: [-1, 0, 0]
    contact_curve: {points: [[0.05, 0, 0]], closing: [0, 0, 1]}
