#!/bin/sh
# callgrind.sh - instruction counts per step of the demo run (part of "make bench").
# Runs "cmsim run --quiet --tend T DemoRun" under callgrind for T = 2 s and 4 s; the
# difference over 2000 steps removes the startup and the static-equilibrium settling.
# Instruction counts are repeatable on a noisy shared machine; wall times are not.
# Usage: sh bench/callgrind.sh [CMSIM] [TESTRUN]     (CGDIR: where the profiles go)
CMSIM=${1:-bin/cmsim}
RUN=${2:-DemoRun}
DIR=${CGDIR:-/tmp/cmsim-callgrind}
if ! command -v valgrind >/dev/null 2>&1; then
  echo "callgrind: valgrind not found, instruction counts skipped"
  exit 0
fi
mkdir -p "$DIR" || exit 1
for T in 0.001 2 4; do
  valgrind --tool=callgrind --callgrind-out-file="$DIR/cg.$T.out" \
    "$CMSIM" run --quiet -o "$DIR/out" --tend $T "$RUN" >"$DIR/log.$T" 2>&1 || {
    echo "callgrind: the run with --tend $T failed (see $DIR/log.$T)"
    exit 1
  }
done
# exclusive and inclusive Ir per function, one "count<TAB>function" a line
annot() {  # file, extra options
  callgrind_annotate --threshold=100 $2 "$1" 2>/dev/null | awk -v cwd="$(pwd)" '
    /^ *[0-9,]+ +(\([ 0-9.%]+\) +)?[^ ]*:[^ ]/ {
      n = $1; gsub(",", "", n)
      f = $0; sub(/^ *[0-9,]+ +(\([ 0-9.%]+\) +)?/, "", f); sub(/ \[.*$/, "", f)
      sub("^" cwd "/", "", f)
      if (f != "PROGRAM TOTALS" && f !~ /main|cli_|libc_start|\?\?\?/) print n "\t" f
    }'
}
total() { awk '/^(summary|totals):/ { print $2; exit }' "$1"; }
T0=$(total "$DIR/cg.0.001.out")
T2=$(total "$DIR/cg.2.out")
T4=$(total "$DIR/cg.4.out")
echo "callgrind, $RUN (dt = 1 ms): Ir(2 s) = $T2, Ir(4 s) = $T4"
echo "  instructions per step: $(( (T4 - T2) / 2000 ))   ((Ir(4 s) - Ir(2 s)) / 2000)"
echo "  instructions of startup + settling + 2000 steps: $T2"
echo "  instructions from process start to the first step and exit (--tend 0.001): $T0"
# the stepping thread alone: the background writer's share (bgwrite.c, pre-faulting and
# zeroing buffers) depends on the timing of the two threads and moves the total by ~1,000
# (with link-time optimization cm_run is inlined into the CLI's runOne: then that)
main_step() {
  callgrind_annotate --inclusive=yes --threshold=100 "$1" 2>/dev/null |
    awk '/core\/run.c:cm_run / { n = $1; gsub(",", "", n); print n; exit }
         /cli_run.c:runOne / && !r { r = $1; gsub(",", "", r) }
         END { if (r) print r }' | head -1
}
M2=$(main_step "$DIR/cg.2.out")
M4=$(main_step "$DIR/cg.4.out")
if [ -n "$M2" ] && [ -n "$M4" ]; then
  echo "  stepping thread (cm_run inclusive) per step: $(( (M4 - M2) / 2000 ))"
fi
for mode in excl incl; do
  opt=""
  [ $mode = incl ] && opt="--inclusive=yes"
  annot "$DIR/cg.2.out" "$opt" >"$DIR/$mode.2"
  annot "$DIR/cg.4.out" "$opt" >"$DIR/$mode.4"
  if [ $mode = excl ]; then echo "  top functions per step, exclusive (self) instructions:"
  else echo "  top functions per step, inclusive (with callees):"; fi
  awk -F '\t' -v tot=$(( T4 - T2 )) '
    FNR == NR { if ($1 > a[$2]) a[$2] = $1; next }
    { if ($1 > b[$2]) b[$2] = $1 }
    END {
      for (f in b) { d = b[f] - a[f]; if (d > 0) printf "%d\t%s\n", d, f }
    }' "$DIR/$mode.2" "$DIR/$mode.4" | sort -rn | head -${CG_TOP:-18} |
    awk -F '\t' -v tot=$(( T4 - T2 )) '{ printf "  %8.0f  %5.1f%%  %s\n", $1 / 2000, 100 * $1 / tot, $2 }'
done
