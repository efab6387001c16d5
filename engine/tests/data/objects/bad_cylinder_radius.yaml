format: visaccess/object-1
# Breaks: a cylinder radius that is not above zero.
id: can
shape:
  cylinder:
    radius: 0                    # <- line 6: the error
    height: 0.12
accessibility:
  - name: "-x"
    direction: [-1, 0, 0]
    contact_curve: {points: [[0.05, 0, 0]], closing: [0, 0, 1]}
