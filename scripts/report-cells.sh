# Cells of a report.md that the study scripts set side by side (sourced by contact-law.sh
# and window-series.sh).
# report_ratio REPORT DIRECTION ESTIMATOR: the GG / RL ratio of the claim section and the
# first word of its verdict ("fit rejected" for "not judged").
report_ratio() {
  awk -F' [|] ' -v d="$2" -v e="$3" '/^## The paper.s GG \/ RL claim/ {on = 1; next} /^## / {on = 0}
    on && substr($1, 3) == d && $2 ~ "^" e { split($5, w, " "); v = w[1]; if (v == "not") v = "fit rejected"; print $3 " (" v ")"; exit }' "$1"
}
# report_chi2 REPORT PREPARATION: the chi2/dof of the preparation's orthotropic fit over all directions.
report_chi2() {
  awk -F' [|] ' -v p="$2" '/^## Paper vs measured/ {on = 1; next} /^## / {on = 0}
    on && substr($1, 3) == "orthotropic C55 / C33, all directions" && $2 == p { match($4, /chi2\/dof [0-9.]+/); print substr($4, RSTART + 9, RLENGTH - 9) }' "$1"
}
