/* sil_lcm_wire.h - what the pieces of the runner's LCM input share (sil_lcm_input.h): LCM's
 * UDP multicast framing (the constants of liblcm's lcm_udpm.c), big-endian reads, the
 * monotonic clock and the first-reason-kept error record. Host only. */
#ifndef SIL_LCM_WIRE_H
#define SIL_LCM_WIRE_H

#include <stddef.h>
#include <stdint.h>

#define LCM_MAGIC_SHORT 0x4c433032U /* "LC02": one datagram */
#define LCM_MAGIC_LONG 0x4c433033U  /* "LC03": one fragment of a larger message */
#define LCM_SHORT_HEADER 8U    /* magic, sequence number */
#define LCM_LONG_HEADER 20U    /* magic, sequence number, size, offset, fragment number, fragments */
#define LCM_MAX_CHANNEL 63U    /* liblcm's LCM_MAX_CHANNEL_NAME_LENGTH */
#define SIL_LCM_MAX_MESSAGE 0x10000000U /* 256 MiB, as the runner's log reader */
#define SIL_LCM_ERR_LEN 512

static inline uint32_t sil_lcm_be32(const uint8_t *b)
{
    return ((uint32_t)b[0] << 24) | ((uint32_t)b[1] << 16) | ((uint32_t)b[2] << 8) | (uint32_t)b[3];
}

static inline uint16_t sil_lcm_be16(const uint8_t *b)
{
    return (uint16_t)(((uint16_t)b[0] << 8) | (uint16_t)b[1]);
}

/* Why the input cannot go on: the first reason is kept. */
typedef struct
{
    int failed;
    char msg[SIL_LCM_ERR_LEN];
} sil_lcm_err_t;

/* Records the reason (printf format) unless one is recorded already. */
void sil_lcm_fail(sil_lcm_err_t *e, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* CLOCK_MONOTONIC in seconds. */
double sil_lcm_now_s(void);

#endif
