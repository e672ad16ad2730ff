#!/bin/sh
# test_kc.sh - cmsim kc, the virtual K&C rig, on the demo car's Linear2D kinematics
. tests/cli/lib.sh

# col NAME FILE: the values of one CSV column (by header name), one a line
col() { awk -F, -v n="$1" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == n) c = i; next } { print $c }' "$2"; }
# row SUSP SIDE Q0 Q1 COLUMN FILE: one value
val() {
  awk -F, -v s="$1" -v w="$2" -v q0="$3" -v q1="$4" -v n="$5" '
    NR == 1 { for (i = 1; i <= NF; i++) if ($i == n) c = i; next }
    $1 == s && $2 == w && $3 + 0 == q0 + 0 && $4 + 0 == q1 + 0 { print $c }' "$6"
}
# near NAME GOT WANT: |got - want| <= 1e-12
near() {
  if awk -v g="$2" -v w="$3" 'BEGIN { d = g - w; exit !(g != "" && d <= 1e-12 && d >= -1e-12) }'; then ok
  else bad "$1: got '$2', expected $3"; fi
}

hdr='susp,side,q0,q1,tx,ty,tz,rx,ry,rz,lSpring,lDamp,lBuf,lStabi,dlSpring_dq0,dlDamp_dq0,dlBuf_dq0,dlStabi_dq0,FSpring,FzSpring,cWheel'

# default: all four wheels, 17 points each, one header line
run all 0 "$CMSIM" kc DemoCar &&
  { [ "$(head -1 "$TMP/out")" = "$hdr" ] && ok || bad "header: $(head -1 "$TMP/out")"; }
[ "$(wc -l < "$TMP/out")" -eq $((1 + 4 * 17)) ] && ok || bad "all: $(wc -l < "$TMP/out") lines"
cp "$TMP/out" "$TMP/all.csv"

# toe from SuspF.Kin.0.L.rz = 0.0 0.13 5.0: rz0 + drz/dq0 * 0.05 = 0.13 * 0.05
rz=$(awk 'BEGIN { printf "%.17g", 0.0 + 0.13 * 0.05 }')
near toe-left "$(val SuspF left 0.05 0 rz "$TMP/all.csv")" "$rz"
# the right wheel is the mirror image: rz (and rx, ty) change sign
near toe-right "$(val SuspF right 0.05 0 rz "$TMP/all.csv")" "-$rz"
near camber-left "$(val SuspF left 0.05 0 rx "$TMP/all.csv")" 0.0125
near camber-right "$(val SuspF right 0.05 0 rx "$TMP/all.csv")" -0.0125
near tz-left "$(val SuspF left 0.05 0 tz "$TMP/all.csv")" 0.05
# the spring: l = -tz, so installation ratio -1, wheel rate = the spring rate
near ratio "$(val SuspF left 0.05 0 dlSpring_dq0 "$TMP/all.csv")" -1
near rate-f "$(val SuspF left 0.05 0 cWheel "$TMP/all.csv")" 28000
near rate-r "$(val SuspR right 0 0 cWheel "$TMP/all.csv")" 24000
near force-f "$(val SuspF left 0.05 0 FSpring "$TMP/all.csv")" "$(awk 'BEGIN { print 28000 * (0.11 + 0.05) }')"

# a rack travel sweep: the toe gradient over q1 is the third coefficient, 5.0 rad/m
run q1 0 "$CMSIM" kc --susp F --side left --q0 0:0:1 --q1 -0.01:0.01:3 -o "$TMP/q1.csv" DemoCar &&
  [ ! -s "$TMP/out" ] && ok || bad "q1: -o still wrote to stdout"
[ "$(wc -l < "$TMP/q1.csv")" -eq 4 ] && ok || bad "q1: $(wc -l < "$TMP/q1.csv") lines"
lo=$(val SuspF left 0 -0.01 rz "$TMP/q1.csv")
hi=$(val SuspF left 0 0.01 rz "$TMP/q1.csv")
near q1-grad "$(awk -v a="$lo" -v b="$hi" 'BEGIN { printf "%.17g", (b - a) / 0.02 }')" 5.0

# selection: one suspension, one side
run sel 0 "$CMSIM" kc --susp R --side right --q0 -0.01:0.01:5 data/Vehicle/DemoCar &&
  { [ "$(col susp "$TMP/out" | sort -u)" = "SuspR" ] && [ "$(col side "$TMP/out" | sort -u)" = "right" ] &&
    [ "$(wc -l < "$TMP/out")" -eq 6 ] && ok || bad "sel: wrong rows"; }

# overrides: a bare KEY and Vehicle:KEY both go to the vehicle file
run ovr 0 "$CMSIM" kc --susp F --side left --q0 0.05:0.05:1 -D 'SuspF.Kin.0.L.rz=0 0.2 5' DemoCar &&
  near ovr "$(val SuspF left 0.05 0 rz "$TMP/out")" 0.01
run ovr-cls 0 "$CMSIM" kc --susp F --side left --q0 0.05:0.05:1 -D 'Vehicle:SuspF.Spring=30000' DemoCar &&
  near ovr-cls "$(val SuspF left 0.05 0 cWheel "$TMP/out")" 30000
# a load without compliance models moves nothing
run load 0 "$CMSIM" kc --susp F --side left --q0 0.05:0.05:1 --load 0,1000,0,0,0,0 DemoCar &&
  near load "$(val SuspF left 0.05 0 rz "$TMP/out")" "$rz"

# bad usage: exit 2 with a message
run bad-susp 2 "$CMSIM" kc --susp X DemoCar && has_text bad-susp "--susp: expected F or R" "$TMP/err"
run bad-side 2 "$CMSIM" kc --side middle DemoCar && has_text bad-side "--side: expected left or right" "$TMP/err"
run bad-q0 2 "$CMSIM" kc --q0 0:1 DemoCar && has_text bad-q0 "--q0: expected FROM:TO:N" "$TMP/err"
run bad-n 2 "$CMSIM" kc --q0 0:1:0 DemoCar && has_text bad-n "--q0: N must be" "$TMP/err"
run bad-load 2 "$CMSIM" kc --load 1,2,3 DemoCar && has_text bad-load "--load: expected six numbers" "$TMP/err"
run bad-q1r 2 "$CMSIM" kc --susp R --q1 0:0.01:2 DemoCar && has_text bad-q1r "applies to SuspF only" "$TMP/err"
run bad-cls 2 "$CMSIM" kc -D Tire.0:x=1 DemoCar && has_text bad-cls "kc reads only the vehicle file" "$TMP/err"
run bad-opt 2 "$CMSIM" kc --frobnicate DemoCar && has_text bad-opt "unknown option '--frobnicate'" "$TMP/err"
run no-veh 2 "$CMSIM" kc && has_text no-veh "no VEHICLE given" "$TMP/err"
run two-veh 2 "$CMSIM" kc DemoCar DemoCar && has_text two-veh "one VEHICLE only" "$TMP/err"
run miss-val 2 "$CMSIM" kc DemoCar --q0 && has_text miss-val "--q0 needs a value" "$TMP/err"
run no-such 2 "$CMSIM" kc NoSuchCar && has_text no-such "cannot find Vehicle 'NoSuchCar'" "$TMP/err"
run help 0 "$CMSIM" kc --help && has_text help "usage: cmsim kc" "$TMP/out"

# kinematics only by FName, the parameter set absent: a clear "not found", nothing written
run fname 2 "$CMSIM" kc -o "$TMP/f.csv" tests/bad/proj/Data/Vehicle/HalfCar &&
  has_text fname "SuspF.Kin.0.FName: parameter set 'Examples/McPherson_FrontAxle.skc' not found in Data/Chassis" "$TMP/err"
[ -e "$TMP/f.csv" ] && bad "fname: wrote a file" || ok
corpus=$ROOT/../shared/corpus/carmaker/IPGAutomotiveIndiaCM__CM_Project_cSimulation/Data/Vehicle/DemoCar1
if [ -f "$corpus" ]; then
  run corpus 2 "$CMSIM" kc "$corpus" && has_text corpus "not found in Data/Chassis" "$TMP/err"
  # its rear axle is Linear2D: that one sweeps
  run corpus-r 0 "$CMSIM" kc --susp R --q0 0:0:1 "$corpus"
fi

finish
