/* dva.h - Direct Variable Access: timed overwriting of dictionary quantities (spec A.3).
 *
 * A write request names a quantity (by dictionary index, resolved at build time), a mode, a
 * duration in cycles and an access point. cm_dvaApply(v, d, ap) runs once per cycle at each
 * access point of the step loop and overwrites every active quantity of that access point
 * from its current value (the value the model computed this cycle, "orig" below):
 *
 *   Abs        value                    Off        orig + value
 *   Fac        orig * value             FacOff     orig * value + value2
 *   AbsRamp    (1-b)*orig + b*value     OffRamp    orig + b*value
 *   FacRamp    orig * ((1-b) + b*value) FacOffRamp orig * ((1-b) + b*value) + b*value2
 *
 * i.e. in the ramp modes the parameter fades linearly from its neutral value (orig for Abs,
 * 0 for an offset, 1 for a factor) to the target: b = min(1, k/nramp) at the k-th applied
 * cycle of the write (k = 1, 2, ...), b = 1 if nramp is 0. Full effect is reached at k = nramp
 * and then held until the duration ends.
 *
 * Duration: ncycles is the number of cm_dvaApply calls at the write's access point that
 * overwrite the quantity; the first is the next such call after cm_dvaWrite (so a write
 * issued in DrivMan for DM counts its own cycle; one issued in DrivMan for IO_In starts in
 * the next cycle). After the last one the write is gone and the model's own value shows
 * again. ncycles = -1: until released; 0: no write (it only cancels an earlier write to the
 * same quantity). ncycles has priority over nramp: a ramp longer than the duration is cut.
 *
 * Memory: one fixed table of `capacity` writes (default CM_DVA_CAPACITY = 64 simultaneous
 * writes, at most CM_DVA_MAXCAP) allocated by cm_dvaNew; nothing in this module allocates
 * after that, and nothing in the loop functions touches strings. */
#ifndef CMSIM_DVA_H
#define CMSIM_DVA_H

#include "dict.h"

#define CM_DVA_CAPACITY 64
#define CM_DVA_MAXCAP 65536

/* overwrite modes, spec A.3 (names as in the spec: cm_dvaModeName) */
typedef enum cmDvaMode {
  CM_DVA_ABS = 0,
  CM_DVA_OFF,
  CM_DVA_FAC,
  CM_DVA_FACOFF,
  CM_DVA_ABSRAMP,
  CM_DVA_OFFRAMP,
  CM_DVA_FACRAMP,
  CM_DVA_FACOFFRAMP,
  CM_DVA_NMODE
} cmDvaMode;

/* access points, spec A.3: after IO_In, before IO_Out, after DM (the Driving Manager) */
typedef enum cmDvaAp {
  CM_DVA_IO_IN = 0,
  CM_DVA_IO_OUT,
  CM_DVA_DM,
  CM_DVA_NAP
} cmDvaAp;

/* return codes (negative) */
enum {
  CM_DVA_OK = 0,
  CM_DVA_EINVAL = -1,         /* NULL, bad mode/access point/index, ncycles < -1, nramp < 0,
                               * value not finite */
  CM_DVA_EFULL = -2,          /* all `capacity` writes are active */
  CM_DVA_EARGS = -3,          /* cm_dvaWriteArgs: wrong number of extra arguments for the
                               * mode, or nCyclesRamp not a non-negative integer */
  CM_DVA_ENOENT = -4,         /* release: no active write for that quantity */
  CM_DVA_EQIDX = -5           /* apply: a write named an index the dictionary lacks
                               * (that write was dropped) */
};

typedef struct cmDva cmDva;

/* build time: table for capacity writes (<= 0: CM_DVA_CAPACITY); NULL if capacity >
 * CM_DVA_MAXCAP or out of memory. cm_dvaFree(NULL) is fine. */
cmDva* cm_dvaNew(int capacity);
void cm_dvaFree(cmDva* v);
int cm_dvaCapacity(const cmDva* v);

/* name <-> enum, exact spelling of spec A.3 ("Abs", "FacOffRamp", "IO_In", "IO_Out", "DM");
 * FromName returns -1 for an unknown name; Name returns NULL for a bad value */
int cm_dvaModeFromName(const char* name);
int cm_dvaApFromName(const char* name);
const char* cm_dvaModeName(cmDvaMode mode);
const char* cm_dvaApName(cmDvaAp ap);

/* 1 for AbsRamp, OffRamp, FacRamp, FacOffRamp */
int cm_dvaIsRamp(cmDvaMode mode);

/* request a write of quantity qidx (replaces any active write of qidx, whatever its access
 * point). value: the absolute value, offset or factor; value2: the offset of FacOff and
 * FacOffRamp (ignored otherwise); nramp: ramp length of the *Ramp modes (ignored otherwise).
 * Returns CM_DVA_OK, CM_DVA_EINVAL or CM_DVA_EFULL. No allocation. */
int cm_dvaWrite(cmDva* v, int qidx, cmDvaMode mode, double value, double value2, long ncycles,
                long nramp, cmDvaAp ap);

/* the same from the positional arguments of the DVAwr command, spec A.3
 * `DVAwr <Quant> <Mode> <nCycles> <Val> [Val2] [nCyclesRamp]`: extra[0..nextra) are the
 * values after <Val>. Abs/Off/Fac take none; FacOff takes Val2 = offset; AbsRamp, OffRamp,
 * FacRamp take Val2 = nCyclesRamp; FacOffRamp takes Val2 = offset and nCyclesRamp.
 * nCyclesRamp must be a non-negative integer (3000.0 is fine). */
int cm_dvaWriteArgs(cmDva* v, int qidx, cmDvaMode mode, cmDvaAp ap, long ncycles, double val,
                    const double* extra, int nextra);

/* end the write of qidx (CM_DVA_OK or CM_DVA_ENOENT) / all writes (DVArel *). The quantity
 * is not restored: the model's next value shows. */
int cm_dvaRelease(cmDva* v, int qidx);
void cm_dvaReleaseAll(cmDva* v);

/* number of active writes; 1 if qidx has an active write */
int cm_dvaCount(const cmDva* v);
int cm_dvaActive(const cmDva* v, int qidx);

/* step loop, once per cycle at access point ap: overwrite the quantities of ap's writes and
 * count their cycles. Returns the number of quantities written, or CM_DVA_EQIDX /
 * CM_DVA_EINVAL. */
/* cm_dvaApply is cm_dvaApplyAll behind an inline test: with no active write (the common
 * case) the step loop's call is a load and a compare. struct cmDva begins with its head, so
 * a table may be read through a pointer to it (C11 6.7.2.1) */
struct cmDvaHead { int n; };
int cm_dvaApplyAll(cmDva* v, cmDict* d, cmDvaAp ap);
static inline int cm_dvaApply(cmDva* v, cmDict* d, cmDvaAp ap) {
  if (v && d && (unsigned)ap < CM_DVA_NAP && ((const struct cmDvaHead*)(void*)v)->n == 0)
    return 0;                 /* what cm_dvaApplyAll returns without active writes */
  return cm_dvaApplyAll(v, d, ap);
}

/* short English text of a CM_DVA_* code */
const char* cm_dvaStrError(int code);

#endif
