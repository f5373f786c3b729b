/* odosil-fw-runner - feeds an odosil event stream (LCM log) to the firmware through the SIL
 * HAL and writes the reports stream. Host only (stdio, heap). See docs/interfaces.md.
 *
 * main is an event source and its handlers: the arguments (runner_args), the opening of
 * every input and output (runner_open), then one event after another from the pipe or file
 * (evin_next) or from LCM (sil_lcm_input_next), each handed to the handler of its channel
 * (on_tick: one firmware cycle and its reports; on_git: tachometer edges; on_can: a received
 * frame; on_header: the stream's header; any other channel is part of the cycle), and one
 * cleanup path (runner_close) whatever ended the run. No global state: everything a handler
 * needs is in the runner_t. */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <lcm/eventlog.h>
#include "odo_sil_port.h"
#include "sil_lcm_input.h"
#include "sil_socketcan.h"
#include "odo_trace.h"
#include "odo_hal_trace_writer.h"
#include "odosil_lcm_header_t.h"
#include "odosil_lcm_tick_t.h"
#include "odosil_lcm_git_edges_t.h"
#include "odosil_lcm_can_frame_t.h"
#include "odosil_lcm_odo_report_t.h"

#ifndef ODO_COMPILER
#define ODO_COMPILER "unknown"
#endif
#ifndef ODO_CORE_FLAGS
#define ODO_CORE_FLAGS "unknown"
#endif
#ifdef ODO_TEST_PLANTED_DEFECT
/* Test only (CMake -DODO_TEST_PLANTED_DEFECT=ON, never a product build; it shows in the
 * flags of --version): a defect planted in the runner, after odo_step and before the
 * reports are written, for the test that odosil falsify finds it (tests/harness/
 * test_falsify.py, in a build folder of its own). Once a balise has been passed and
 * while |v_est| > 60 m/s, the INS/GIT distance interval is narrowed to d_est +/- 1 mm:
 * rare in hand-written cases (216 km/h after a balise), easy for a search. The
 * firmware core is not changed. */
#define ODO_PLANTED_FLAGS " -DODO_TEST_PLANTED_DEFECT=1 (runner: INS/GIT distance interval d_est +/- 1 mm after a balise above 60 m/s)"
static void planted_defect(const odo_state_t *st, odo_output_t *o)
{
    odo_report_t *r = &o->report[ODO_ALGO_INS_GIT];
    const float v = (r->v_est_mps < 0.0f) ? -r->v_est_mps : r->v_est_mps;
    if ((odo_ins_balises(st) > 0U) && (v > 60.0f))
    {
        r->d_min_um = r->d_est_um - 1000;
        r->d_max_um = r->d_est_um + 1000;
    }
}
#else
#define ODO_PLANTED_FLAGS ""
#endif

#define LOG_HEADER_BYTES 28
#define LOG_MAGIC 0xEDA1DA01U
#define IN_CHUNK ((size_t)1 << 20) /* initial input buffer; grows for a larger event */
#define OUT_BUFFER ((size_t)1 << 20)

/* The event stream's reader (--in FILE|-): the LCM-log framing is walked in a buffer that
 * is refilled with read(2), and each event is handed out as a view into that buffer (no
 * copy, no allocation per event). An event is taken only when it is complete and its
 * header is sane (magic, channel length 1..999 as liblcm's reader requires, data length
 * <= 256 MiB); otherwise the stream is damaged at the event's byte offset. Offsets count
 * on pipes too, and --record gets a byte-identical copy of what was read. */
typedef struct
{
    int fd;
    FILE *record;
    uint8_t *buf;
    size_t cap;            /* bytes allocated */
    size_t len;            /* bytes held */
    size_t off;            /* first unread byte */
    uint64_t base;         /* stream offset of buf[0] */
    uint64_t event_start;  /* stream offset of the event being framed */
    int eof;
    int read_failed;
    int record_failed;
} evin_t;

/* One event: channel (not NUL-terminated) and data. */
typedef struct
{
    const char *channel;
    size_t channellen;
    const uint8_t *data;
    int datalen;
} ev_view_t;

static uint32_t be32(const uint8_t *b)
{
    return ((uint32_t)b[0] << 24) | ((uint32_t)b[1] << 16) | ((uint32_t)b[2] << 8) | (uint32_t)b[3];
}

/* At least `need` unread bytes in the buffer; 0 if the source ended (or failed) first. */
static int evin_fill(evin_t *r, size_t need)
{
    while ((r->len - r->off) < need)
    {
        ssize_t n;
        if (r->eof) return 0;
        if (r->off > 0U)
        {
            memmove(r->buf, r->buf + r->off, r->len - r->off);
            r->base += r->off;
            r->len -= r->off;
            r->off = 0;
        }
        if (r->len == r->cap)
        {
            /* doubled only when full: a header that lies about its length costs at most
             * twice the bytes that really follow it */
            const size_t cap = 2U * r->cap;
            uint8_t *b = realloc(r->buf, cap);
            if (b == NULL)
            {
                r->eof = 1;
                r->read_failed = 1;
                return 0;
            }
            r->buf = b;
            r->cap = cap;
        }
        n = read(r->fd, r->buf + r->len, r->cap - r->len);
        if (n < 0)
        {
            if (errno == EINTR) continue;
            r->eof = 1;
            r->read_failed = 1;
            return 0;
        }
        if (n == 0)
        {
            r->eof = 1;
            return 0;
        }
        if ((r->record != NULL) && (fwrite(r->buf + r->len, 1, (size_t)n, r->record) != (size_t)n)) r->record_failed = 1;
        r->len += (size_t)n;
    }
    return 1;
}

/* 1: the next event is in *v (valid until the next call); 0: the stream ended after a
 * complete event; -1: damaged or cut at r->event_start. */
static int evin_next(evin_t *r, ev_view_t *v)
{
    const uint8_t *h;
    uint32_t ch, dl;
    size_t total;
    r->event_start = r->base + (uint64_t)r->off;
    if (!evin_fill(r, LOG_HEADER_BYTES)) return ((r->len == r->off) && !r->read_failed) ? 0 : -1;
    h = r->buf + r->off;
    ch = be32(&h[20]);
    dl = be32(&h[24]);
    if ((be32(h) != LOG_MAGIC) || (ch == 0U) || (ch >= 1000U) || (dl > 0x10000000U)) return -1;
    total = LOG_HEADER_BYTES + (size_t)ch + (size_t)dl;
    if (!evin_fill(r, total)) return -1;
    h = r->buf + r->off;
    v->channel = (const char *)&h[LOG_HEADER_BYTES];
    v->channellen = ch;
    v->data = &h[LOG_HEADER_BYTES + ch];
    v->datalen = (int)dl;
    r->off += total;
    return 1;
}

static int ev_is(const ev_view_t *v, const char *channel)
{
    const size_t n = strlen(channel);
    return (v->channellen == n) && (memcmp(v->channel, channel, n) == 0);
}

static void usage(FILE *f)
{
    fprintf(f, "usage: odosil-fw-runner --params FILE (--in FILE|- | --in-lcm URL) --out FILE [--record FILE]\n"
               "                        [--lcm-timeout SECONDS] [--can-socket IFACE]\n"
               "                        [--hal-trace FILE] [--outputs FILE]\n"
               "       odosil-fw-runner --version\n");
}

static uint32_t timer_of(uint32_t start, int64_t t_ns)
{
    return (uint32_t)(((uint64_t)start + (uint64_t)(t_ns / 1000)) & 0xFFFFFFFFULL);
}

/* The edge count of an ODOSIL_GIT message (big-endian int32 after the 8-byte fingerprint,
 * t_ns and tacho) must be >= 0 and fit the message: liblcm's generated decoder allocates
 * n elements before it checks the length, so a negative or huge n is refused here first
 * (found by fuzz/fuzz_runner.c). */
static int git_edges_count_ok(const void *data, int len)
{
    const uint8_t *b = (const uint8_t *)data;
    int32_t n;
    if (len < 21) return 0;
    n = (int32_t)be32(&b[17]);
    return (n >= 0) && ((int64_t)n * 9 + 21 <= (int64_t)len);
}

/* The two strings of an ODOSIL_HEADER message (scenario, producer: big-endian int32 length
 * with the NUL, then the bytes) must fit the message: liblcm's generated decoder allocates
 * each string from its length field, and on a failure after the first one neither frees it
 * (a leak) nor bounds the allocation (found by fuzz/fuzz_runner.c). */
static int header_strings_ok(const void *data, int len)
{
    const uint8_t *b = (const uint8_t *)data;
    int64_t off = 16; /* fingerprint, t_ns */
    int k;
    for (k = 0; k < 2; k++)
    {
        int32_t n;
        if (off + 4 > (int64_t)len) return 0;
        n = (int32_t)be32(&b[off]);
        if ((n < 1) || (off + 4 + (int64_t)n > (int64_t)len)) return 0;
        off += 4 + (int64_t)n;
        if (k == 0) off += 16; /* seed, cycle_ns */
    }
    return 1;
}

static void put_be32(uint8_t *b, uint32_t v)
{
    b[0] = (uint8_t)(v >> 24);
    b[1] = (uint8_t)(v >> 16);
    b[2] = (uint8_t)(v >> 8);
    b[3] = (uint8_t)v;
}

static void put_be64(uint8_t *b, uint64_t v)
{
    put_be32(b, (uint32_t)(v >> 32));
    put_be32(&b[4], (uint32_t)v);
}

/* Where the runner's own messages go: the reports log, and with --in-lcm the LCM URL, with
 * --can-socket the transmitted frames on the CAN interface too. */
typedef struct
{
    lcm_eventlog_t *log;
    int64_t num;                /* events written */
    sil_lcm_input_t *lcm;       /* --in-lcm, or NULL */
    sil_socketcan_t *can;       /* --can-socket, or NULL */
} sink_t;

/* One event of the reports log, byte for byte what lcm_eventlog_write_event writes (magic,
 * event number, timestamp in us, lengths, channel, data), in one buffered write. */
static int write_event(sink_t *out, int64_t t_ns, const char *ch, const void *data, int len)
{
    uint8_t ev[512];
    const size_t chlen = strlen(ch);
    if ((out->lcm != NULL) && (sil_lcm_input_publish(out->lcm, ch, data, len) != 0)) return -1;
    put_be32(ev, LOG_MAGIC);
    put_be64(&ev[4], (uint64_t)(out->num)++);
    put_be64(&ev[12], (uint64_t)(t_ns / 1000));
    put_be32(&ev[20], (uint32_t)chlen);
    put_be32(&ev[24], (uint32_t)len);
    if (LOG_HEADER_BYTES + chlen + (size_t)len <= sizeof(ev))
    {
        memcpy(&ev[LOG_HEADER_BYTES], ch, chlen);
        memcpy(&ev[LOG_HEADER_BYTES + chlen], data, (size_t)len);
        return (fwrite(ev, 1, LOG_HEADER_BYTES + chlen + (size_t)len, out->log->f) == LOG_HEADER_BYTES + chlen + (size_t)len) ? 0 : -1;
    }
    if ((fwrite(ev, 1, LOG_HEADER_BYTES, out->log->f) != LOG_HEADER_BYTES) || (fwrite(ch, 1, chlen, out->log->f) != chlen) ||
        (fwrite(data, 1, (size_t)len, out->log->f) != (size_t)len))
        return -1;
    return 0;
}

static int publish_report(sink_t *out, const odosil_lcm_tick_t *tick, const odo_report_t *r, const char *algorithm,
                          const char *channel)
{
    odosil_lcm_odo_report_t m;
    int len;
    uint8_t buf[256];
    m.t_ns = tick->t_ns;
    m.cycle = tick->cycle;
    m.algorithm = (char *)algorithm;
    m.timestamp_us = r->timestamp_us;
    m.d_est_m = (double)r->d_est_um / 1.0e6;
    m.d_min_m = (double)r->d_min_um / 1.0e6;
    m.d_max_m = (double)r->d_max_um / 1.0e6;
    m.v_est_mps = r->v_est_mps;
    m.v_min_mps = r->v_min_mps;
    m.v_max_mps = r->v_max_mps;
    m.a_mps2 = r->a_mps2;
    m.direction = (int8_t)r->direction;
    m.standstill = r->standstill ? 1 : 0;
    m.resolution_m = r->resolution_m;
    m.age_us = r->age_us;
    m.sensor_status = (int32_t)r->sensor_status;
    m.mode = (int32_t)r->mode;
    m.status = (int32_t)r->status;
    len = odosil_lcm_odo_report_t_encoded_size(&m);
    if ((len <= 0) || ((size_t)len > sizeof(buf))) return -1; /* an algorithm name of > 100 characters */
    if (odosil_lcm_odo_report_t_encode(buf, 0, len, &m) != len) return -1;
    return write_event(out, tick->t_ns, channel, buf, len);
}

static int publish_tx(sink_t *out, int64_t t_ns, const odo_hal_can_frame_t *tx, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
    {
        odosil_lcm_can_frame_t m;
        uint8_t buf[64];
        int len;
        m.t_ns = t_ns;
        m.bus = 0;
        m.id = (int32_t)tx[i].id;
        m.extended = tx[i].extended ? 1 : 0;
        m.dlc = (int8_t)tx[i].dlc;
        memcpy(m.data, tx[i].data, 8);
        len = odosil_lcm_can_frame_t_encoded_size(&m);
        odosil_lcm_can_frame_t_encode(buf, 0, len, &m);
        if (write_event(out, t_ns, "ODOSIL_CAN0_TX", buf, len) != 0) return -1;
        if ((out->can != NULL) && (sil_socketcan_send(out->can, &tx[i]) != 0)) return -1;
    }
    return 0;
}

/* ---- the arguments ---- */

typedef struct
{
    const char *params_path, *in_path, *out_path, *record_path;
    const char *in_lcm, *can_socket, *trace_path, *outputs_path;
    double lcm_timeout_s;
} runner_args_t;

/* -1: go on; otherwise the exit code (0 after --version, 2 for a bad argument). */
static int runner_args(runner_args_t *a, int argc, char **argv)
{
    int i;
    memset(a, 0, sizeof(*a));
    a->lcm_timeout_s = 30.0;
    for (i = 1; i < argc; i++)
    {
        if (strcmp(argv[i], "--version") == 0)
        {
            printf("{\"firmware\":\"%s\",\"compiler\":\"%s\",\"flags\":\"%s\"}\n", ODO_VERSION_STRING, ODO_COMPILER, ODO_CORE_FLAGS ODO_PLANTED_FLAGS);
            return 0;
        }
        else if ((i + 1 < argc) && strcmp(argv[i], "--params") == 0) a->params_path = argv[++i];
        else if ((i + 1 < argc) && strcmp(argv[i], "--in") == 0) a->in_path = argv[++i];
        else if ((i + 1 < argc) && strcmp(argv[i], "--out") == 0) a->out_path = argv[++i];
        else if ((i + 1 < argc) && strcmp(argv[i], "--record") == 0) a->record_path = argv[++i];
        else if ((i + 1 < argc) && strcmp(argv[i], "--in-lcm") == 0) a->in_lcm = argv[++i];
        else if ((i + 1 < argc) && strcmp(argv[i], "--can-socket") == 0) a->can_socket = argv[++i];
        else if ((i + 1 < argc) && strcmp(argv[i], "--hal-trace") == 0) a->trace_path = argv[++i];
        else if ((i + 1 < argc) && strcmp(argv[i], "--outputs") == 0) a->outputs_path = argv[++i];
        else if ((i + 1 < argc) && strcmp(argv[i], "--lcm-timeout") == 0)
        {
            char *end = NULL;
            a->lcm_timeout_s = strtod(argv[++i], &end);
            if ((end == argv[i]) || (*end != '\0') || !(a->lcm_timeout_s > 0.0))
            {
                fprintf(stderr, "odosil-fw-runner: --lcm-timeout: expected a number of seconds > 0, got '%s'\n", argv[i]);
                return 2;
            }
        }
        else
        {
            fprintf(stderr, "odosil-fw-runner: unknown or incomplete argument '%s'\n", argv[i]);
            usage(stderr);
            return 2;
        }
    }
    if ((a->params_path == NULL) || (a->out_path == NULL) || ((a->in_path == NULL) == (a->in_lcm == NULL)))
    {
        fprintf(stderr, "odosil-fw-runner: --params, --out and exactly one of --in, --in-lcm are required\n");
        usage(stderr);
        return 2;
    }
    return -1;
}

/* ---- the runner: what it opened, and where the run stands ---- */

typedef struct
{
    runner_args_t a;
    const char *in_name;     /* the input named in messages: --in's path or --in-lcm's URL */
    odo_params_t params;
    uint32_t tstart;         /* HAL timer at the stream's t = 0 */
    odo_state_t st;
    odo_output_t o;
    evin_t in;
    sink_t out;
    char *out_buf;
    FILE *outputs;           /* --outputs */
    uint8_t orec[ODO_OUT_RECORD_MAX];
    int trace_open;
    int pending;             /* events of a cycle whose tick has not come */
    int damaged;
    int write_failed;
    int64_t ticks;
    char err[512];
} runner_t;

/* A handler's outcome: the event is taken, it is damaged (the run ends with exit 1 naming the
 * stream's offset), or the run cannot go on (exit 1, the message printed). */
#define EV_TAKEN 0
#define EV_DAMAGED 1
#define EV_FATAL 2

/* ODOSIL_TICK: one firmware cycle at the tick's time, its outputs, reports and frames, and
 * on LCM the acknowledgement. */
static int on_tick(runner_t *r, const ev_view_t *v)
{
    odosil_lcm_tick_t tick;
    odo_hal_can_frame_t tx[ODO_SIL_TX_QUEUE];
    size_t n_tx;
    odo_status_t step_rc;
    if (odosil_lcm_tick_t_decode(v->data, 0, v->datalen, &tick) < 0) return EV_DAMAGED;
    odo_sil_set_timer_us(timer_of(r->tstart, tick.t_ns));
    odo_hal_trace_begin((uint32_t)tick.cycle);
    step_rc = odo_step(&r->st, &r->o);
    if (odo_hal_trace_end() != 0)
    {
        fprintf(stderr, "odosil-fw-runner: --hal-trace %s: write failed (or a cycle's HAL reads exceed %u bytes)\n",
                r->a.trace_path, ODO_TRACE_BLOCK_MAX);
        return EV_FATAL;
    }
    n_tx = odo_sil_tx_take(tx, ODO_SIL_TX_QUEUE);
    if (r->outputs != NULL)
    {
        const size_t n = odo_trace_encode_output(r->orec, (uint32_t)tick.cycle, step_rc, &r->o, tx, (uint32_t)n_tx);
        if (fwrite(r->orec, 1, n, r->outputs) != n) r->write_failed = 1;
    }
#ifdef ODO_TEST_PLANTED_DEFECT
    planted_defect(&r->st, &r->o);
#endif
    if ((publish_report(&r->out, &tick, &r->o.report[ODO_ALGO_SCMT], "scmt", "ODOSIL_REPORT_SCMT") != 0) ||
        (publish_report(&r->out, &tick, &r->o.report[ODO_ALGO_INS_GIT], "ins_git", "ODOSIL_REPORT_INS_GIT") != 0) ||
        (publish_tx(&r->out, tick.t_ns, tx, n_tx) != 0))
    {
        fprintf(stderr, "odosil-fw-runner: %s: write failed\n", r->a.out_path);
        return EV_FATAL;
    }
    if ((r->out.lcm != NULL) && (sil_lcm_input_ack(r->out.lcm, tick.cycle, tick.t_ns) != 0))
    {
        fprintf(stderr, "odosil-fw-runner: --in-lcm %s: acknowledgement failed\n", r->a.in_lcm);
        return EV_FATAL;
    }
    odosil_lcm_tick_t_decode_cleanup(&tick);
    r->pending = 0;
    r->ticks++;
    return EV_TAKEN;
}

/* ODOSIL_GIT: a tachometer's edges into the SIL HAL's capture registers. */
static int on_git(runner_t *r, const ev_view_t *v)
{
    odosil_lcm_git_edges_t g;
    int32_t k;
    int rc = EV_TAKEN;
    if (!git_edges_count_ok(v->data, v->datalen) || (odosil_lcm_git_edges_t_decode(v->data, 0, v->datalen, &g) < 0))
        return EV_DAMAGED;
    for (k = 0; (k < g.n) && (rc == EV_TAKEN); k++)
    {
        if (odo_sil_apply_edge((uint32_t)g.tacho, (uint32_t)(g.edge[k] & 1), (uint32_t)((g.edge[k] >> 1) & 1),
                               timer_of(r->tstart, g.edge_t_ns[k])) != 0)
            rc = EV_DAMAGED;
    }
    odosil_lcm_git_edges_t_decode_cleanup(&g);
    r->pending = 1;
    return rc;
}

/* ODOSIL_CAN0: a received frame into the SIL HAL's receive queue. */
static int on_can(runner_t *r, const ev_view_t *v)
{
    odosil_lcm_can_frame_t c;
    odo_hal_can_frame_t f;
    if (odosil_lcm_can_frame_t_decode(v->data, 0, v->datalen, &c) < 0) return EV_DAMAGED;
    f.id = (uint32_t)c.id;
    f.extended = c.extended ? 1U : 0U;
    f.dlc = (uint8_t)c.dlc;
    memcpy(f.data, c.data, 8);
    f.rx_us = timer_of(r->tstart, c.t_ns);
    (void)odo_sil_can_push(&f);
    odosil_lcm_can_frame_t_decode_cleanup(&c);
    r->pending = 1;
    return EV_TAKEN;
}

/* ODOSIL_HEADER: checked against the parameters' cycle (a warning if they differ). */
static int on_header(runner_t *r, const ev_view_t *v)
{
    odosil_lcm_header_t h;
    if (!header_strings_ok(v->data, v->datalen) || (odosil_lcm_header_t_decode(v->data, 0, v->datalen, &h) < 0))
        return EV_DAMAGED;
    if (h.cycle_ns != (int64_t)r->params.cycle_us * 1000)
        fprintf(stderr, "odosil-fw-runner: warning: stream cycle %" PRId64 " ns, parameters cycle_us=%u\n", h.cycle_ns,
                (unsigned)r->params.cycle_us);
    odosil_lcm_header_t_decode_cleanup(&h);
    return EV_TAKEN;
}

/* Any other channel (truth, balise): part of the cycle. */
static int on_other(runner_t *r, const ev_view_t *v)
{
    (void)v;
    r->pending = 1;
    return EV_TAKEN;
}

typedef int (*handler_t)(runner_t *r, const ev_view_t *v);

static const struct
{
    const char *channel;
    handler_t handle;
} k_handlers[] = {
    {"ODOSIL_TICK", on_tick}, {"ODOSIL_GIT", on_git}, {"ODOSIL_CAN0", on_can}, {"ODOSIL_HEADER", on_header},
};

static handler_t handler_of(const ev_view_t *v)
{
    size_t i;
    for (i = 0; i < sizeof(k_handlers) / sizeof(k_handlers[0]); i++)
        if (ev_is(v, k_handlers[i].channel)) return k_handlers[i].handle;
    return on_other;
}

/* The event source: 1 the next event in *v; 0 the stream ended; -1 it is damaged (or LCM
 * could not go on: the reason printed). */
static int next_event(runner_t *r, ev_view_t *v)
{
    if (r->out.lcm != NULL)
    {
        sil_lcm_event_t e;
        const int got = sil_lcm_input_next(r->out.lcm, &e, r->err, sizeof(r->err));
        if (got < 0) fprintf(stderr, "odosil-fw-runner: --in-lcm %s: %s\n", r->a.in_lcm, r->err);
        if (got <= 0) return got;
        v->channel = e.channel;
        v->channellen = e.channellen;
        v->data = e.data;
        v->datalen = e.datalen;
        return 1;
    }
    return evin_next(&r->in, v);
}

/* Every event to its handler until the stream ends: 0, or 1 when a handler could not go on. */
static int runner_loop(runner_t *r)
{
    for (;;)
    {
        ev_view_t v;
        int got = next_event(r, &v);
        int rc;
        if (got <= 0)
        {
            if (got < 0) r->damaged = 1;
            return 0;
        }
        if (r->out.can != NULL) (void)sil_socketcan_poll(r->out.can);
        rc = handler_of(&v)(r, &v);
        if (rc == EV_FATAL) return 1;
        if (rc == EV_DAMAGED)
        {
            r->damaged = 1;
            return 0;
        }
    }
}

/* The pipe or file input (--in) and the reports log: 0 or 2 (the message printed). */
static int open_stream_input(runner_t *r)
{
    const runner_args_t *a = &r->a;
    r->in.fd = (strcmp(a->in_path, "-") == 0) ? STDIN_FILENO : open(a->in_path, O_RDONLY | O_CLOEXEC);
    if (r->in.fd < 0)
    {
        fprintf(stderr, "odosil-fw-runner: %s: cannot open input\n", a->in_path);
        return 2;
    }
    r->in.cap = IN_CHUNK;
    r->in.buf = malloc(r->in.cap);
    if (r->in.buf == NULL) return 2;
    if (a->record_path != NULL)
    {
        r->in.record = fopen(a->record_path, "wb");
        if (r->in.record == NULL)
        {
            fprintf(stderr, "odosil-fw-runner: %s: cannot open record file\n", a->record_path);
            return 2;
        }
    }
    return 0;
}

/* Parameters, HAL trace, outputs, odo_init, the CAN socket, the input and the reports log:
 * 0, or the exit code (the message printed); what was opened is closed by runner_close. */
static int runner_open(runner_t *r)
{
    const runner_args_t *a = &r->a;
    odo_status_t rc;
    r->in.fd = -1;
    r->in_name = (a->in_lcm != NULL) ? a->in_lcm : a->in_path;
    if (odo_sil_params_load(a->params_path, &r->params, &r->tstart, r->err, sizeof(r->err)) != 0)
    {
        fprintf(stderr, "odosil-fw-runner: %s\n", r->err);
        return 2;
    }
    odo_sil_reset();
    odo_sil_set_params(&r->params);
    odo_sil_set_timer_us(r->tstart);
    if (a->trace_path != NULL)
    {
        if (odo_hal_trace_open(a->trace_path, r->err, sizeof(r->err)) != 0)
        {
            fprintf(stderr, "odosil-fw-runner: --hal-trace %s\n", r->err);
            return 2;
        }
        r->trace_open = 1;
    }
    if (a->outputs_path != NULL)
    {
        r->outputs = fopen(a->outputs_path, "wb");
        if (r->outputs == NULL)
        {
            fprintf(stderr, "odosil-fw-runner: --outputs %s: cannot open for writing\n", a->outputs_path);
            return 2;
        }
    }
    /* odo_init's reads form the trace's first block, as the target's main reads them */
    odo_hal_trace_begin(ODO_TRACE_INIT_CYCLE);
    if (odo_hal_params_read(&r->params) != ODO_OK) return 2;
    rc = odo_init(&r->st, &r->params);
    if (odo_hal_trace_end() != 0)
    {
        fprintf(stderr, "odosil-fw-runner: --hal-trace %s: write failed\n", a->trace_path);
        return 1;
    }
    if (r->outputs != NULL)
    {
        odo_trace_encode_out_header(r->orec, rc);
        if (fwrite(r->orec, 1, ODO_OUT_HEADER_BYTES, r->outputs) != ODO_OUT_HEADER_BYTES) r->write_failed = 1;
    }
    if (rc != ODO_OK)
    {
        fprintf(stderr, "odosil-fw-runner: %s: odo_init refused the parameters (status %d)\n", a->params_path, (int)rc);
        return 2;
    }
    if (a->can_socket != NULL)
    {
        r->out.can = sil_socketcan_open(a->can_socket, r->tstart, r->err, sizeof(r->err));
        if (r->out.can == NULL)
        {
            fprintf(stderr, "odosil-fw-runner: --can-socket %s: %s\n", a->can_socket, r->err);
            return 2;
        }
    }
    if (a->in_lcm != NULL)
    {
        r->out.lcm = sil_lcm_input_open(a->in_lcm, a->record_path, a->lcm_timeout_s, r->err, sizeof(r->err));
        if (r->out.lcm == NULL)
        {
            fprintf(stderr, "odosil-fw-runner: --in-lcm: %s\n", r->err);
            return 2;
        }
    }
    else if (open_stream_input(r) != 0)
    {
        return 2;
    }
    r->out.log = lcm_eventlog_create(a->out_path, "w");
    if (r->out.log == NULL)
    {
        fprintf(stderr, "odosil-fw-runner: %s: cannot open output\n", a->out_path);
        return 2;
    }
    /* a buffer of 1 MiB (glibc keeps its 4 kB one when setvbuf is given no buffer) */
    r->out_buf = malloc(OUT_BUFFER);
    if (r->out_buf != NULL) (void)setvbuf(r->out.log->f, r->out_buf, _IOFBF, OUT_BUFFER);
    return 0;
}

/* The one cleanup path: closes everything runner_open opened, in every case. With `rc` 0
 * (the stream was read to its end) the exit code says how the run ended: 1 for an output,
 * trace or record that could not be written, a damaged stream, or one that ended inside a
 * cycle (the message printed); 0 otherwise. Any other `rc` is returned as it is. */
static int runner_close(runner_t *r, int rc)
{
    int trace_failed = 0, record_failed = r->in.record_failed;
    if ((r->out.log != NULL) && (fflush(r->out.log->f) != 0)) r->write_failed = 1;
    if (r->trace_open && (odo_hal_trace_close() != 0)) trace_failed = 1;
    if ((r->outputs != NULL) && (fclose(r->outputs) != 0)) r->write_failed = 1;
    if (r->out.log != NULL) lcm_eventlog_destroy(r->out.log);
    free(r->out_buf);
    if ((r->in.fd >= 0) && (r->in.fd != STDIN_FILENO)) (void)close(r->in.fd);
    free(r->in.buf);
    if ((r->in.record != NULL) && (fclose(r->in.record) != 0)) record_failed = 1;
    if ((r->out.lcm != NULL) && (sil_lcm_input_close(r->out.lcm) != 0)) record_failed = 1;
    if (r->out.can != NULL) sil_socketcan_close(r->out.can);
    memset(&r->out, 0, sizeof(r->out));
    if (rc != 0) return rc;
    if (trace_failed)
    {
        fprintf(stderr, "odosil-fw-runner: --hal-trace %s: write failed\n", r->a.trace_path);
        return 1;
    }
    if (r->write_failed)
    {
        fprintf(stderr, "odosil-fw-runner: %s: write failed\n", r->a.out_path);
        return 1;
    }
    if (record_failed)
    {
        fprintf(stderr, "odosil-fw-runner: %s: record write failed\n", r->a.record_path);
        return 1;
    }
    if (r->damaged)
    {
        fprintf(stderr, "odosil-fw-runner: %s: damaged event stream at byte offset %" PRIu64 "\n", r->in_name,
                r->in.event_start);
        return 1;
    }
    if (r->pending)
    {
        fprintf(stderr, "odosil-fw-runner: %s: stream ended inside a cycle (after %" PRId64 " ticks, byte offset %" PRIu64 ")\n",
                r->in_name, r->ticks, r->in.event_start);
        return 1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    static runner_t r; /* the firmware state in it is static, as on the target */
    int rc;
    memset(&r, 0, sizeof(r)); /* main may be called more than once (fuzz/fuzz_runner.c) */
    rc = runner_args(&r.a, argc, argv);
    if (rc >= 0) return rc; /* --version, or a bad argument: nothing opened */
    rc = runner_open(&r);
    if (rc == 0) rc = runner_loop(&r);
    return runner_close(&r, rc);
}
