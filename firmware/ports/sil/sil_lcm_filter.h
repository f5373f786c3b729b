/* sil_lcm_filter.h - the kernel socket filters of the runner's udpm input (sil_lcm_input.h):
 * classic BPF programs over a UDP datagram that keep the runner's own LCM short messages
 * (ODOSIL_REPORT_*, ODOSIL_CAN0_TX, ODOSIL_LOCKSTEP_ACK, looped back by multicast) and the
 * wake-up channels (ODOSIL_TICK, ODOSIL_END) out of the data socket, and let only the wake-up
 * channels into the wake-up socket. Fragments and other channels pass the data socket and are
 * sorted in user space. Host only (Linux). */
#ifndef SIL_LCM_FILTER_H
#define SIL_LCM_FILTER_H

/* Attaches the data socket's filter (wake 0) or the wake-up socket's (wake 1) to `fd`: the
   result of setsockopt(SO_ATTACH_FILTER), 0 or -1. */
int sil_lcm_filter_attach(int fd, int wake);
/* Whether that filter does what it says here: on a loopback socket pair, of the channels
   sent exactly the expected ones pass, in order. 1 or 0. */
int sil_lcm_filter_works(int wake);
/* Removes a filter from `fd` (failure ignored: the socket then keeps it). */
void sil_lcm_filter_detach(int fd);

#endif
