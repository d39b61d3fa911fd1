# The whole run's time left, for the "[k/n]" lines of scripts/stage-run.sh.
# usage: awk -v run_dir=DIR -v jobs=J -f scripts/eta.awk DONE TODO
#   TODO: the DAG's stage commands as make -n prints them (run_dag writes it when the goal
#   starts); DONE: the names of the commands done so far (stage-run.sh's counter).
# A command not done costs its own last timed run (DIR/logs/<name>.log, "stage-run: ... exit
# 0 after S s"), else the mean of the timed commands of its stage and preparation (the
# first folder of its name), this run's finished ones among them; the sum over the job
# slots. Prints "about M min left on J jobs" (with "for T of L, U not timed yet" when some
# have no estimate), or nothing when none can be estimated. The commands' dependencies may keep slots idle: "about".
function seconds(name,   f, line, s) {
  f = run_dir "/logs/" name ".log"
  s = -1
  while ((getline line < f) > 0)
    if (line ~ /^stage-run: .* exit 0 after [0-9.]+ s$/) { sub(/.* after /, "", line); s = line + 0 }
  close(f)
  return s
}
function group(stage, name) { return stage " " (index(name, "/") ? substr(name, 1, index(name, "/") - 1) : "") }
FILENAME == ARGV[1] { done[$0] = 1; next }  # (not FNR == NR: DONE may be empty)
{
  # The stage is the first word with /bin/ in it; the name is --out's value (or --figure7's)
  # relative to the run folder, the stage's own name without one (as stage-run.sh names logs).
  stage = ""; target = ""
  for (i = 1; i <= NF && $i !~ /stage-run\.sh$/; ++i) {}
  for (j = i + 2; j <= NF; ++j) {
    if (stage == "" && $j ~ /\/bin\//) { stage = $j; sub(/.*\//, "", stage) }
    if (target == "" && ($j == "--out" || $j == "--figure7")) target = $(j + 1)
  }
  name = target == "" ? stage : target
  if (index(name, run_dir "/") == 1) name = substr(name, length(run_dir) + 2)
  s = seconds(name)
  if (s >= 0) { sum[group(stage, name)] += s; count[group(stage, name)]++ }
  if (name in done) next
  left_stage[++left] = stage; left_name[left] = name; left_own[left] = s
}
END {
  total = 0; untimed = 0
  for (k = 1; k <= left; ++k) {
    g = group(left_stage[k], left_name[k])
    if (left_own[k] >= 0) total += left_own[k]
    else if (count[g] > 0) total += sum[g] / count[g]
    else ++untimed
  }
  if (left == 0 || untimed == left) exit
  minutes = total / (jobs > 0 ? jobs : 1) / 60
  text = minutes < 1 ? "under a minute left" : sprintf("about %.0f min left", minutes)
  printf "%s on %d job%s", text, jobs, (jobs == 1 ? "" : "s")
  if (untimed) printf " for %d of %d, %d not timed yet", left - untimed, left, untimed
  print ""
}
