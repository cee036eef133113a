#!/usr/bin/env bash
# Faults a sweep must survive: SIGKILL mid-sweep (OUT.partial keeps every finished row, whole;
# --resume runs the others and OUT equals an uninterrupted run byte for byte), SIGINT/SIGTERM
# (exit 130/143, rows kept, how to resume said), a full disk (exit 1), a second sweep writing the
# same --out (refused), --merge of incomplete or cut shards (exit 2 naming what is missing), and
# a run whose plugin crashes under --isolate (its row failed with the signal, the sweep goes on).
# usage: test_sweep_faults.sh TANDEM_BINARY SOURCE_DIR SCRATCH_FOLDER FAULTY_PLUGIN
set -uo pipefail
tandem=$1 source=$2 scratch=$3 faulty=$4
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 2
source "$source/tests/faults/lib.sh"
rows() { echo $(($(wc -l < "$1") - 1)); }
# OUT.partial starts with the sweep's fingerprint line (# tandem resume ...), then the CSV.
partial_rows() { echo $(($(wc -l < "$1") - 2)); }
partial_whole_rows() {
  grep -q '^# tandem resume sweep=' <(head -n 1 "$1") && tail -n +2 "$1" > "$1.csv" &&
    whole_rows "$1.csv"
}
# Waits until FILE has at least N lines (at most 20 s).
wait_lines() {
  for _ in $(seq 200); do [ -f "$1" ] && [ "$(wc -l < "$1")" -ge "$2" ] && return 0; sleep 0.1; done
  return 1
}

# A mass-spring-damper slow enough (fine steps, RK4 with 4 substeps: not the example's own
# cheaper solver) that a sweep of 12 runs takes a few seconds and a signal finds runs under way.
sed -e 's/^rate: 1000 .*/rate: 20000/' -e 's/^duration: 10 .*/duration: 10/' -e '/^log:/d' \
  -e 's/^solver: .*/solver: {method: ode4, substeps: 4}/' \
  "$source/diagrams/examples/mass_spring_damper.yaml" > msd.yaml
cat > grid.yaml <<YAML
diagram: msd.yaml
grid: {k: [20, 30, 40, 50, 60, 70], c: [0.5, 2.0]}
YAML
"$tandem" sweep grid.yaml --out ref.csv -j 2 >ref.txt 2>&1; code=$?
check "uninterrupted sweep: exit 0 (got $code)" test "$code" -eq 0
check "uninterrupted sweep: 12 rows" test "$(rows ref.csv)" -eq 12

# SIGKILL mid-sweep, then --resume.
"$tandem" sweep grid.yaml --out killed.csv -j 2 >killed.txt 2>&1 &
pid=$!
wait_lines killed.csv.partial 5
kill -KILL "$pid"; wait "$pid" 2>/dev/null
check "SIGKILL: no OUT" test ! -e killed.csv
check "SIGKILL: OUT.partial has only whole rows ($(partial_rows killed.csv.partial) of them)" partial_whole_rows killed.csv.partial
check "SIGKILL: some rows kept, not all" test "$(partial_rows killed.csv.partial)" -ge 3 -a "$(partial_rows killed.csv.partial)" -lt 12
kept=$(partial_rows killed.csv.partial)
"$tandem" sweep grid.yaml --out killed.csv -j 1 --resume >resume.txt 2>&1; code=$?
check "--resume: exit 0 (got $code)" test "$code" -eq 0
check "--resume: ran only the missing runs ($((12 - kept)))" grep -q "^run $((12 - kept))/$((12 - kept)) " resume.txt
check "--resume: says what it kept" grep -q "($kept kept from the interrupted sweep)" resume.txt
check "--resume: byte-identical to the uninterrupted sweep" cmp -s ref.csv killed.csv
check "--resume: no partial file left" test ! -e killed.csv.partial
"$tandem" sweep grid.yaml --out killed.csv --resume >again.txt 2>&1; code=$?
check "--resume of a complete OUT: exit 0, nothing run, same file" \
  test "$code" -eq 0 -a "$(grep -c '^run ' again.txt)" -eq 0
check "--resume of a complete OUT: still identical" cmp -s ref.csv killed.csv

# --resume of rows of another sweep: refused.
cat > other.yaml <<YAML
diagram: msd.yaml
grid: {m: [1, 2]}
YAML
cp ref.csv other.csv.partial
"$tandem" sweep other.yaml --out other.csv --resume >other.txt 2>&1; code=$?
check "--resume of another sweep's rows: exit 2 (got $code)" test "$code" -eq 2
check "--resume of another sweep's rows: says so" grep -q "not of this sweep" other.txt

# SIGINT / SIGTERM: no new run, rows kept, exit 130/143, then --resume.
for signal in INT TERM; do
  rm -f sig.csv sig.csv.partial
  "$tandem" sweep grid.yaml --out sig.csv -j 2 >sig.txt 2>sig.err &
  pid=$!
  wait_lines sig.csv.partial 4
  kill -"$signal" "$pid"
  wait "$pid"; code=$?
  expected=$([ "$signal" = INT ] && echo 130 || echo 143)
  check "SIG$signal: exit $expected (got $code)" test "$code" -eq "$expected"
  check "SIG$signal: whole rows kept in OUT.partial" partial_whole_rows sig.csv.partial
  check "SIG$signal: the runs under way are marked interrupted" grep -q ",interrupted,interrupted by SIG$signal" sig.csv.partial
  check "SIG$signal: says what was kept and how to resume" grep -q "interrupted by SIG$signal: .* rows kept in sig.csv.partial.*--resume" sig.err
  "$tandem" sweep grid.yaml --out sig.csv -j 2 --resume >sig2.txt 2>&1; code=$?
  check "SIG$signal then --resume: exit 0 (got $code), identical" test "$code" -eq 0
  check "SIG$signal then --resume: byte-identical" cmp -s ref.csv sig.csv
done

# Two sweeps writing one --out: the second is refused.
"$tandem" sweep grid.yaml --out same.csv -j 1 >first.txt 2>&1 &
first=$!
wait_lines same.csv.partial 1
"$tandem" sweep grid.yaml --out same.csv -j 1 >second.txt 2>&1; code=$?
check "second sweep of one --out: exit 1 (got $code)" test "$code" -eq 1
check "second sweep of one --out: a clear message" grep -q "'same.csv' is being written by another run" second.txt
wait "$first"; code=$?
check "first sweep of one --out: completes identical (exit $code)" cmp -s ref.csv same.csv

# A full disk.
"$tandem" sweep grid.yaml --out /dev/full >full.txt 2>&1; code=$?
check "--out /dev/full: exit 1 (got $code)" test "$code" -eq 1
check "--out /dev/full: the path and the reason" grep -q "cannot write '/dev/full': No space left on device" full.txt

# Shards and --merge.
"$tandem" sweep grid.yaml --out s1.csv --shard 1/3 -j 2 >/dev/null 2>&1
"$tandem" sweep grid.yaml --out s2.csv --shard 2/3 -j 2 >/dev/null 2>&1
"$tandem" sweep grid.yaml --out s3.csv --shard 3/3 -j 2 >/dev/null 2>&1
check "a shard starts with its sweep line" grep -q '^# tandem sweep [0-9a-f]\{16\} runs=12 shard=2/3$' s2.csv
"$tandem" sweep --merge s3.csv s1.csv s2.csv --out merged.csv >merge.txt 2>&1; code=$?
check "--merge of every shard: exit 0 (got $code), identical" cmp -s ref.csv merged.csv
"$tandem" sweep --merge s1.csv s3.csv --out missing.csv >merge.txt 2>&1; code=$?
check "--merge without shard 2: exit 2 (got $code)" test "$code" -eq 2
check "--merge without shard 2: names run 1 (shard 2/3)" grep -q "run 1 is missing (shard 2/3)" merge.txt
check "--merge without shard 2: names run 10 (shard 2/3)" grep -q "run 10 is missing (shard 2/3)" merge.txt
check "--merge without shard 2: writes nothing" test ! -e missing.csv
head -c -20 s2.csv > cut.csv
"$tandem" sweep --merge s1.csv cut.csv s3.csv --out cut_merged.csv >merge.txt 2>&1; code=$?
check "--merge of a cut shard: exit 2 (got $code)" test "$code" -eq 2
check "--merge of a cut shard: the row cut short" grep -q "cut.csv:6:1: error: a row cut short" merge.txt
check "--merge of a cut shard: its run missing" grep -q "run 10 is missing (shard 2/3)" merge.txt
"$tandem" sweep other.yaml --out o1.csv --shard 1/3 >/dev/null 2>&1
"$tandem" sweep --merge s1.csv o1.csv s2.csv s3.csv --out mixed.csv >merge.txt 2>&1; code=$?
check "--merge of another sweep's shard: exit 2, said" grep -q "o1.csv:1:1: error: a shard of another sweep" merge.txt
"$tandem" sweep --merge s1.csv s2.csv s3.csv --out /dev/full >merge.txt 2>&1; code=$?
check "--merge --out /dev/full: exit 1 (got $code)" test "$code" -eq 1

# --isolate: a run whose plugin segfaults fails with the signal; the others go on.
cat > crash.yaml <<YAML
duration: 1
plugins: [$faulty]
parameters: {crash_at: 100}
blocks:
  c: {type: constant, value: 1}
  f: {type: faulty, fail_in: segfault, at: \$crash_at}
wires: [c.y -> f.u]
YAML
cat > crash_sweep.yaml <<YAML
diagram: crash.yaml
grid: {crash_at: [100, 0.5, 200]}
YAML
"$tandem" sweep crash_sweep.yaml --out crash.csv --isolate -j 2 >crash.txt 2>&1; code=$?
check "--isolate, one run segfaults: exit 1 (got $code)" test "$code" -eq 1
check "--isolate: the crashed run's row names the signal" grep -q "^1,crash_at=0.5,.*failed,the run's process was killed by SIGSEGV" crash.csv
check "--isolate: the other runs are ok" test "$(grep -c ',ok,' crash.csv)" -eq 2

[ "$failures" -eq 0 ] || { echo "$failures check(s) failed"; exit 1; }
