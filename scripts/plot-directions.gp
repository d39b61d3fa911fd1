# Shared by the profile figures: one panel per load direction of `dirs` (direction tags
# as in file names: "0deg", "45deg", "m30deg" for -30 degrees), 500 pixels wide each.
panels = words(dirs)
panels_width = 500 * panels
direction_degrees(d) = (d[1:1] eq "m" ? "-".d[2:strlen(d) - 3] : d[1:strlen(d) - 3])
direction_title(d) = (d eq "0deg" ? "vertical F_0" : "F_0 at ".direction_degrees(d)."{/Symbol \260}")
load "scripts/plot-header.gp"
