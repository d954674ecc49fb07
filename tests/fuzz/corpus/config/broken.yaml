anchoring: [1, 2
