/* sil_lcm_input.h - the runner's live LCM input (odosil-fw-runner --in-lcm URL).
 * Host only. See docs/interfaces.md, "Live transport: LCM".
 *
 * Events of the event stream are received on their channels (ODOSIL_* except the runner's
 * own: ODOSIL_REPORT_*, ODOSIL_*_TX, ODOSIL_LOCKSTEP_ACK) and handed out one by one, in the
 * publisher's order, as views of the message (channel, data), so the runner treats them
 * exactly as events read from a pipe; --record writes the same bytes the plant writes to a
 * pipe (the LCM-log timestamp of an event is the message's t_ns / 1000: every event-stream
 * type starts with int64_t t_ns).
 *
 * udpm:// is read from a socket of this module's own, in the caller's thread (no liblcm
 * receive thread): every datagram waiting is taken with one recvmmsg(2), the LCM UDP
 * multicast framing (short messages and fragments) is decoded here, and a kernel socket
 * filter keeps the runner's own messages (which multicast loops back) out of the socket.
 * Each publisher's LCM sequence numbers are checked: a datagram that overtook another is
 * put back in order, and a missing one (lost in the kernel, e.g. a full receive buffer) is
 * an error naming the publisher and the sequence number, never a silent difference.
 * liblcm only publishes. On udpm:// the runner is the lockstep follower: it announces itself
 * (ODOSIL_LOCKSTEP_ACK, cycle 0) until the first event arrives, acknowledges each tick after
 * its reports are published, and stops at ODOSIL_END. Other providers (file://, a log played
 * by liblcm; memq://) are read through liblcm; the stream ends at the end of the file and
 * there is no lockstep.
 *
 * Made of: sil_lcm_input.c (this interface: channel selection, order, record, lockstep, end),
 * sil_lcm_fifo.c (the queue of complete messages), sil_lcm_udpm.c (the udpm:// receive path:
 * sockets, LCM framing, fragment reassembly, sequence numbers), sil_lcm_filter.c (the kernel
 * filters), sil_lcm_wire.c (the framing constants and the error record they share). Tested
 * against liblcm's own publisher: tests/firmware/test_sil_lcm_input.c. */
#ifndef SIL_LCM_INPUT_H
#define SIL_LCM_INPUT_H

#include <stddef.h>
#include <stdint.h>

typedef struct sil_lcm_input sil_lcm_input_t;

/** One event: `channel` is NUL-terminated; valid until the next sil_lcm_input_next(). */
typedef struct
{
    const char *channel;
    size_t channellen;
    const uint8_t *data;
    int datalen;
} sil_lcm_event_t;

/** Opens the input for `url` and, if `record_path` is not NULL, the record log.
 *  `timeout_s`: longest wait for an event (the first one included). NULL on failure
 *  with the reason in err. */
sil_lcm_input_t *sil_lcm_input_open(const char *url, const char *record_path, double timeout_s, char *err,
                                    size_t errlen);
/** The next event in *ev: 1; the stream ended normally: 0; it could not go on: -1 (reason
 *  in err). */
int sil_lcm_input_next(sil_lcm_input_t *in, sil_lcm_event_t *ev, char *err, size_t errlen);
/** Acknowledges tick `cycle` at `t_ns` (udpm:// only; a no-op otherwise). Returns 0 or -1. */
int sil_lcm_input_ack(sil_lcm_input_t *in, int64_t cycle, int64_t t_ns);
/** Publishes one of the runner's own messages (reports, transmitted frames). Returns 0 or -1. */
int sil_lcm_input_publish(sil_lcm_input_t *in, const char *channel, const void *data, int len);
/** Whether the kernel filter keeps the runner's own messages out of its udpm socket (else
 *  they are read and dropped here). */
int sil_lcm_input_kernel_filter(const sil_lcm_input_t *in);
/** Closes everything; returns -1 if the record could not be written completely. */
int sil_lcm_input_close(sil_lcm_input_t *in);

#endif
