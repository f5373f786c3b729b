/* sil_lcm_input.c - see sil_lcm_input.h. The stream input: channel selection, the order in
 * which events are handed out, the record, the lockstep and the end of the stream; the
 * pieces it is made of: sil_lcm_fifo.c (the queue of complete messages), sil_lcm_udpm.c (the
 * udpm:// receive path: sockets, LCM framing, fragments, sequence numbers), sil_lcm_filter.c
 * (the kernel filters), sil_lcm_wire.c (what they share). */
#define _GNU_SOURCE
#include "sil_lcm_input.h"

#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <lcm/eventlog.h>
#include <lcm/lcm.h>
#include "odosil_lcm_lockstep_t.h"
#include "sil_lcm_fifo.h"
#include "sil_lcm_udpm.h"
#include "sil_lcm_wire.h"

#define READY_PERIOD_MS 100
#define IDLE_FLUSH_MS 100      /* the record is flushed once the input has been idle that long */
#define RECORD_BUFFER ((size_t)1 << 20)

struct sil_lcm_input
{
    lcm_t *lcm; /* publishes; reads only on the other providers */
    sil_lcm_udpm_t *udpm;   /* udpm://: the receive path, else NULL */
    sil_lcm_fifo_t fifo;
    lcm_eventlog_t *record;
    char *record_buf;
    int record_failed;
    int record_dirty;
    double timeout_s;
    int64_t eventnum;       /* events handed out */
    int32_t handed;         /* events handed out since the last acknowledgement */
    int64_t acked_cycle;
    int got_any;
    int ended;              /* ODOSIL_END taken */
    sil_lcm_err_t err;
};

/* The runner's own channels: never inputs (udpm loops the runner's messages back). */
static int ours(const char *ch, size_t n)
{
    if ((n == 19U) && (memcmp(ch, "ODOSIL_LOCKSTEP_ACK", 19) == 0)) return 1;
    if ((n >= 14U) && (memcmp(ch, "ODOSIL_REPORT_", 14) == 0)) return 1;
    if ((n > 3U) && (memcmp(ch + n - 3U, "_TX", 3) == 0)) return 1;
    return 0;
}

static int64_t t_ns_of(const uint8_t *b, int len)
{
    /* an LCM message: 8-byte type fingerprint, then the first field (int64_t t_ns, big endian) */
    uint64_t v = 0;
    int i;
    if (len < 16) return 0;
    for (i = 8; i < 16; i++) v = (v << 8) | b[i];
    return (int64_t)v;
}

/* ---- messages: channel selection ---- */

static void accept_message(void *user, const char *ch, size_t chlen, const uint8_t *data, size_t datalen)
{
    sil_lcm_input_t *in = user;
    if ((chlen < 7U) || (memcmp(ch, "ODOSIL_", 7) != 0) || ours(ch, chlen)) return;
    if (sil_lcm_fifo_push(&in->fifo, ch, chlen, data, datalen) != 0)
    {
        sil_lcm_fail(&in->err, "out of memory while receiving");
        return;
    }
    in->got_any = 1;
}

/* ---- the other providers, through liblcm ---- */

static void on_message(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
    sil_lcm_input_t *in = user;
    accept_message(in, channel, strlen(channel), rbuf->data, rbuf->data_size);
}

/* ---- the interface ---- */

static int send_lockstep(sil_lcm_input_t *in, int64_t cycle, int64_t t_ns, int32_t n)
{
    odosil_lcm_lockstep_t m;
    uint8_t buf[64];
    int len;
    m.t_ns = t_ns;
    m.cycle = cycle;
    m.n_events = n;
    m.status = 0;
    len = odosil_lcm_lockstep_t_encoded_size(&m);
    if ((len <= 0) || (len > (int)sizeof(buf))) return -1;
    odosil_lcm_lockstep_t_encode(buf, 0, len, &m);
    return lcm_publish(in->lcm, "ODOSIL_LOCKSTEP_ACK", buf, (unsigned int)len);
}

static void destroy(sil_lcm_input_t *in)
{
    sil_lcm_udpm_close(in->udpm);
    sil_lcm_fifo_free(&in->fifo);
    if (in->lcm != NULL) lcm_destroy(in->lcm);
    free(in);
}

sil_lcm_input_t *sil_lcm_input_open(const char *url, const char *record_path, double timeout_s, char *err,
                                    size_t errlen)
{
    sil_lcm_input_t *in = calloc(1, sizeof(*in));
    if (in == NULL)
    {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    in->timeout_s = timeout_s;
    in->lcm = lcm_create(url);
    if (in->lcm == NULL)
    {
        snprintf(err, errlen, "%s: cannot create the LCM instance (bad URL, or the provider cannot open its "
                 "socket or file)", url);
        destroy(in);
        return NULL;
    }
    if (strncmp(url, "udpm://", 7) == 0)
    {
        in->udpm = sil_lcm_udpm_open(url, accept_message, in, &in->err, err, errlen);
        if (in->udpm == NULL)
        {
            destroy(in);
            return NULL;
        }
    }
    else
    {
        lcm_subscription_t *sub = lcm_subscribe(in->lcm, "ODOSIL_.*", on_message, in);
        /* liblcm keeps at most 30 undispatched messages per subscription by default and
         * drops the rest silently: no limit (each one is copied out when dispatched). */
        if ((sub == NULL) || (lcm_subscription_set_queue_capacity(sub, 0) != 0))
        {
            snprintf(err, errlen, "%s: cannot subscribe to ODOSIL_.*", url);
            destroy(in);
            return NULL;
        }
    }
    if (record_path != NULL)
    {
        in->record = lcm_eventlog_create(record_path, "w");
        if (in->record == NULL)
        {
            snprintf(err, errlen, "%s: cannot open record file", record_path);
            destroy(in);
            return NULL;
        }
        /* glibc keeps its 4 kB buffer when setvbuf is given none */
        in->record_buf = malloc(RECORD_BUFFER);
        if (in->record_buf != NULL) (void)setvbuf(in->record->f, in->record_buf, _IOFBF, RECORD_BUFFER);
    }
    return in;
}

int sil_lcm_input_kernel_filter(const sil_lcm_input_t *in)
{
    return (in != NULL) && sil_lcm_udpm_kernel_filter(in->udpm);
}

/* The END marker, taken in order after every event before it. 0: the stream ended as
 * announced; -1: counts differ (reason in in->err.msg). */
static int take_end(sil_lcm_input_t *in, const sil_lcm_event_t *ev)
{
    odosil_lcm_lockstep_t end;
    if (odosil_lcm_lockstep_t_decode(ev->data, 0, ev->datalen, &end) < 0) return 1; /* not ours: ignored */
    in->ended = 1;
    if ((end.cycle != in->acked_cycle) || (end.n_events != in->handed))
    {
        sil_lcm_fail(&in->err, "the plant ended after %" PRId64 " ticks and %d further events; %" PRId64
                 " ticks and %d events were received: messages were lost", end.cycle, (int)end.n_events,
             in->acked_cycle, (int)in->handed);
        return -1;
    }
    return 0;
}

int sil_lcm_input_next(sil_lcm_input_t *in, sil_lcm_event_t *ev, char *err, size_t errlen)
{
    const double deadline = sil_lcm_now_s() + in->timeout_s;
    double next_ready = 0.0;
    int idle_flushed = 0;
    for (;;)
    {
        if (in->err.failed) break;
        if (in->ended) return 0;
        if (sil_lcm_fifo_pop(&in->fifo, ev))
        {
            if ((ev->channellen == 10U) && (memcmp(ev->channel, "ODOSIL_END", 10) == 0))
            {
                const int e = take_end(in, ev);
                if (e <= 0) return (e == 0) ? 0 : (snprintf(err, errlen, "%s", in->err.msg), -1);
                continue;
            }
            in->handed++;
            if (in->record != NULL)
            {
                lcm_eventlog_event_t le;
                le.eventnum = in->eventnum;
                le.timestamp = t_ns_of(ev->data, ev->datalen) / 1000;
                le.channellen = (int32_t)ev->channellen;
                le.datalen = (int32_t)ev->datalen;
                le.channel = (char *)ev->channel;
                le.data = (void *)ev->data;
                if (lcm_eventlog_write_event(in->record, &le) != 0) in->record_failed = 1;
                in->record_dirty = 1;
            }
            in->eventnum++;
            return 1;
        }
        if (in->udpm != NULL)
        {
            double t;
            int gap;
            int wait_ms = READY_PERIOD_MS;
            if (sil_lcm_udpm_receive(in->udpm) != 0) continue; /* messages (or a failure) to look at */
            t = sil_lcm_now_s();
            gap = sil_lcm_udpm_gap(in->udpm, t);
            if (gap < 0) break;
            if (t > deadline)
            {
                sil_lcm_fail(&in->err, "no event for %g s%s", in->timeout_s,
                             in->got_any ? "" : " (no plant publishing on this URL? is multicast usable on the loopback? "
                                                "If not, use the pipe transport)");
                break;
            }
            if (!in->got_any && (t >= next_ready))
            {
                (void)send_lockstep(in, 0, 0, 0);
                next_ready = t + READY_PERIOD_MS * 1e-3;
            }
            if (in->record_dirty && !idle_flushed) wait_ms = IDLE_FLUSH_MS;
            if ((sil_lcm_udpm_wait(in->udpm, gap > 0, wait_ms) == 0) && in->record_dirty && !idle_flushed)
            {
                /* idle: what has been handed out is on disk while the plant is quiet */
                if (fflush(in->record->f) != 0) in->record_failed = 1;
                in->record_dirty = 0;
                idle_flushed = 1;
            }
        }
        else
        {
            if (lcm_handle(in->lcm) < 0)
            {
                if (sil_lcm_fifo_pending(&in->fifo)) continue;
                return 0; /* file:// played to its end */
            }
            if (sil_lcm_now_s() > deadline)
            {
                sil_lcm_fail(&in->err, "no event for %g s", in->timeout_s);
                break;
            }
        }
    }
    snprintf(err, errlen, "%s", in->err.msg);
    return -1;
}

int sil_lcm_input_ack(sil_lcm_input_t *in, int64_t cycle, int64_t t_ns)
{
    const int32_t n = in->handed;
    in->handed = 0;
    in->acked_cycle = cycle;
    if (in->udpm == NULL) return 0;
    return send_lockstep(in, cycle, t_ns, n);
}

int sil_lcm_input_publish(sil_lcm_input_t *in, const char *channel, const void *data, int len)
{
    return lcm_publish(in->lcm, channel, data, (unsigned int)len);
}

int sil_lcm_input_close(sil_lcm_input_t *in)
{
    int rc = 0;
    if (in == NULL) return 0;
    if (in->record != NULL) lcm_eventlog_destroy(in->record);
    free(in->record_buf);
    if (in->record_failed) rc = -1;
    destroy(in);
    return rc;
}
