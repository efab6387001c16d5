format: visaccess/object-1
# Issue 11 defect 5: a contact point at 1e19 m (line 8, column 31). Used by huge_contact_point.yaml.
id: far
shape: {box: {size: [0.1, 0.1, 0.1]}}
accessibility:
  - name: "-x"
    direction: [-1, 0, 0]
    contact_curve: {points: [[1e19, 0, 0]], closing: [0, 0, 1]}
