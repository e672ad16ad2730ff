/* cli_sweep.h - cmsim sweep: one TestRun over a grid of -D values */
#ifndef CMSIM_CLI_SWEEP_H
#define CMSIM_CLI_SWEEP_H

/* cmsim sweep [OPTIONS] TESTRUN; exit 0 all variants completed, 1 some ended with a
 * simulation error, 2 bad usage or input errors */
int cli_sweep(int argc, char** argv);

#endif
