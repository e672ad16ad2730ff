#!/bin/sh
# test_engine_start.sh - DrivMan's Kl50 starts the car's engine (A.4 -> 8.3): a TestRun whose
# first maneuver says "Kl50=0" (no automatic start) stands with the engine off, the second
# maneuver cranks it for 2 s, and it then idles at the vehicle file's nIdle (the idle speed
# controller of DemoCar, ECU.ISCtrl) within 2 %; parked (the park brake: free wheels would let
# the MF force offsets SVx creep the car, docs/MODELS.md "The wheel spin step at low speed")
. tests/cli/lib.sh
mkdir -p "$TMP/p/Data/TestRun"
cat > "$TMP/p/Data/TestRun/KlStart" <<'TR'
#INFOFILE1.1 - Do not remove this line!
FileIdent = CarMaker-TestRun 3
Vehicle = DemoCar
DrivMan.Init.Velocity = 0
DrivMan.Init.GearNo = 0
DrivMan.nDMan = 2
DrivMan.0.TimeLimit = 1
DrivMan.0.LongDyn = Manual
DrivMan.0.BrakePark = 1 0 0 abs
DrivMan.0.Cmds:
	Kl50=0
DrivMan.1.TimeLimit = 6
DrivMan.1.LongDyn = Manual
DrivMan.1.BrakePark = 1 0 0 abs
DrivMan.1.Cmds:
	Kl50=1
	Time=2 Kl50=0
TR
run start 0 "$CMSIM" run -p "$TMP/p" -o "$TMP/o" -f csv --dtout 0.5 -q PT.Engine.on \
  -q PT.Engine.rotv -q PT.Engine.Starter -q Car.tx KlStart
nidle=$(awk -F= '$1 ~ /^PowerTrain.Engine.nIdle *$/ { gsub(/ /, "", $2); print $2 }' data/Vehicle/DemoCar)
[ -n "$nidle" ] && ok || bad "no PowerTrain.Engine.nIdle in data/Vehicle/DemoCar"
awk -F, -v nidle="$nidle" 'NR <= 2 { next }
{ t = $1; on = $2; w = $3; st = $4; x = $5 }
t < 1 && (on != 0 || st != 0) { print "engine on or cranking at t = " t; bad = 1 }
t >= 1.25 && t < 2.75 && st != 1 { print "not cranking at t = " t; bad = 1 }
t >= 3.5 && (on != 1 || st != 0) { print "not running at t = " t; bad = 1 }
(x > 0.01 || x < -0.01) { print "the car moved: " x " m at t = " t; bad = 1 }
END {
  want = nidle * 3.14159265358979 / 30
  if (w < 0.98 * want || w > 1.02 * want) { print "idle " w " rad/s, nIdle " want; bad = 1 }
  exit bad
}' "$TMP/o/KlStart.csv" > "$TMP/why" && ok || bad "engine start: $(cat "$TMP/why")"
finish
