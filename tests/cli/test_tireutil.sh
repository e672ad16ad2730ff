#!/bin/sh
# test_tireutil.sh - tireutil curve (MF 5.2 numbers by hand) and Tydex import
. tests/cli/lib.sh
# tireutil sits beside cmsim; make test builds only cmsim, so build it here if needed
bindir=$(dirname "$CMSIM")
TIREUTIL=${TIREUTIL:-$bindir/tireutil}
[ -x "$TIREUTIL" ] || ${MAKE:-make} -s "$TIREUTIL" > /dev/null 2>&1
if [ ! -x "$TIREUTIL" ]; then bad "$TIREUTIL not built (make $TIREUTIL)"; finish; exit 1; fi
CORPUS=${CMSIM_CORPUS:-../shared/corpus/carmaker}

# a tire with only longitudinal coefficients: Fx at one point evaluated by hand below
cat > "$TMP/t.tir" <<'TIR'
[MODEL]
PROPERTY_FILE_FORMAT = 'MF_05'
FITTYP = 5
TYRESIDE = 'LEFT'
[DIMENSION]
UNLOADED_RADIUS = 0.3
[VERTICAL]
VERTICAL_STIFFNESS = 200000
FNOMIN = 4000
[LONGITUDINAL_COEFFICIENTS]
PCX1 = 1.6
PDX1 = 1.1
PDX2 = -0.1
PEX1 = 0.2
PEX2 = 0.1
PEX3 = 0.05
PEX4 = 0.1
PKX1 = 20
PKX2 = 1
PKX3 = 0.5
PHX1 = 0.001
PHX2 = 0.0005
PVX1 = 0.01
PVX2 = 0.005
TIR
run curve 0 "$TIREUTIL" curve "$TMP/t.tir" --fz 5000 --kappa 0.05 --vx 20 &&
  has_text curve-header "Fz.In,alpha.In,kappa.In,gamma.In,vx.In,Fx,Fy,Fz,Mx,My,Mz" "$TMP/out"
[ "$(sed -n 2p "$TMP/out" | cut -d, -f1-6)" = "N,rad,-,rad,m/s,N" ] && ok || bad "curve: units line"
# MF 5.2 pure Fx (EQ 107-116) at Fz = 5000 N, kappa = 0.05, written out again here
want=$(awk 'BEGIN { fz = 5000; f0 = 4000; k = 0.05; d = (fz - f0) / f0; C = 1.6
  D = (1.1 - 0.1 * d) * fz; K = fz * (20 + d) * exp(0.5 * d); B = K / (C * D)
  x = k + 0.001 + 0.0005 * d; E = (0.2 + 0.1 * d + 0.05 * d * d) * (1 - 0.1)
  bx = B * x; printf "%.10g", D * sin(C * atan2(bx - E * (bx - atan2(bx, 1)), 1)) + fz * (0.01 + 0.005 * d) }')
got=$(sed -n 3p "$TMP/out" | cut -d, -f6)
awk -v a="$got" -v b="$want" 'BEGIN { exit !(a - b < 1e-6 && b - a < 1e-6) }' && ok ||
  bad "curve: Fx $got, hand evaluation $want"
[ "$(sed -n 3p "$TMP/out" | cut -d, -f12)" = "0.05" ] && ok || bad "curve: slip column"
# 2 loads x 2 cambers x 3 slip angles x 2 kappas, plus the two header lines
run grid 0 "$TIREUTIL" curve "$TMP/t.tir" --fz 3000,5000 --alpha -2:2:3 --kappa 0:0.1:2 \
  --gamma 0,1 --vx 15
[ "$(wc -l < "$TMP/out")" -eq 26 ] && ok || bad "grid: $(wc -l < "$TMP/out") lines"
# angles in deg on the command line, rad in the output
[ "$(sed -n 3p "$TMP/out" | cut -d, -f2)" = "-0.03490658504" ] && ok || bad "grid: alpha in rad"
run bad-range 2 "$TIREUTIL" curve "$TMP/t.tir" --alpha 1:2 && has_text bad-range "A:B:N" "$TMP/err"
run bad-fz 2 "$TIREUTIL" curve "$TMP/t.tir" --fz 1,x && has_text bad-fz "'x' is not a number" "$TMP/err"
run no-tire 2 "$TIREUTIL" curve "$TMP/none.tir"

# RT-Tire curves: the small fixture's tables (Fy rows 2 (FYW + 10) + 5 of small.tdx: at
# 1000 N, 2 deg: 2 (-500 + 10) + 5 = -975 N; Mz 10 Nm), mounted as fitted (right); on the
# left the model mirrors: Fy(alpha) = -Fy_right(-alpha), the single-point section holds
"$TIREUTIL" -if tests/tydex/small.tdx -of "$TMP/rt.tire" 2> /dev/null
run rt-curve 0 "$TIREUTIL" curve "$TMP/rt.tire" --fz 1000 --alpha 2
[ "$(sed -n 3p "$TMP/out" | cut -d, -f7,11)" = "-975,10" ] && ok ||
  bad "rt-curve: Fy,Mz $(sed -n 3p "$TMP/out" | cut -d, -f7,11), want -975,10"
run rt-left 0 "$TIREUTIL" curve "$TMP/rt.tire" --fz 1000 --alpha 2 --side left
[ "$(sed -n 3p "$TMP/out" | cut -d, -f7,11)" = "975,-10" ] && ok ||
  bad "rt-left: Fy,Mz $(sed -n 3p "$TMP/out" | cut -d, -f7,11), want 975,-10"
# Fx at 2000 N, below the only section (3000 N): proportional to Fz, 2500 * 2/3 at 10 %;
# roll resistance TrqLoad: My = -0.015 Fz KinRollRadius = -9 Nm
run rt-fx 0 "$TIREUTIL" curve "$TMP/rt.tire" --fz 2000 --kappa 0.1
[ "$(sed -n 3p "$TMP/out" | cut -d, -f6,10)" = "1666.666667,-9" ] && ok ||
  bad "rt-fx: Fx,My $(sed -n 3p "$TMP/out" | cut -d, -f6,10), want 1666.666667,-9"

# tire kinds cmsim does not run: one specific message each at the FileIdent line, exit 2
for k in tametire:TameTire tass_mf:TASS_MF tno_mf62:TNO_MF62 swift:"tire model 'Swift'" \
         vehicle:"not a tire file: FileIdent is 'CarMaker-Car'"; do
  f=${k%%:*}; msg=${k#*:}
  run "kind-$f" 2 "$TIREUTIL" curve "tests/bad/tire/$f" &&
    has_text "kind-$f" "tests/bad/tire/$f:2: FileIdent: $msg" "$TMP/err"
done
run kind-binonly 2 "$TIREUTIL" curve tests/bad/tire/rt_binonly &&
  has_text kind-binonly "rt_binonly:5: BinFName: the binary RT-Tire characteristics" "$TMP/err"
has_text kind-binonly-howto "tireutil import FILE.tdx" "$TMP/err"

# the car builder takes the same decision: cmsim check names the tire file and its kind
run check-tametire 2 "$CMSIM" check DemoRun -D "Tire.0=$ROOT/tests/bad/tire/tametire" &&
  has_text check-tametire "tests/bad/tire/tametire:2: FileIdent: TameTire" "$TMP/err"

# a tire without vertical stiffness, mounted on the car and on the trailer (one check of
# cmi_wheelTireMount for both): the tire file, the key and the reason, exit 2
mkdir -p "$TMP/ns/Data/Tire"
sed 's/^VERTICAL_STIFFNESS *=.*/VERTICAL_STIFFNESS = 0/' data/Tire/MagicFormula52_Paramerters.tir \
  > "$TMP/ns/Data/Tire/nostiff.tir"
sed 's/^AdamsPropertyFile = .*/AdamsPropertyFile = nostiff.tir/' data/Tire/DemoTire_MF52 \
  > "$TMP/ns/Data/Tire/NoStiff"
for c in "DemoRun Tire.1" "DemoTrailerLC Trailer:Tire.1"; do
  set -- $c
  run "nostiff-$1" 2 "$CMSIM" check -p "$TMP/ns" "$1" -D "$2=NoStiff" &&
    has_text "nostiff-$1" "$TMP/ns/Data/Tire/NoStiff: VERTICAL_STIFFNESS: the tire needs UNLOADED_RADIUS and VERTICAL_STIFFNESS > 0" "$TMP/err"
done

# import: a fixture with NOTAVAIL, two channel blocks, % and deg units
cp tests/tydex/small.tdx "$TMP/small.tdx"
run import 0 "$TIREUTIL" "$TMP/small.tdx" &&
  has_text import-warn "1 measured rows left out" "$TMP/err"
has_text import-ident "FileIdent = CarMaker-Tire-RTTire 3" "$TMP/small"
has_text import-side "Side = right" "$TMP/small"
run import-get 0 "$CMSIM" ifile get "$TMP/small" Radial.Stiffness KinRollRadius StandStill.cSide
printf '250000\n0.3\n0.3\n' > "$TMP/want"
same_text import-values "$TMP/want" "$TMP/out"
run import-check 0 "$CMSIM" ifile keys "$TMP/small" && has_text import-table "LongFrc.Data" "$TMP/out"
run import-of 0 "$TIREUTIL" import -if tests/tydex/crlf.tdx -of "$TMP/crlf.rt"
grep -v CreateArgs "$TMP/crlf.rt" | sed 's/crlf.tdx/small.tdx/' > "$TMP/a"
grep -v CreateArgs "$TMP/small" > "$TMP/b"
same_text import-crlf "$TMP/b" "$TMP/a"
ls "$TMP" | grep -q tmp && bad "import left temporary files" || ok

# bad input: path:line: message, exit 2, no output file
run badnum 2 "$TIREUTIL" -if tests/tydex/badnum.tdx -of "$TMP/bad.rt" &&
  has_text badnum "tests/tydex/badnum.tdx:41: FYW: bad number '-5O0.00'" "$TMP/err"
run truncated 2 "$TIREUTIL" -if tests/tydex/truncated.tdx -of "$TMP/bad.rt" &&
  has_text truncated "truncated.tdx:40: no **END: the file is truncated" "$TMP/err"
run nochan 2 "$TIREUTIL" -if tests/tydex/nochannels.tdx -of "$TMP/bad.rt" &&
  has_text nochan "no characteristic" "$TMP/err"
[ -e "$TMP/bad.rt" ] && bad "a failed import wrote its output" || ok
run nosuffix 2 "$TIREUTIL" "$TMP/t.tir" && has_text nosuffix "give the output file with -of" "$TMP/err"
run usage 2 "$TIREUTIL"
run help 0 "$TIREUTIL" --help

# the corpus: every .tdx imports and reads back
if [ -d "$CORPUS" ]; then
  find "$CORPUS" -name '*.tdx' | sort > "$TMP/list"
  i=0
  while IFS= read -r f; do
    i=$((i + 1))
    run "corpus-$i" 0 "$TIREUTIL" -if "$f" -of "$TMP/c$i" &&
      run "corpus-$i-read" 0 "$CMSIM" ifile get "$TMP/c$i" Radial.Stiffness
  done < "$TMP/list"
  [ "$i" -ge 6 ] && ok || bad "corpus: $i .tdx files, expected 6"
fi
finish
