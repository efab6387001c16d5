format: visaccess/object-1
# Breaks: a quoted number (a string) where a number is expected.
id: can
shape:
  cylinder:
    radius: 0.03
    height: "0.12"               # <- line 7: the error
accessibility:
  - name: "-x"
    direction: [-1, 0, 0]
    contact_curve: {points: [[0.05, 0, 0]], closing: [0, 0, 1]}
