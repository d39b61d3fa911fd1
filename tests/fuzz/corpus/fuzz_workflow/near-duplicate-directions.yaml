name: fuzz
load_directions_deg: [0, 45, 45.0000001]
