/* cli_diff.h - cmsim diff: compare two result files (ERG, CSV, csv.gz) */
#ifndef CMSIM_CLI_DIFF_H
#define CMSIM_CLI_DIFF_H

/* cmsim diff [OPTIONS] A B; exit 0 within tolerance, 1 differs, 2 cannot compare */
int cli_diff(int argc, char** argv);

#endif
