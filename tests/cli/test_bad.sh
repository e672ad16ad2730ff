#!/bin/sh
# test_bad.sh - every fixture in tests/bad/ gives exactly its expected message,
# exit status 2, and nothing on stdout.
. tests/cli/lib.sh

for f in tests/bad/*.info tests/bad/*.bin; do
  exp=${f%.*}.err
  [ -f "$exp" ] || { bad "$f: no expected message file $exp"; continue; }
  if run "$f" 2 "$CMSIM" ifile keys "$f"; then
    same_text "$f" "$exp" "$TMP/err.n"
    [ -s "$TMP/out" ] && bad "$f: wrote to stdout" || ok
  fi
done

# generated: a 1 MiB line, and an empty file (which is a valid, empty infofile)
{ printf 'FileIdent = CarMaker-Car 10\nDescription = '; head -c 1048576 /dev/zero | tr '\0' x; printf '\n'; } > "$TMP/long.info"
run long-line 2 "$CMSIM" ifile keys "$TMP/long.info" &&
  has_text long-line "long.info:2: line is longer than 65536 bytes" "$TMP/err"
: > "$TMP/empty.info"
run empty-file 0 "$CMSIM" ifile keys "$TMP/empty.info"

# non-infofiles of the real kinds
run tir 2 "$CMSIM" ifile keys data/Tire/MagicFormula52_Paramerters.tir &&
  has_text tir "MagicFormula52_Paramerters.tir:1: not an infofile: this is an ADAMS tire property file" "$TMP/err"
run missing-file 2 "$CMSIM" ifile keys tests/bad/does-not-exist &&
  has_text missing-file "tests/bad/does-not-exist: cannot open: No such file or directory" "$TMP/err"
run directory 2 "$CMSIM" ifile keys tests/bad &&
  has_text directory "tests/bad: read error (is it a folder?)" "$TMP/err"

# references that do not resolve: every place tried is named
run missing-refs 2 "$CMSIM" check -p tests/bad/proj MissingRefs
cat > "$TMP/want" <<'EOT'
tests/bad/proj/Data/TestRun/MissingRefs:5: Tire.0: cannot find Tire 'NoSuchTire' (tried: tests/bad/proj/Data/Tire/NoSuchTire, @ROOT@/data/Tire/NoSuchTire)
tests/bad/proj/Data/TestRun/MissingRefs:7: Road.FName: cannot find Road 'nowhere.rd5' (tried: tests/bad/proj/Data/Road/nowhere.rd5, @ROOT@/data/Road/nowhere.rd5)
tests/bad/proj/Data/Tire/LinkTire:2: AdamsPropertyFile: cannot find file 'Pacejka/missing.tir' (tried: tests/bad/proj/Data/Tire/Pacejka/missing.tir)
tests/bad/proj/Data/Vehicle/HalfCar:6: SuspF.Kin.0.FName: cannot find Chassis 'Examples/McPherson_FrontAxle.skc' (tried: tests/bad/proj/Data/Chassis/Examples/McPherson_FrontAxle.skc, @ROOT@/data/Chassis/Examples/McPherson_FrontAxle.skc)
EOT
sort "$TMP/err.n" > "$TMP/err.s"
sort "$TMP/want" > "$TMP/want.s"
same_text missing-refs "$TMP/want.s" "$TMP/err.s"

# usage errors are exit status 2 with a message
run bad-D 2 "$CMSIM" check -D 'Car:Body.mass=1' DemoRun &&
  has_text bad-D "unknown class 'Car'" "$TMP/err"
run no-args 2 "$CMSIM"
run unknown-sub 2 "$CMSIM" ifile frob x &&
  has_text unknown-sub "unknown subcommand 'frob'" "$TMP/err"
run no-testrun 2 "$CMSIM" check NoSuchRun &&
  has_text no-testrun "NoSuchRun: no such file or TestRun (tried: " "$TMP/err"
finish
