#!/bin/sh
# test_diff.sh - cmsim diff: exit status 0 / 1 / 2 and its messages, on the fixtures in tests/diff
. tests/cli/lib.sh
if ! "$CMSIM" diff --help > /dev/null 2>&1; then
  echo "test_diff.sh: $CMSIM has no diff command (cli/cmsim.c does not dispatch it yet): skipped"
  finish
  exit $?
fi
D=tests/diff
C=$ROOT/../shared/corpus/carmaker
AERO=$C/Abd-Alfatah__Collision_avoidance_system/SimOutput/DESKTOP-1IEIJRA/ModelCheck/Aero.erg
SUSP=$C/often-called-pk__Kia_Niro_EV_carmaker/SimOutput/Kiran_S16/ModelCheck/SuspForceEl_VelForce.erg

# 0: same values; another step (interpolated) and a plain CSV without units line
run same 0 "$CMSIM" diff $D/a.csv $D/a.csv &&
  has_text same "2 quantities within tolerance (t = 0 .. 2 s, 5 and 5 samples)" "$TMP/out"
run fine 0 "$CMSIM" diff $D/a.csv $D/fine.csv &&
  has_text fine "2 quantities within tolerance (t = 0 .. 2 s, 5 and 9 samples; 0 only in A, 1 only in B)" "$TMP/out"
run strict 1 "$CMSIM" diff --strict $D/a.csv $D/fine.csv && has_text strict "only in B: z" "$TMP/out"
# 1: one value changed; its line says how much and where
run differs 1 "$CMSIM" diff $D/a.csv $D/differs.csv &&
  has_text differs "x [m]: max |A-B| = 0.5 at t = 1 s (A 2, B 2.5), 1 of 5 points outside atol 1e-12 + rtol 1e-09, first at t = 1 s" "$TMP/out" &&
  has_text differs-sum "1 of 2 quantities differ" "$TMP/out"
run differs-fine 1 "$CMSIM" diff $D/fine.csv $D/differs.csv &&
  has_text differs-fine "x [m]: max |A-B| = 0.5 at t = 1 s (A 2, B 2.5), 3 of 9 points outside atol 1e-12 + rtol 1e-09, first at t = 0.75 s" "$TMP/out"
run tol 0 "$CMSIM" diff --tol 'x=0.5' $D/a.csv $D/differs.csv
run tol-rtol 0 "$CMSIM" diff --tol 'x*=0,0.2' $D/a.csv $D/differs.csv
run rtol 0 "$CMSIM" diff --rtol 0.2 $D/a.csv $D/differs.csv
run atol 1 "$CMSIM" diff --atol 0.49 $D/a.csv $D/differs.csv
run q 0 "$CMSIM" diff -q y $D/a.csv $D/differs.csv
run window 0 "$CMSIM" diff --to 0.5 $D/a.csv $D/differs.csv
run window2 0 "$CMSIM" diff --from 1.5 $D/a.csv $D/differs.csv
run unit 1 "$CMSIM" diff $D/a.csv $D/unit.csv && has_text unit "x: unit m in A, km in B" "$TMP/out"
run short 1 "$CMSIM" diff $D/a.csv $D/short.csv && has_text short "Time: A 0 .. 2 s, B 0 .. 1.5 s" "$TMP/out"
run short-window 0 "$CMSIM" diff --to 1.5 $D/a.csv $D/short.csv
run quiet 1 "$CMSIM" diff --quiet $D/a.csv $D/differs.csv
[ -s "$TMP/out" ] && bad "quiet printed something" || ok

# 2: cannot compare
run missing 2 "$CMSIM" diff $D/a.csv $D/nosuch.csv &&
  has_text missing "cmsim: diff: tests/diff/nosuch.csv: cannot open: No such file or directory" "$TMP/err"
run nocommon 2 "$CMSIM" diff -q 'No.*' $D/a.csv $D/fine.csv &&
  has_text nocommon "no common quantity matches the -q patterns" "$TMP/err"
run badtol 2 "$CMSIM" diff --tol 'x:0.1' $D/a.csv $D/a.csv &&
  has_text badtol "cmsim: diff: bad tolerance 'x:0.1': expected PATTERN=ATOL[,RTOL]" "$TMP/err"
run badtol2 2 "$CMSIM" diff --tol 'x=0.1,abc' $D/a.csv $D/a.csv &&
  has_text badtol2 "bad tolerance 'x=0.1,abc': RTOL 'abc' is not a number >= 0" "$TMP/err"
run badatol 2 "$CMSIM" diff --atol -1 $D/a.csv $D/a.csv &&
  has_text badatol "cmsim: diff: --atol: '-1' is not a number >= 0" "$TMP/err"
run badcsv 2 "$CMSIM" diff $D/a.csv $D/bad.csv &&
  has_text badcsv "tests/diff/bad.csv:4: field 3 (y): 'x' is not a number" "$TMP/err"
run onefile 2 "$CMSIM" diff $D/a.csv
run badopt 2 "$CMSIM" diff --nope $D/a.csv $D/a.csv

# real CarMaker files: against itself, Aero.erg has no Time (rows compared by index)
if [ -f "$AERO" ] && [ -f "$SUSP" ]; then
  run aero 0 "$CMSIM" diff "$AERO" "$AERO" && has_text aero "23 quantities within tolerance (101 rows)" "$TMP/out"
  run susp 0 "$CMSIM" diff "$SUSP" "$SUSP.info" &&
    has_text susp "281 quantities within tolerance (t = 10030 .. 11030 s, 101 and 101 samples)" "$TMP/out"
  run notime 2 "$CMSIM" diff "$SUSP" "$AERO" && has_text notime "has a Time column" "$TMP/err"
  # a copy with one Float changed (record 51, column 3 SuspFL.q0p): exactly that column differs
  mkdir -p "$TMP/m"
  cp "$SUSP.info" "$TMP/m/s.erg.info"
  cp "$SUSP" "$TMP/m/s.erg"
  printf '\000\000\200\077' | dd of="$TMP/m/s.erg" bs=1 seek=$((16 + 50 * 1128 + 8)) conv=notrunc 2> /dev/null
  run changed 1 "$CMSIM" diff "$SUSP" "$TMP/m/s.erg" &&
    has_text changed "1 of 281 quantities differ" "$TMP/out" && has_text changed-q "SuspFL.q0p [m/s]" "$TMP/out"
else
  echo "test_diff.sh: corpus files not found, real-ERG checks skipped"
fi

# cmsim's own writers: erg, csv and csv.gz of one run agree; a shifted window differs
run w 0 "$CMSIM" run -o "$TMP/w" -f erg -f csv -f csv.gz -q 'Car.v*' --tend 1 --dtout 0.01 DemoRun
run erg-csv 0 "$CMSIM" diff "$TMP/w/DemoRun.erg" "$TMP/w/DemoRun.csv" --atol 0 --rtol 0
run erg-gz 0 "$CMSIM" diff "$TMP/w/DemoRun.csv.gz" "$TMP/w/DemoRun.erg" --atol 0 --rtol 0
finish
