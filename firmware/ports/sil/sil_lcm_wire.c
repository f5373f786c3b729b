/* sil_lcm_wire.c - see sil_lcm_wire.h. */
#define _GNU_SOURCE
#include "sil_lcm_wire.h"

#include <stdarg.h>
#include <stdio.h>
#include <time.h>

void sil_lcm_fail(sil_lcm_err_t *e, const char *fmt, ...)
{
    va_list ap;
    if (e->failed) return; /* the first reason is kept */
    e->failed = 1;
    va_start(ap, fmt);
    (void)vsnprintf(e->msg, sizeof(e->msg), fmt, ap);
    va_end(ap);
}

double sil_lcm_now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}
