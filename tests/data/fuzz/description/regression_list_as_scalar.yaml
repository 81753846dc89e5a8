robot: x
geometry: [1]
base: {mode: fixed}
links: []
