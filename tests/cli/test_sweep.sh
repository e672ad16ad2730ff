#!/bin/sh
# test_sweep.sh - cmsim sweep: variant expansion, names, the sweep table, job-array use
. tests/cli/lib.sh
export SOURCE_DATE_EPOCH=1700000000

# count: the cartesian product, --zip pairs, one value goes with every pair
run list 0 "$CMSIM" sweep --list -D a=1,2,3 -D b=x,y -D c=5 DemoRun &&
  printf '6\n' > "$TMP/want" && same_text list "$TMP/want" "$TMP/out"
run list-zip 0 "$CMSIM" sweep --list --zip -D a=1,2,3 -D b=x,y,z -D c=5 DemoRun &&
  printf '3\n' > "$TMP/want" && same_text list-zip "$TMP/want" "$TMP/out"
run list-none 0 "$CMSIM" sweep --list DemoRun &&
  printf '1\n' > "$TMP/want" && same_text list-none "$TMP/want" "$TMP/out"
run zip-unequal 2 "$CMSIM" sweep --list --zip -D a=1,2,3 -D b=x,y DemoRun &&
  has_text zip-unequal "--zip: -D b has 2 values, an earlier list 3" "$TMP/err"

# the order: the first -D varies slowest; the index has as many digits as the largest one
run order 0 "$CMSIM" sweep --dry-run -o out -D a=1,2 -D 'b=x,y z' --tend 0.5 DemoRun
cat > "$TMP/want" <<'EOF'
cmsim run -o out --name DemoRun_0 --tend 0.5 -D a=1 -D b=x DemoRun
cmsim run -o out --name DemoRun_1 --tend 0.5 -D a=1 -D 'b=y z' DemoRun
cmsim run -o out --name DemoRun_2 --tend 0.5 -D a=2 -D b=x DemoRun
cmsim run -o out --name DemoRun_3 --tend 0.5 -D a=2 -D 'b=y z' DemoRun
EOF
same_text order "$TMP/want" "$TMP/out"
run zip 0 "$CMSIM" sweep -n --zip --name z -D a=1,2 -D b=x,y -D c=5 DemoRun
cat > "$TMP/want" <<'EOF'
cmsim run -o . --name z_0 -D a=1 -D b=x -D c=5 DemoRun
cmsim run -o . --name z_1 -D a=2 -D b=y -D c=5 DemoRun
EOF
same_text zip "$TMP/want" "$TMP/out"
run width 0 "$CMSIM" sweep -n -D a=0:10:11 DemoRun &&
  has_text width-first "--name DemoRun_00 -D a=0 " "$TMP/out" &&
  has_text width-last "--name DemoRun_10 -D a=10 " "$TMP/out"

# ranges FROM:TO:N, the values worked out by hand (12 significant digits)
vals() { "$CMSIM" sweep -n -D "$1" DemoRun | sed 's/.* -D [^=]*=\([^ ]*\) DemoRun$/\1/' | tr '\n' ' '; }
[ "$(vals k=0.8:1.2:5)" = "0.8 0.9 1 1.1 1.2 " ] && ok || bad "range 0.8:1.2:5: $(vals k=0.8:1.2:5)"
[ "$(vals k=-1:1:3)" = "-1 0 1 " ] && ok || bad "range -1:1:3: $(vals k=-1:1:3)"
[ "$(vals k=0:1:4)" = "0 0.333333333333 0.666666666667 1 " ] && ok || bad "range 0:1:4"
[ "$(vals k=10:0:3)" = "10 5 0 " ] && ok || bad "range 10:0:3: $(vals k=10:0:3)"
[ "$(vals k=7:7:1)" = "7 " ] && ok || bad "range 7:7:1: $(vals k=7:7:1)"
[ "$(vals k=1e3:2e3:2)" = "1000 2000 " ] && ok || bad "range 1e3:2e3:2"
# escapes: \, and \: are literal, one colon or a list is not a range
run esc 0 "$CMSIM" sweep -n -D 'k=a\,b,c\:d:e,f\\g' DemoRun
cat > "$TMP/want" <<'EOF'
cmsim run -o . --name DemoRun_0 -D k=a,b DemoRun
cmsim run -o . --name DemoRun_1 -D k=c:d:e DemoRun
cmsim run -o . --name DemoRun_2 -D 'k=f\g' DemoRun
EOF
same_text esc "$TMP/want" "$TMP/out"
[ "$(vals k=1:2)" = "1:2 " ] && ok || bad "one colon: $(vals k=1:2)"
[ "$(vals 'k=1\:2\:3')" = "1:2:3 " ] && ok || bad "escaped range: $(vals 'k=1\:2\:3')"
[ "$(vals k=1:2,3:4)" = "1:2 3:4 " ] && ok || bad "list with colons: $(vals k=1:2,3:4)"

# a real sweep, two at a time: names, the table, the results differ
run real 0 "$CMSIM" sweep -j 2 -o "$TMP/s" -D Vehicle:Body.mass=1000,1500 --tend 0.5 DemoRun &&
  has_text real-summary "sweep: 2 runs: 2 completed, 0 aborted, 0 failed -> $TMP/s/DemoRun.sweep.csv" "$TMP/out"
[ "$(grep -c 'completed at t = 0.5 s' "$TMP/out")" -eq 2 ] && ok || bad "real: two run lines expected"
for f in DemoRun_0.erg DemoRun_0.erg.info DemoRun_0.log DemoRun_1.erg DemoRun_1.log; do
  [ -f "$TMP/s/$f" ] && ok || bad "real: $f missing"
done
cat > "$TMP/want" <<EOF
index,Vehicle:Body.mass,result,status,exit
0,1000,$TMP/s/DemoRun_0.erg,completed,0
1,1500,$TMP/s/DemoRun_1.erg,completed,0
EOF
same_text real-table "$TMP/want" "$TMP/s/DemoRun.sweep.csv"
run real-differ 1 "$CMSIM" diff --quiet "$TMP/s/DemoRun_0.erg" "$TMP/s/DemoRun_1.erg"
ls "$TMP/s" | grep -q tmp && bad "sweep left temporary files" || ok
# -j 1 gives the same results as -j 2
run serial 0 "$CMSIM" sweep -o "$TMP/s1" -D Vehicle:Body.mass=1000,1500 --tend 0.5 DemoRun
cmp -s "$TMP/s/DemoRun_1.erg" "$TMP/s1/DemoRun_1.erg" && ok || bad "serial: result differs from -j 2"
# a zero-width range: every variant the same
run zero 0 "$CMSIM" sweep -j 2 -o "$TMP/z" -D Vehicle:Body.mass=1100:1100:2 --tend 0.5 DemoRun
run zero-same 0 "$CMSIM" diff --quiet "$TMP/z/DemoRun_0.erg" "$TMP/z/DemoRun_1.erg"
# named values sweep too; pass-through -f and -q; --name
run named 0 "$CMSIM" sweep -o "$TMP/n" --name speed -f csv -q 'Car.v' -q Time \
  -D '$Speed=60,100' --tend 0.5 --quiet DemoRun
[ -f "$TMP/n/speed_0.csv" ] && [ ! -f "$TMP/n/speed_0.erg" ] && ok || bad "named: speed_0.csv expected"
has_text named-table "1,100,$TMP/n/speed_1.csv,completed,0" "$TMP/n/speed.sweep.csv"
has_text named-head 'index,$Speed,result,status,exit' "$TMP/n/speed.sweep.csv"
run named-differ 1 "$CMSIM" diff --quiet "$TMP/n/speed_0.csv" "$TMP/n/speed_1.csv"
# a value with a comma lands quoted in the table
run comma 0 "$CMSIM" sweep -o "$TMP/c" -D 'Comment=a\,b' --tend 0.1 DemoRun &&
  has_text comma "0,\"a,b\",$TMP/c/DemoRun_0.erg,completed,0" "$TMP/c/DemoRun.sweep.csv"

# a variant that cannot run: exit 2, its row says so, the others still run
run one-bad 2 "$CMSIM" sweep -o "$TMP/b" -D 'SimParam.DeltaT=0.001,-1' --tend 0.1 DemoRun
has_text one-bad-ok "0,0.001,$TMP/b/DemoRun_0.erg,completed,0" "$TMP/b/DemoRun.sweep.csv"
has_text one-bad-row "1,-1,$TMP/b/DemoRun_1.erg,error,2" "$TMP/b/DemoRun.sweep.csv"
run no-run 2 "$CMSIM" sweep -o "$TMP/b" --name nr -D a=1,2 NoSuchRun &&
  has_text no-run "sweep: 2 runs: 0 completed, 0 aborted, 2 failed" "$TMP/out"

# job arrays: --index I runs variant I only, --collect builds the table from the rows
run idx-dry 0 "$CMSIM" sweep -n --index 2 -D a=1,2 -D b=x,y DemoRun &&
  printf 'cmsim run -o . --name DemoRun_2 -D a=2 -D b=x DemoRun\n' > "$TMP/want" &&
  same_text idx-dry "$TMP/want" "$TMP/out"
run idx1 0 "$CMSIM" sweep --index 1 -o "$TMP/a" -D Vehicle:Body.mass=1000,1500 --tend 0.5 DemoRun
[ -f "$TMP/a/DemoRun_1.erg" ] && [ ! -f "$TMP/a/DemoRun_0.erg" ] && ok || bad "idx1: only variant 1 expected"
[ ! -f "$TMP/a/DemoRun.sweep.csv" ] && ok || bad "idx1: wrote the whole table"
has_text idx1-row "1,1500,$TMP/a/DemoRun_1.erg,completed,0" "$TMP/a/DemoRun_1.sweep.csv"
cmp -s "$TMP/a/DemoRun_1.erg" "$TMP/s/DemoRun_1.erg" && ok || bad "idx1: result differs from the sweep's"
run collect-missing 2 "$CMSIM" sweep --collect -o "$TMP/a" -D Vehicle:Body.mass=1000,1500 DemoRun &&
  has_text collect-missing "1 of 2 variants have no row" "$TMP/err" &&
  has_text collect-missing-row "0,1000,$TMP/a/DemoRun_0.erg,missing," "$TMP/a/DemoRun.sweep.csv"
run idx0 0 "$CMSIM" sweep --index 0 -o "$TMP/a" -D Vehicle:Body.mass=1000,1500 --tend 0.5 DemoRun
run collect 0 "$CMSIM" sweep --collect -o "$TMP/a" -D Vehicle:Body.mass=1000,1500 DemoRun
sed "s|$TMP/s/|$TMP/a/|" "$TMP/s/DemoRun.sweep.csv" > "$TMP/want"
same_text collect "$TMP/want" "$TMP/a/DemoRun.sweep.csv"
run idx-range 2 "$CMSIM" sweep --index 2 -D a=1,2 DemoRun &&
  has_text idx-range "--index 2: the sweep has 2 variants (0..1)" "$TMP/err"

# bad syntax: exit 2, a message, nothing run
run bad-noeq 2 "$CMSIM" sweep -D Body.mass DemoRun &&
  has_text bad-noeq "-D Body.mass: expected [CLASS:]KEY=V1,V2,... or [CLASS:]KEY=FROM:TO:N" "$TMP/err"
run bad-range 2 "$CMSIM" sweep -D k=1:x:3 DemoRun && has_text bad-range "-D k=1:x:3: bad range" "$TMP/err"
run bad-count 2 "$CMSIM" sweep -D k=1:2:0 DemoRun && has_text bad-count "bad range" "$TMP/err"
run bad-count2 2 "$CMSIM" sweep -D k=1:2:2.5 DemoRun && has_text bad-count2 "bad range" "$TMP/err"
run bad-empty 2 "$CMSIM" sweep -D k=1,,2 DemoRun && has_text bad-empty "empty value at item 2" "$TMP/err"
run bad-empty2 2 "$CMSIM" sweep -D k= DemoRun && has_text bad-empty2 "empty value at item 1" "$TMP/err"
run bad-class 2 "$CMSIM" sweep -D Car:k=1,2 DemoRun && has_text bad-class "unknown class 'Car'" "$TMP/err"
run bad-key 2 "$CMSIM" sweep -D 'a b=1,2' DemoRun && has_text bad-key "invalid character" "$TMP/err"
run bad-name 2 "$CMSIM" sweep -D '$1x=1' DemoRun && has_text bad-name "invalid character in name" "$TMP/err"
run bad-twice 2 "$CMSIM" sweep -D k=1 -D k=2 DemoRun && has_text bad-twice "k is given twice" "$TMP/err"
run bad-j 2 "$CMSIM" sweep -j 0 -D k=1 DemoRun && has_text bad-j "-j 0: expected a whole number 1..256" "$TMP/err"
run bad-index 2 "$CMSIM" sweep --index -1 DemoRun
run bad-tend 2 "$CMSIM" sweep --tend -1 DemoRun && has_text bad-tend "is not a positive number" "$TMP/err"
run bad-f 2 "$CMSIM" sweep -f xls DemoRun && has_text bad-f "unknown format" "$TMP/err"
run bad-opt 2 "$CMSIM" sweep --frob DemoRun && has_text bad-opt "unknown option '--frob'" "$TMP/err"
run bad-none 2 "$CMSIM" sweep -D k=1 && has_text bad-none "expected a TESTRUN" "$TMP/err"
run bad-two 2 "$CMSIM" sweep DemoRun Other && has_text bad-two "expected one TESTRUN" "$TMP/err"
run bad-needv 2 "$CMSIM" sweep DemoRun -D && has_text bad-needv "option -D needs a value" "$TMP/err"
run bad-mix 2 "$CMSIM" sweep --collect --index 0 DemoRun
[ -z "$(ls "$TMP" | grep '^DemoRun')" ] && ok || bad "bad syntax wrote results"
run help 0 "$CMSIM" sweep --help && has_text help "usage: cmsim sweep" "$TMP/out"
finish
