# usage: awk -f scripts/calibration-summary.awk error-calibration.md (scripts/error-calibration.sh appends it)
# From error_calibration's table: per case and number, the pull sd before (bootstrap,
# weights kept) and after (redrawn: what elastic-fit states), with the bias after.
BEGIN { FS = " [|] " }
/^\| (isotropic|orthotropic) / && $5 == "bootstrap" { key = $1 " | " $2 " | " $3 " | " $4; before[key] = $8; order[++n] = key }
/^\| (isotropic|orthotropic) / && $5 == "redrawn" { key = $1 " | " $2 " | " $3 " | " $4; after[key] = $8; bias[key] = $7; real[key] = $6 }
END {
  print "| model | samples | directions | number | realisations | pull sd, weights kept (before) | pull sd, weights redrawn (after) | bias / error (after) |"
  print "|---|---|---|---|---|---|---|---|"
  for (i = 1; i <= n; ++i) { k = order[i]; d = k; sub(/-75 -60 -45 -30 -15 0 15 30 45 60 75/, "11 (-75 .. 75)", d); sub(/\| 0 45 \|/, "| 2 (0, 45) |", d)
    print d " | " real[k] " | " before[k] " | " after[k] " | " bias[k] " |" }
}
