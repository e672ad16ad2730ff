/* test_params.c - declared parameter tables read from infofiles */
#include "params.h"
#include "test.h"

static const cmParam tab[] = {
    {"Body.mass", 1, NAN, 1, 1e5, "kg", 1.0, "mass"},
    {"Body.pos", 3, 0.0, -10, 10, "m", 1.0, "position"},
    {"Steer.Ang_max", 1, 540, 0, 1000, "deg", M_PI / 180, "max angle"},
    {"Brake.pWB2Trq", 4, 10.0, 0, 100, "Nm/bar", 1e-5, "torque per pressure"},
};

static cmiFile* rd(const char* text, cmiDiag* dg) {
  cmiFile* f = NULL;
  cmi_diagInit(dg);
  cmi_readMem("V", text, strlen(text), dg, &f);
  return f;
}

static void read_and_convert(void) {
  cmiDiag dg;
  cmiFile* f = rd("Body.mass = 1300\nSteer.Ang_max = 90\nX.Brake.pWB2Trq = 1 2 3 4\n", &dg);
  ENSURE(f != NULL);
  ENSURE(cmi_paramCount(tab, 4) == 9);
  double prm[9];
  ENSURE(cmi_readParams(f, "", tab, 4, prm, &dg) == 0);
  ENSURE(prm[0] == 1300);
  ENSURE(prm[1] == 0 && prm[2] == 0 && prm[3] == 0);   /* default */
  ENSURE_NEAR(prm[4], M_PI / 2, 1e-15);                 /* 90 deg in rad */
  ENSURE_NEAR(prm[5], 10 * 1e-5, 1e-20);                /* default, 10 Nm/bar = 1e-4 Nm/Pa */
  cmi_free(f);
  cmi_diagFree(&dg);
}

static void errors(void) {
  cmiDiag dg;
  cmiFile* f = rd("Body.pos = 1 2\nSteer.Ang_max = 2000\nBrake.pWB2Trq = 1 2 3 -4\n", &dg);
  ENSURE(f != NULL);
  double prm[9];
  ENSURE(cmi_readParams(f, "", tab, 4, prm, &dg) == -1);
  ENSURE_STR(cmi_diagText(&dg),
             "V: Body.mass: missing required key\n"
             "V:1: Body.pos: expected 3 values, got 2\n"
             "V:2: Steer.Ang_max: 2000 deg is outside the allowed range 0..1000\n"
             "V:3: Brake.pWB2Trq: -4 Nm/bar is outside the allowed range 0..100\n");
  cmi_free(f);
  cmi_diagFree(&dg);
}

const cmtTest test_params[] = {
    {"params.read_and_convert", read_and_convert},
    {"params.errors", errors},
    {NULL, NULL},
};
