/* odosil-fw-runner - feeds an odosil event stream (LCM log) to the firmware through the SIL
 * HAL and writes the reports stream. Host only (stdio, heap). See docs/interfaces.md. */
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
    if ((odo_ins_balises(st) > 0U) && (v > 60.0f)) /* the INS has its balise reference */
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

static sil_lcm_input_t *g_lcm_in; /* --in-lcm: the runner's messages are also published there */
static sil_socketcan_t *g_can_socket; /* --can-socket: transmitted frames also go out there */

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

/* One event of the reports log, byte for byte what lcm_eventlog_write_event writes (magic,
 * event number, timestamp in us, lengths, channel, data), in one buffered write. */
static int write_event(lcm_eventlog_t *out, int64_t *num, int64_t t_ns, const char *ch, const void *data, int len)
{
    uint8_t ev[512];
    const size_t chlen = strlen(ch);
    if ((g_lcm_in != NULL) && (sil_lcm_input_publish(g_lcm_in, ch, data, len) != 0)) return -1;
    put_be32(ev, LOG_MAGIC);
    put_be64(&ev[4], (uint64_t)(*num)++);
    put_be64(&ev[12], (uint64_t)(t_ns / 1000));
    put_be32(&ev[20], (uint32_t)chlen);
    put_be32(&ev[24], (uint32_t)len);
    if (LOG_HEADER_BYTES + chlen + (size_t)len <= sizeof(ev))
    {
        memcpy(&ev[LOG_HEADER_BYTES], ch, chlen);
        memcpy(&ev[LOG_HEADER_BYTES + chlen], data, (size_t)len);
        return (fwrite(ev, 1, LOG_HEADER_BYTES + chlen + (size_t)len, out->f) == LOG_HEADER_BYTES + chlen + (size_t)len) ? 0 : -1;
    }
    if ((fwrite(ev, 1, LOG_HEADER_BYTES, out->f) != LOG_HEADER_BYTES) || (fwrite(ch, 1, chlen, out->f) != chlen) ||
        (fwrite(data, 1, (size_t)len, out->f) != (size_t)len))
        return -1;
    return 0;
}

static int publish_report(lcm_eventlog_t *out, int64_t *num, const odosil_lcm_tick_t *tick, const odo_report_t *r,
                          const char *algorithm, const char *channel)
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
    return write_event(out, num, tick->t_ns, channel, buf, len);
}

static int publish_tx(lcm_eventlog_t *out, int64_t *num, int64_t t_ns, const odo_hal_can_frame_t *tx, size_t n)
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
        if (write_event(out, num, t_ns, "ODOSIL_CAN0_TX", buf, len) != 0) return -1;
        if ((g_can_socket != NULL) && (sil_socketcan_send(g_can_socket, &tx[i]) != 0)) return -1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    const char *params_path = NULL, *in_path = NULL, *out_path = NULL, *record_path = NULL;
    const char *in_lcm = NULL, *can_socket = NULL, *trace_path = NULL, *outputs_path = NULL;
    FILE *outputs = NULL;
    uint8_t orec[ODO_OUT_RECORD_MAX];
    double lcm_timeout_s = 30.0;
    odo_params_t params;
    uint32_t tstart = 0;
    char err[512];
    int i;
    evin_t in;
    lcm_eventlog_t *out;
    static odo_state_t st;
    char *out_buf = NULL;
    odo_output_t o;
    odo_status_t rc;
    int64_t outnum = 0;
    uint64_t ev_start;
    int pending = 0, damaged = 0, write_failed = 0;
    int64_t ticks = 0;

    for (i = 1; i < argc; i++)
    {
        if (strcmp(argv[i], "--version") == 0)
        {
            printf("{\"firmware\":\"%s\",\"compiler\":\"%s\",\"flags\":\"%s\"}\n", ODO_VERSION_STRING, ODO_COMPILER, ODO_CORE_FLAGS ODO_PLANTED_FLAGS);
            return 0;
        }
        else if ((i + 1 < argc) && strcmp(argv[i], "--params") == 0) params_path = argv[++i];
        else if ((i + 1 < argc) && strcmp(argv[i], "--in") == 0) in_path = argv[++i];
        else if ((i + 1 < argc) && strcmp(argv[i], "--out") == 0) out_path = argv[++i];
        else if ((i + 1 < argc) && strcmp(argv[i], "--record") == 0) record_path = argv[++i];
        else if ((i + 1 < argc) && strcmp(argv[i], "--in-lcm") == 0) in_lcm = argv[++i];
        else if ((i + 1 < argc) && strcmp(argv[i], "--can-socket") == 0) can_socket = argv[++i];
        else if ((i + 1 < argc) && strcmp(argv[i], "--hal-trace") == 0) trace_path = argv[++i];
        else if ((i + 1 < argc) && strcmp(argv[i], "--outputs") == 0) outputs_path = argv[++i];
        else if ((i + 1 < argc) && strcmp(argv[i], "--lcm-timeout") == 0)
        {
            char *end = NULL;
            lcm_timeout_s = strtod(argv[++i], &end);
            if ((end == argv[i]) || (*end != '\0') || !(lcm_timeout_s > 0.0))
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
    if ((params_path == NULL) || (out_path == NULL) || ((in_path == NULL) == (in_lcm == NULL)))
    {
        fprintf(stderr, "odosil-fw-runner: --params, --out and exactly one of --in, --in-lcm are required\n");
        usage(stderr);
        return 2;
    }
    if (odo_sil_params_load(params_path, &params, &tstart, err, sizeof(err)) != 0)
    {
        fprintf(stderr, "odosil-fw-runner: %s\n", err);
        return 2;
    }
    odo_sil_reset();
    odo_sil_set_params(&params);
    odo_sil_set_timer_us(tstart);
    if ((trace_path != NULL) && (odo_hal_trace_open(trace_path, err, sizeof(err)) != 0))
    {
        fprintf(stderr, "odosil-fw-runner: --hal-trace %s\n", err);
        return 2;
    }
    if (outputs_path != NULL)
    {
        outputs = fopen(outputs_path, "wb");
        if (outputs == NULL)
        {
            fprintf(stderr, "odosil-fw-runner: --outputs %s: cannot open for writing\n", outputs_path);
            return 2;
        }
    }
    /* odo_init's reads form the trace's first block, as the target's main reads them */
    odo_hal_trace_begin(ODO_TRACE_INIT_CYCLE);
    if (odo_hal_params_read(&params) != ODO_OK) return 2;
    rc = odo_init(&st, &params);
    if (odo_hal_trace_end() != 0)
    {
        fprintf(stderr, "odosil-fw-runner: --hal-trace %s: write failed\n", trace_path);
        return 1;
    }
    if (outputs != NULL)
    {
        odo_trace_encode_out_header(orec, rc);
        if (fwrite(orec, 1, ODO_OUT_HEADER_BYTES, outputs) != ODO_OUT_HEADER_BYTES) write_failed = 1;
    }
    if (rc != ODO_OK)
    {
        fprintf(stderr, "odosil-fw-runner: %s: odo_init refused the parameters (status %d)\n", params_path, (int)rc);
        return 2;
    }

    memset(&in, 0, sizeof(in));
    in.fd = -1;
    if (can_socket != NULL)
    {
        g_can_socket = sil_socketcan_open(can_socket, tstart, err, sizeof(err));
        if (g_can_socket == NULL)
        {
            fprintf(stderr, "odosil-fw-runner: --can-socket %s: %s\n", can_socket, err);
            return 2;
        }
    }
    if (in_lcm != NULL)
    {
        g_lcm_in = sil_lcm_input_open(in_lcm, record_path, lcm_timeout_s, err, sizeof(err));
        if (g_lcm_in == NULL)
        {
            fprintf(stderr, "odosil-fw-runner: --in-lcm: %s\n", err);
            return 2;
        }
        in_path = in_lcm;
        out = lcm_eventlog_create(out_path, "w");
        if (out == NULL)
        {
            fprintf(stderr, "odosil-fw-runner: %s: cannot open output\n", out_path);
            return 2;
        }
    }
    else
    {
        in.fd = (strcmp(in_path, "-") == 0) ? STDIN_FILENO : open(in_path, O_RDONLY | O_CLOEXEC);
        if (in.fd < 0)
        {
            fprintf(stderr, "odosil-fw-runner: %s: cannot open input\n", in_path);
            return 2;
        }
        in.cap = IN_CHUNK;
        in.buf = malloc(in.cap);
        if (in.buf == NULL)
        {
            if (in.fd != STDIN_FILENO) (void)close(in.fd);
            return 2;
        }
        if (record_path != NULL)
        {
            in.record = fopen(record_path, "wb");
            if (in.record == NULL)
            {
                fprintf(stderr, "odosil-fw-runner: %s: cannot open record file\n", record_path);
                if (in.fd != STDIN_FILENO) (void)close(in.fd);
                free(in.buf);
                return 2;
            }
        }
        out = lcm_eventlog_create(out_path, "w");
        if (out == NULL)
        {
            fprintf(stderr, "odosil-fw-runner: %s: cannot open output\n", out_path);
            if (in.fd != STDIN_FILENO) (void)close(in.fd);
            if (in.record != NULL) (void)fclose(in.record);
            free(in.buf);
            return 2;
        }
    }
    /* a buffer of 1 MiB (glibc keeps its 4 kB one when setvbuf is given no buffer) */
    out_buf = malloc(OUT_BUFFER);
    if (out_buf != NULL) (void)setvbuf(out->f, out_buf, _IOFBF, OUT_BUFFER);

    for (;;)
    {
        ev_view_t v;
        int bad = 0;
        if (g_lcm_in != NULL)
        {
            sil_lcm_event_t e;
            const int got = sil_lcm_input_next(g_lcm_in, &e, err, sizeof(err));
            if (got < 0)
            {
                fprintf(stderr, "odosil-fw-runner: --in-lcm %s: %s\n", in_lcm, err);
                damaged = 1;
                break;
            }
            if (got == 0) break;
            v.channel = e.channel;
            v.channellen = e.channellen;
            v.data = e.data;
            v.datalen = e.datalen;
        }
        else
        {
            const int got = evin_next(&in, &v);
            if (got <= 0)
            {
                if (got < 0) damaged = 1;
                break;
            }
        }
        if (g_can_socket != NULL) (void)sil_socketcan_poll(g_can_socket);
        if (ev_is(&v, "ODOSIL_TICK"))
        {
            odosil_lcm_tick_t tick;
            if (odosil_lcm_tick_t_decode(v.data, 0, v.datalen, &tick) < 0) bad = 1;
            else
            {
                odo_hal_can_frame_t tx[ODO_SIL_TX_QUEUE];
                size_t n_tx;
                odo_status_t step_rc;
                odo_sil_set_timer_us(timer_of(tstart, tick.t_ns));
                odo_hal_trace_begin((uint32_t)tick.cycle);
                step_rc = odo_step(&st, &o);
                if (odo_hal_trace_end() != 0)
                {
                    fprintf(stderr, "odosil-fw-runner: --hal-trace %s: write failed (or a cycle's HAL reads exceed %u bytes)\n",
                            trace_path, ODO_TRACE_BLOCK_MAX);
                    return 1;
                }
                n_tx = odo_sil_tx_take(tx, ODO_SIL_TX_QUEUE);
                if (outputs != NULL)
                {
                    const size_t n = odo_trace_encode_output(orec, (uint32_t)tick.cycle, step_rc, &o, tx, (uint32_t)n_tx);
                    if (fwrite(orec, 1, n, outputs) != n) write_failed = 1;
                }
#ifdef ODO_TEST_PLANTED_DEFECT
                planted_defect(&st, &o);
#endif
                if ((publish_report(out, &outnum, &tick, &o.report[ODO_ALGO_SCMT], "scmt", "ODOSIL_REPORT_SCMT") != 0) ||
                    (publish_report(out, &outnum, &tick, &o.report[ODO_ALGO_INS_GIT], "ins_git", "ODOSIL_REPORT_INS_GIT") != 0) ||
                    (publish_tx(out, &outnum, tick.t_ns, tx, n_tx) != 0))
                {
                    fprintf(stderr, "odosil-fw-runner: %s: write failed\n", out_path);
                    return 1;
                }
                if ((g_lcm_in != NULL) && (sil_lcm_input_ack(g_lcm_in, tick.cycle, tick.t_ns) != 0))
                {
                    fprintf(stderr, "odosil-fw-runner: --in-lcm %s: acknowledgement failed\n", in_lcm);
                    return 1;
                }
                odosil_lcm_tick_t_decode_cleanup(&tick);
                pending = 0;
                ticks++;
            }
        }
        else if (ev_is(&v, "ODOSIL_GIT"))
        {
            odosil_lcm_git_edges_t g;
            if (!git_edges_count_ok(v.data, v.datalen) ||
                (odosil_lcm_git_edges_t_decode(v.data, 0, v.datalen, &g) < 0)) bad = 1;
            else
            {
                int32_t k;
                for (k = 0; (k < g.n) && !bad; k++)
                {
                    if (odo_sil_apply_edge((uint32_t)g.tacho, (uint32_t)(g.edge[k] & 1), (uint32_t)((g.edge[k] >> 1) & 1),
                                           timer_of(tstart, g.edge_t_ns[k])) != 0)
                        bad = 1;
                }
                odosil_lcm_git_edges_t_decode_cleanup(&g);
                pending = 1;
            }
        }
        else if (ev_is(&v, "ODOSIL_CAN0"))
        {
            odosil_lcm_can_frame_t c;
            if (odosil_lcm_can_frame_t_decode(v.data, 0, v.datalen, &c) < 0) bad = 1;
            else
            {
                odo_hal_can_frame_t f;
                f.id = (uint32_t)c.id;
                f.extended = c.extended ? 1U : 0U;
                f.dlc = (uint8_t)c.dlc;
                memcpy(f.data, c.data, 8);
                f.rx_us = timer_of(tstart, c.t_ns);
                (void)odo_sil_can_push(&f);
                odosil_lcm_can_frame_t_decode_cleanup(&c);
                pending = 1;
            }
        }
        else if (ev_is(&v, "ODOSIL_HEADER"))
        {
            odosil_lcm_header_t h;
            if (!header_strings_ok(v.data, v.datalen) ||
                (odosil_lcm_header_t_decode(v.data, 0, v.datalen, &h) < 0)) bad = 1;
            else
            {
                if (h.cycle_ns != (int64_t)params.cycle_us * 1000)
                    fprintf(stderr, "odosil-fw-runner: warning: stream cycle %" PRId64 " ns, parameters cycle_us=%u\n",
                            h.cycle_ns, (unsigned)params.cycle_us);
                odosil_lcm_header_t_decode_cleanup(&h);
            }
        }
        else
        {
            pending = 1; /* truth, balise: part of the cycle */
        }
        if (bad)
        {
            damaged = 1;
            break;
        }
    }
    if (fflush(out->f) != 0) write_failed = 1;
    if (odo_hal_trace_close() != 0)
    {
        fprintf(stderr, "odosil-fw-runner: --hal-trace %s: write failed\n", trace_path);
        return 1;
    }
    if ((outputs != NULL) && (fclose(outputs) != 0)) write_failed = 1;
    lcm_eventlog_destroy(out);
    free(out_buf);
    if ((in.fd >= 0) && (in.fd != STDIN_FILENO)) (void)close(in.fd);
    free(in.buf);
    in.buf = NULL;
    if ((in.record != NULL) && (fclose(in.record) != 0)) in.record_failed = 1;
    if ((g_lcm_in != NULL) && (sil_lcm_input_close(g_lcm_in) != 0)) in.record_failed = 1;
    g_lcm_in = NULL;
    if (g_can_socket != NULL) sil_socketcan_close(g_can_socket);
    g_can_socket = NULL;
    if (write_failed)
    {
        fprintf(stderr, "odosil-fw-runner: %s: write failed\n", out_path);
        return 1;
    }
    if (in.record_failed)
    {
        fprintf(stderr, "odosil-fw-runner: %s: record write failed\n", record_path);
        return 1;
    }
    ev_start = in.event_start;
    if (damaged)
    {
        fprintf(stderr, "odosil-fw-runner: %s: damaged event stream at byte offset %" PRIu64 "\n", in_path, ev_start);
        return 1;
    }
    if (pending)
    {
        fprintf(stderr, "odosil-fw-runner: %s: stream ended inside a cycle (after %" PRId64 " ticks, byte offset %" PRIu64 ")\n",
                in_path, ticks, ev_start);
        return 1;
    }
    return 0;
}
