# usage: awk -f scripts/peak-calibration-summary.awk error-calibration.md
# From error_calibration's table: per peak number, the pull sd (with its standard error and
# the robust pull) and the bias of the error elastic-fit states, at each sample count. The
# stated recipe: the bootstrap for the fitted curve's peaks ("redrawn"), the bootstrap times
# sqrt(n / (n - 3)) for the raw ones ("bootstrap x t", uncertainty.hpp; they do not use the
# weights, so "redrawn" and "bootstrap" are the same for them). A number whose spread is 0 (exact by symmetry) has no error.
BEGIN { FS = " [|] " }
/^\| orthotropic / && $4 ~ /^(raw|fitted) / {
  stated = ($4 ~ /^raw /) ? "bootstrap x t" : "redrawn"
  if ($5 != stated) next
  if (!($4 in seen)) { seen[$4] = 1; order[++n] = $4 }
  if (!($2 in counted)) { counted[$2] = 1; counts[++m] = $2 }
  cell[$4, $2] = ($10 + 0 == 0) ? "no error (exact by symmetry)" : sprintf("%s (%s), %s", $8, $9, $7)
}
END {
  if (n == 0) exit
  head = "| number | recipe"; rule = "|---|---"
  for (j = 1; j <= m; ++j) { head = head " | " counts[j] " samples: pull sd (robust), bias / error"; rule = rule "|---" }
  print head " |"; print rule "|"
  for (i = 1; i <= n; ++i) {
    k = order[i]; line = "| " k " | " ((k ~ /^raw /) ? "bootstrap x t" : "bootstrap")
    for (j = 1; j <= m; ++j) line = line " | " cell[k, counts[j]]
    print line " |"
  }
}
