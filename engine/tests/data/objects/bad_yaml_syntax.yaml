format: visaccess/object-1
# Breaks: YAML syntax (an unterminated flow sequence on line 6).
id: box
shape:
  box: {size: [0.1, 0.1, 0.1]}
accessibility: [
