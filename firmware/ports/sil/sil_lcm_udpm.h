/* sil_lcm_udpm.h - the runner's udpm:// receive path (sil_lcm_input.h): sockets of its own
 * joined to the URL's group and port, read in the caller's thread (no liblcm receive thread),
 * every datagram waiting taken with one recvmmsg(2); LCM's UDP multicast framing decoded here
 * (short messages, and fragments reassembled); each publisher's LCM sequence numbers checked,
 * a datagram that overtook another put back in order, a missing one an error naming the
 * publisher and the number. Complete messages go to the caller's `deliver`, in each
 * publisher's order. With working kernel filters (sil_lcm_filter.h) a second, wake-up socket
 * takes ODOSIL_TICK and ODOSIL_END. Host only (Linux). */
#ifndef SIL_LCM_UDPM_H
#define SIL_LCM_UDPM_H

#include <stddef.h>
#include <stdint.h>
#include "sil_lcm_wire.h"

typedef struct sil_lcm_udpm sil_lcm_udpm_t;

/* Receives one complete message (channel without its NUL, data): both valid during the call. */
typedef void (*sil_lcm_deliver_t)(void *user, const char *ch, size_t chlen, const uint8_t *data, size_t datalen);

/* Opens the sockets for `url` (udpm://GROUP:PORT?recv_buf_size=N...). Later failures are
   recorded in *fail (the first reason kept). NULL on failure with the reason in err. */
sil_lcm_udpm_t *sil_lcm_udpm_open(const char *url, sil_lcm_deliver_t deliver, void *user, sil_lcm_err_t *fail,
                                  char *err, size_t errlen);
/* Takes every datagram waiting on the sockets (no wait) and delivers the messages completed:
   the number of datagrams read (> 0), 0 none, -1 failed (recorded). */
int sil_lcm_udpm_receive(sil_lcm_udpm_t *u);
/* Whether messages are held behind a missing one at `now_s` (sil_lcm_now_s()): 1, 0 none; -1
   the oldest gap is older than its timeout: that message is lost (recorded). */
int sil_lcm_udpm_gap(sil_lcm_udpm_t *u, double now_s);
/* Waits up to wait_ms for a datagram on the wake-up socket (on the data socket too without one,
   or while `gap_open`): poll(2)'s result. */
int sil_lcm_udpm_wait(sil_lcm_udpm_t *u, int gap_open, int wait_ms);
/* Whether the kernel filters keep the runner's own messages out (the wake-up socket is open). */
int sil_lcm_udpm_kernel_filter(const sil_lcm_udpm_t *u);
/* Closes the sockets, frees what was held. NULL is a no-op. */
void sil_lcm_udpm_close(sil_lcm_udpm_t *u);

#endif
