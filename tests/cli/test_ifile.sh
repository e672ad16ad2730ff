#!/bin/sh
# test_ifile.sh - cmsim ifile keys|get|set|fmt|named, check, --help, --version
. tests/cli/lib.sh

run version 0 "$CMSIM" --version && has_text version "cmsim " "$TMP/out"
run help 0 "$CMSIM" --help && has_text help "cmsim ifile get" "$TMP/out"

# keys in file order
run keys 0 "$CMSIM" ifile keys data/Tire/DemoTire_MF52
printf 'FileIdent\nFileCreator\nDescription\nAdamsPropertyFile\nSide\nFLoadMax\nStandStill.cLong\nStandStill.cSide\n' > "$TMP/want"
same_text keys "$TMP/want" "$TMP/out"

# get: value, named value default and override, block, absent key
run get 0 "$CMSIM" ifile get data/Vehicle/DemoCar Body.pos && printf '1.10 0 0.52\n' > "$TMP/want" &&
  same_text get "$TMP/want" "$TMP/out"
run get-named 0 "$CMSIM" ifile get data/TestRun/DemoRun DrivMan.1.LatDyn &&
  printf 'Step 30 1 0.5 abs 1\n' > "$TMP/want" && same_text get-named "$TMP/want" "$TMP/out"
run get-override 0 "$CMSIM" ifile get -D '$SteerAngle=45' data/TestRun/DemoRun DrivMan.1.LatDyn &&
  printf 'Step 45 1 0.5 abs 1\n' > "$TMP/want" && same_text get-override "$TMP/want" "$TMP/out"
run get-raw 0 "$CMSIM" ifile get --raw data/TestRun/DemoRun DrivMan.1.LatDyn &&
  printf 'Step $SteerAngle=30 1 0.5 abs 1\n' > "$TMP/want" && same_text get-raw "$TMP/want" "$TMP/out"
run get-block 0 "$CMSIM" ifile get data/Vehicle/DemoCar SuspF.Damp_Push &&
  printf '0.0 0.0\n0.5 1250\n1.5 2500\n' > "$TMP/want" && same_text get-block "$TMP/want" "$TMP/out"
run get-absent 2 "$CMSIM" ifile get data/Vehicle/DemoCar No.Such.Key &&
  has_text get-absent "data/Vehicle/DemoCar: No.Such.Key: no such key" "$TMP/err"

# named values are listable
run named 0 "$CMSIM" ifile named data/TestRun/DemoRun
printf 'Speed\t80\tdata/TestRun/DemoRun:18\nSteerAngle\t30\tdata/TestRun/DemoRun:28\nBrake\t0.4\tdata/TestRun/DemoRun:31\n' > "$TMP/want"
same_text named "$TMP/want" "$TMP/out"

# set edits in place and keeps every other byte (CRLF file, comment, TAB separator)
printf '#INFOFILE1.1 - Do not remove this line!\r\n# note\r\nBody.mass =\t1100\r\nBody.pos = 1 0 0.5\r\nT:\r\n\t0 0\r\n' > "$TMP/car"
run set 0 "$CMSIM" ifile set "$TMP/car" Body.mass=1250 T=5 New.Key=a
printf '#INFOFILE1.1 - Do not remove this line!\r\n# note\r\nBody.mass =\t1250\r\nBody.pos = 1 0 0.5\r\nT = 5\r\nNew.Key = a\r\n' > "$TMP/want"
same_text set "$TMP/want" "$TMP/car"
run set-bad 2 "$CMSIM" ifile set "$TMP/car" 'bad key=1' && same_text set-bad-untouched "$TMP/want" "$TMP/car"
run set-invalid 2 "$CMSIM" ifile set "$TMP/car" "Body.pos=$(printf 'bad \377 byte')" &&
  has_text set-invalid "nothing written" "$TMP/err" && same_text set-invalid-untouched "$TMP/want" "$TMP/car"
ls "$TMP" | grep -q 'cmsim-tmp' && bad "set left a temporary file" || ok

# fmt: canonical form, and fmt of fmt is the same
run fmt 0 "$CMSIM" ifile fmt "$TMP/car"
printf '#INFOFILE1.1 (UTF-8) - Do not remove this line!\n# note\nBody.mass = 1250\nBody.pos = 1 0 0.5\nT = 5\nNew.Key = a\n' > "$TMP/want"
same_text fmt "$TMP/want" "$TMP/out"
cp "$TMP/out" "$TMP/fmt1"
run fmt2 0 "$CMSIM" ifile fmt "$TMP/fmt1" && same_text fmt-idempotent "$TMP/fmt1" "$TMP/out"

# check: the demo project, from the repository root and from elsewhere (built-in data)
run check 0 "$CMSIM" check DemoRun && has_text check "DemoRun: ok (3 files)" "$TMP/out"
run check-path 0 "$CMSIM" check data/TestRun/DemoRun
(cd "$TMP" && "$ROOT/$CMSIM" check DemoRun > out2 2>&1) && ok || bad "check from another folder"
run check-override 0 "$CMSIM" check -D 'Vehicle:Tire.0=DemoTire_MF52' -D '$Speed=30' DemoRun
run check-override-bad 2 "$CMSIM" check -D 'Vehicle:Tire.0=NoTire' DemoRun &&
  has_text check-override-bad "data/Vehicle/DemoCar: Tire.0: (set with -D) cannot find Tire 'NoTire'" "$TMP/err.n"
# semantic check: the car is built from the files, an unsupported kind is named
run check-kind 2 "$CMSIM" check -D Vehicle:SuspF.Spring.Kind=Magic DemoRun &&
  has_text check-kind "SuspF.Spring.Kind: (set with -D) kind 'Magic' is not supported (supported: Hookean)" "$TMP/err"
run check-mass 2 "$CMSIM" check -D Vehicle:Body.mass=abc DemoRun &&
  has_text check-mass "Body.mass: (set with -D) 'abc' is not a number" "$TMP/err"
# the unknown-key report: keys that no model reads, with their lines
run check-unused 0 "$CMSIM" check --unused -D Vehicle:Body.Colour=red DemoRun &&
  has_text check-unused "DemoCar: Body.Colour: warning: not read by any model of cmsim" "$TMP/err.n"
has_text check-unused-line "/data/Vehicle/DemoCar:8: RefPointInputSystem: warning: not read by any model of cmsim" "$TMP/err.n"
finish
