base: .
map: {type: points}
