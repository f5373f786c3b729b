/* sil_lcm_fifo.h - the runner's LCM input's queue of complete messages, in the publisher's
 * order (sil_lcm_input.h). Each entry: uint32 channel length, uint32 data length, the channel
 * and its NUL, the data, padded to 8 bytes; one buffer, grown by doubling. Host only. */
#ifndef SIL_LCM_FIFO_H
#define SIL_LCM_FIFO_H

#include <stddef.h>
#include <stdint.h>
#include "sil_lcm_input.h"

typedef struct
{
    uint8_t *buf;
    size_t cap, len, off;
} sil_lcm_fifo_t;

/* Appends one message (copied). 0, or -1 out of memory (the queue unchanged). */
int sil_lcm_fifo_push(sil_lcm_fifo_t *f, const char *ch, size_t chlen, const uint8_t *data, size_t datalen);
/* The oldest message in *ev (a view, valid until the next push): 1, or 0 if none. */
int sil_lcm_fifo_pop(sil_lcm_fifo_t *f, sil_lcm_event_t *ev);
/* Whether a message is waiting. */
int sil_lcm_fifo_pending(const sil_lcm_fifo_t *f);
/* Frees the buffer (the queue empty again). */
void sil_lcm_fifo_free(sil_lcm_fifo_t *f);

#endif
