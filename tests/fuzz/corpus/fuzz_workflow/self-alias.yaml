z: &z [*z]
