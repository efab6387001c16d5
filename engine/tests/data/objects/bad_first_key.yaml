# Breaks: the first key is `id`, not `format` (this comment is line 1, `id` is line 2).
id: box
format: visaccess/object-1
shape:
  box: {size: [0.1, 0.1, 0.1]}
accessibility:
  - name: "-x"
    direction: [-1, 0, 0]
    contact_curve: {points: [[0.05, 0, 0]], closing: [0, 0, 1]}
