/* cm_types.h - basic types shared by every core module */
#ifndef CMSIM_CM_TYPES_H
#define CMSIM_CM_TYPES_H

/* storage type of a quantity in the data dictionary and in result files */
typedef enum cmtQType {
  CM_QDOUBLE = 0,             /* double (most quantities) */
  CM_QFLOAT,                  /* float */
  CM_QINT,                    /* int (e.g. CycleNo, gear number) */
  CM_QUCHAR                   /* unsigned char (switches) */
} cmtQType;

/* one quantity as seen by writers: what to sample and how to name it */
typedef struct cmColumn {
  const char* name;           /* e.g. "Car.vx" */
  const char* unit;           /* e.g. "m/s"; "" if none */
  cmtQType type;              /* type of *ptr */
  const void* ptr;            /* sampled at every output row */
} cmColumn;

#endif
