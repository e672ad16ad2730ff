/* cli_kc.h - cmsim kc: the virtual K&C rig (kinematic curves of a vehicle's suspensions) */
#ifndef CMSIM_CLI_KC_H
#define CMSIM_CLI_KC_H

/* cmsim kc [OPTIONS] VEHICLE; exit 0 written, 2 bad usage or bad input */
int cli_kc(int argc, char** argv);

#endif
