#!/usr/bin/env bash
# End to end: the sweep binary on short ball throws. Local -j 2 and -j 1,
# resume after a killed sweep, Slurm slices + collect and (when mpirun is
# installed) MPI with 3 ranks all give the same run folders and the same
# summary.csv; failing runs are recorded and the sweep goes on; bad specs
# exit 2 before anything is written; two sweeps never share a folder.
#
# An [optimise] spec (PSO over the launch elevation) finds the closed-form
# maximum range, and gives the same search locally and under MPI.
#
#   sweep_check.sh <bin dir> <work folder> <spec> <optimise spec>
set -uo pipefail
bin=$(cd "$1" && pwd); work=$2; spec=$(realpath "$3"); ospec=$(realpath "$4")
sweep=$bin/sweep
fails=0
check() {  # check <description> <command...>
  local what=$1; shift
  if "$@"; then echo "ok   $what"; else echo "FAIL $what"; fails=$((fails + 1)); fi
}
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1

# bad specs: exit 2, naming the problem, and no folder
printf 'experiment = "no_such"\n' > bad1.toml
"$sweep" bad1.toml --out bad1 2> bad1.err; rc=$?
check "unknown experiment exits 2" test $rc -eq 2
check "unknown experiment is named" grep -q "unknown 'no_such'" bad1.err
check "unknown experiment writes nothing" test ! -e bad1
printf 'experiment = "ball_throw"\n[[axis]]\nkey = "ball.no_such_key"\nvalues = [1]\n' > bad2.toml
"$sweep" bad2.toml --out bad2 2> bad2.err; rc=$?
check "unknown key exits 2" test $rc -eq 2
check "unknown key is named by the experiment" grep -q "ball.no_such_key" bad2.err
check "unknown key writes nothing" test ! -e bad2
printf 'experiment = "ball_throw"\n[[axis]]\nkey = "launcher.speed_m_s"\nvalues = [100]\n' > bad3.toml
"$sweep" bad3.toml --out bad3 2> bad3.err; rc=$?
check "out-of-bounds value exits 2 naming it" grep -q "launcher.speed_m_s=100 (with the fixed parameters)" bad3.err
check "out-of-bounds value writes nothing" test ! -e bad3

# local, two workers
"$sweep" "$spec" --out A -j 2 --quiet; rc=$?
check "local -j 2 exits 0" test $rc -eq 0
check "summary has 12 rows" test "$(($(wc -l < A/summary.csv) - 1))" -eq 12
check "every run completed" test "$(grep -c ',completed,' A/summary.csv)" -eq 12
check "sweep index.html" grep -q 'table class="sortable"' A/index.html
check "axis plots" test -n "$(ls A/plots/*__launcher_speed_m_s.png 2>/dev/null)"
check "each run has its index.html" test "$(ls A/runs/*/index.html | wc -l)" -eq 12
check "metrics.json holds the parameters" grep -q '"launcher.speed_m_s"' "$(ls -d A/runs/* | head -1)/metrics.json"

# one worker: the same folders and summary
"$sweep" "$spec" --out B -j 1 --quiet
check "-j 1 gives the same run folders" test "$(ls A/runs)" = "$(ls B/runs)"
check "-j 1 gives the same summary.csv" cmp -s A/summary.csv B/summary.csv

# a rerun of a finished sweep runs nothing and changes nothing
cp A/summary.csv A.csv; stat -c %Y A/runs/*/sweep_point.json > A.times
"$sweep" "$spec" --out A -j 2 --quiet; rc=$?
check "rerun of a finished sweep exits 0" test $rc -eq 0
check "rerun runs nothing again" cmp -s A.times <(stat -c %Y A/runs/*/sweep_point.json)

# two sweeps never write one folder
"$sweep" "$spec" --out L -j 1 --quiet & first=$!
for _ in $(seq 200); do [ -e L/plan.json ] && break; sleep 0.1; done
"$sweep" "$spec" --out L -j 1 --quiet 2> L.err; rc=$?
check "a second sweep on a folder in use exits 2" test $rc -eq 2
check "and says the folder is in use" grep -q "in use by another sweep" L.err
wait $first

# killed mid-way (the sweep and its runs, as a lost node), then resumed
"$sweep" "$spec" --out C -j 1 --quiet & pid=$!
for _ in $(seq 600); do
  [ "$(ls C/runs/*/sweep_point.json 2>/dev/null | wc -l)" -ge 3 ] && break
  sleep 0.1
done
kill -KILL $pid; pkill -KILL -f -- "--out $work/C/runs/" ; wait $pid 2>/dev/null
done_before=$(ls C/runs/*/sweep_point.json | wc -l)
check "some points finished before the kill" test "$done_before" -ge 3
check "and not all" test "$done_before" -lt 12
cat C/runs/*/sweep_point.json > C.before
"$sweep" "$spec" --out C -j 2 --quiet; rc=$?
check "resume exits 0" test $rc -eq 0
check "resume gives the same summary.csv" cmp -s A/summary.csv C/summary.csv
kept=0
for f in C/runs/*/sweep_point.json; do grep -qF "$(grep wall_s "$f")" C.before && kept=$((kept + 1)); done
check "resume did not rerun finished points" test $kept -ge "$done_before"

# failing runs are recorded and the sweep goes on
printf 'experiment = "ball_throw"\n[fixed]\nrun.duration_s = 0.3\n[[axis]]\nkey = "debug.nan_at_s"\nvalues = [-1, 0.1]\n' > fail.toml
"$sweep" fail.toml --out F -j 2 --quiet; rc=$?
check "a sweep with a diverging run exits 0" test $rc -eq 0
check "the diverged run is recorded" grep -q ',diverged,3' F/summary.csv
check "the other completed" grep -q ',completed,0' F/summary.csv
printf 'experiment = "ball_throw"\nrun_time_limit_s = 0.01\n' > slow.toml
"$sweep" slow.toml --out T --quiet
check "a run past its time limit is recorded timed_out" grep -q ',timed_out,' T/summary.csv

# Slurm: the script is valid bash, the slices cover every point once, and
# running them then collecting gives the same summary
"$sweep" "$spec" --out S --backend slurm --slurm-tasks 5 > S.out; rc=$?
check "slurm backend exits 0" test $rc -eq 0
check "sbatch script is valid bash" bash -n S/sweep.sbatch
check "sbatch script is an array of 5" grep -q -- '--array=0-4' S/sweep.sbatch
"$sweep" "$spec" --list | awk '{print $2}' | sort > all.txt
for i in 0 1 2 3 4; do "$sweep" "$spec" --list --slice $i/5; done | awk '{print $2}' | sort > slices.txt
check "slices cover every point exactly once" cmp -s all.txt slices.txt
check "12 distinct points" test "$(sort -u all.txt | wc -l)" -eq 12
for i in 0 1 2 3 4; do
  SLURM_ARRAY_TASK_ID=$i bash S/sweep.sbatch || echo "slice $i failed"
done
"$sweep" collect S
check "slices + collect give the same summary.csv" cmp -s A/summary.csv S/summary.csv

# PSO through the engine. Launch at z0 = 0.95 m, contact when the 20 mm
# ball's centre reaches the table top + r: drop h = z0 - top - r, with the
# top read off a run (apex_z_m - apex_above_table_m). Drag-free range from
# height h: R* = (v/g) sqrt(v^2 + 2 g h) at tan(theta*) = v / sqrt(v^2 +
# 2 g h). Tolerances: 5 mm on R (contact found at the first penetrating
# 0.5 ms step: +v_x dt = 1.6 mm; 20 candidates of a 4-particle swarm land
# within 0.2 mm here), 2.5 deg on theta (5 mm of range is lost ~2 deg from
# theta* since R'' ~ -2 R*).
"$sweep" "$ospec" --out O -j 2 --quiet; rc=$?
check "optimise exits 0" test $rc -eq 0
check "optimise writes optimise.csv (20 candidates)" test "$(($(wc -l < O/optimise.csv) - 1))" -eq 20
check "optimise plot" test -s O/plots/optimise.png
check "optimise summary lists every candidate run" test "$(($(wc -l < O/summary.csv) - 1))" -eq 20
read -r best_r best_deg < <(sed -n 's/.*"best_metric": \([-0-9.e]*\).*/\1/p; s/.*"launcher.elevation_deg": \([-0-9.e]*\).*/\1/p' O/optimise.json | tr '\n' ' ' | awk '{print $2, $1}')
first=$(ls -d O/runs/* | head -1)
top=$(awk -F': ' '/"apex_z_m"/{z=$2} /"apex_above_table_m"/{a=$2} END{gsub(",","",z); gsub(",","",a); print z - a}' "$first/metrics.json")
read -r r_star deg_star < <(awk -v top="$top" 'BEGIN{v=4.5; g=9.81; h=0.95-top-0.02; s=sqrt(v*v+2*g*h); printf "%.6f %.4f\n", v/g*s, atan2(v,s)*45/atan2(1,1)}')
echo "optimise: best range $best_r m at $best_deg deg; closed form $r_star m at $deg_star deg"
check "PSO best range within 5 mm of the closed form" awk -v a="$best_r" -v b="$r_star" 'BEGIN{exit !((a-b)^2 < 0.005^2)}'
check "PSO best elevation within 2.5 deg of the closed form" awk -v a="$best_deg" -v b="$deg_star" 'BEGIN{exit !((a-b)^2 < 2.5^2)}'
"$sweep" "$ospec" --out O -j 1 --quiet
cp O/optimise.csv O.csv
rm -f O/optimise.csv; "$sweep" "$ospec" --out O -j 1 --quiet
check "rerun of an optimisation reads its runs (same optimise.csv)" cmp -s O.csv O/optimise.csv
# killed in its second iteration, then resumed with one worker
"$sweep" "$ospec" --out O2 -j 1 --quiet & pid=$!
for _ in $(seq 600); do
  [ "$(ls O2/runs/*/sweep_point.json 2>/dev/null | wc -l)" -ge 6 ] && break; sleep 0.1
done
kill -INT $pid; wait $pid; rc=$?
check "an interrupted optimisation exits 130" test $rc -eq 130
check "an interrupted optimisation leaves no result" test ! -e O2/optimise.csv
"$sweep" "$ospec" --out O2 -j 1 --quiet
check "resumed with -j 1, the same search" cmp -s O.csv O2/optimise.csv
"$sweep" "$ospec" --backend slurm --slurm-tasks 2 --out OS 2> OS.err; rc=$?
check "an optimisation refuses Slurm slices (exit 2)" test $rc -eq 2

# MPI: 3 ranks (rank 0 hands out points, two run them)
if command -v mpirun > /dev/null && "$sweep" --help | grep -q "local, mpi or slurm"; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  export OMPI_MCA_rmaps_base_oversubscribe=1
  mpirun --oversubscribe -n 3 "$sweep" "$spec" --out M --quiet; rc=$?
  check "mpirun -n 3 exits 0" test $rc -eq 0
  check "mpirun -n 3 gives the same summary.csv" cmp -s A/summary.csv M/summary.csv
  mpirun --oversubscribe -n 3 "$sweep" "$ospec" --out OM --quiet; rc=$?
  check "mpirun -n 3 optimisation exits 0" test $rc -eq 0
  check "mpirun -n 3 gives the same optimisation" cmp -s O.csv OM/optimise.csv
  check "mpirun -n 3 gives the same optimisation summary" cmp -s O/summary.csv OM/summary.csv
else
  echo "skip MPI: mpirun or an MPI build not available"
fi

echo "sweep check: $fails failures"
[ $fails -eq 0 ] && rm -rf "$work"
exit $((fails > 0))
