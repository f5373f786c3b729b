/* Requirements: the SIL runner's live LCM input (firmware/ports/sil/sil_lcm_input.h,
 * docs/interfaces.md "Live transport: LCM") receives what liblcm publishes on udpm:// exactly:
 * short messages and messages liblcm splits into fragments are decoded byte for byte, in the
 * publisher's order (sil_lcm_udpm.c: framing, fragment reassembly, sequence numbers, with the
 * kernel filters of sil_lcm_filter.c where they work); the stream input (sil_lcm_input.c, its
 * queue sil_lcm_fifo.c) hands out the ODOSIL_* channels only, not the runner's own, and ends at
 * ODOSIL_END when the counts agree. The publisher is liblcm itself (lcm_publish), not a copy of
 * its encoder. The URL is a group on the loopback with a port of this process's own and a
 * receive buffer that holds every message of a test. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <cmocka.h>
#include <lcm/lcm.h>
#include "odosil_lcm_lockstep_t.h"
#include "sil_lcm_fifo.h"
#include "sil_lcm_input.h"
#include "sil_lcm_udpm.h"
#include "sil_lcm_wire.h"

static char url[128];

/* One message of a test: channel, size, and bytes from a seed. */
typedef struct
{
    const char *channel;
    size_t size;
    uint32_t seed;
} msg_t;

/* Short messages (up to 65 400 bytes: one LC02 datagram each), and two that liblcm sends as
   LC03 fragments (200 000 bytes: 4, 1 000 000 bytes: 16), on ODOSIL_* channels and one other. */
static const msg_t k_msgs[] = {
    {"ODOSIL_CAN0", 29, 1U},       {"ODOSIL_GIT", 1200, 2U},        {"OTHER_CHANNEL", 16, 3U},
    {"ODOSIL_TRUTH", 200000, 4U},  {"ODOSIL_BALISE", 65400, 5U},    {"ODOSIL_TICK", 24, 6U},
    {"ODOSIL_LARGE", 1000000, 7U}, {"ODOSIL_CAN0", 29, 8U},
};
#define N_MSGS (sizeof(k_msgs) / sizeof(k_msgs[0]))

static uint8_t *bytes_of(const msg_t *m)
{
    uint8_t *b = malloc(m->size);
    uint32_t x = m->seed * 2654435761U + 1U;
    size_t i;
    assert_non_null(b);
    for (i = 0; i < m->size; i++)
    {
        x = x * 1664525U + 1013904223U;
        b[i] = (uint8_t)(x >> 24);
    }
    return b;
}

static void publish_all(lcm_t *pub)
{
    size_t i;
    for (i = 0; i < N_MSGS; i++)
    {
        uint8_t *b = bytes_of(&k_msgs[i]);
        assert_int_equal(lcm_publish(pub, k_msgs[i].channel, b, (unsigned int)k_msgs[i].size), 0);
        free(b);
    }
}

static void check_message(const msg_t *m, const char *ch, size_t chlen, const uint8_t *data, size_t datalen)
{
    uint8_t *want = bytes_of(m);
    assert_int_equal(chlen, strlen(m->channel));
    assert_memory_equal(ch, m->channel, chlen);
    assert_int_equal(datalen, m->size);
    assert_memory_equal(data, want, datalen);
    free(want);
}

/* What the udpm receive path delivered: copies, in order. */
typedef struct
{
    size_t n;
    char *ch[16];
    size_t chlen[16];
    uint8_t *data[16];
    size_t datalen[16];
} got_t;

static void collect(void *user, const char *ch, size_t chlen, const uint8_t *data, size_t datalen)
{
    got_t *g = user;
    if (g->n == 16U) return;
    g->ch[g->n] = malloc(chlen + 1U);
    g->data[g->n] = malloc(datalen + 1U);
    memcpy(g->ch[g->n], ch, chlen);
    memcpy(g->data[g->n], data, datalen);
    g->chlen[g->n] = chlen;
    g->datalen[g->n] = datalen;
    g->n++;
}

static void test_udpm_receive_decodes_liblcm_short_and_fragmented_messages_exactly_in_order(void **s)
{
    sil_lcm_err_t fail;
    got_t got;
    char err[256];
    sil_lcm_udpm_t *u;
    lcm_t *pub;
    size_t i;
    int rounds;
    (void)s;
    memset(&fail, 0, sizeof(fail));
    memset(&got, 0, sizeof(got));
    u = sil_lcm_udpm_open(url, collect, &got, &fail, err, sizeof(err));
    assert_non_null(u);
    print_message("%s: kernel filters %s\n", url,
                  sil_lcm_udpm_kernel_filter(u) ? "in use (wake-up socket for ODOSIL_TICK)" : "not usable here (one socket)");
    pub = lcm_create(url);
    assert_non_null(pub);
    publish_all(pub);
    for (rounds = 0; (rounds < 100) && (got.n < N_MSGS) && !fail.failed; rounds++)
    {
        if (sil_lcm_udpm_receive(u) == 0) (void)sil_lcm_udpm_wait(u, 1, 20);
    }
    if (fail.failed) fail_msg("%s", fail.msg);
    /* every channel the kernel filters pass (ODOSIL_TICK by the wake-up socket), none dropped */
    assert_int_equal(got.n, N_MSGS);
    for (i = 0; i < N_MSGS; i++)
    {
        check_message(&k_msgs[i], got.ch[i], got.chlen[i], got.data[i], got.datalen[i]);
        free(got.ch[i]);
        free(got.data[i]);
    }
    lcm_destroy(pub);
    sil_lcm_udpm_close(u);
}

static void publish_end(lcm_t *pub, int32_t n_events)
{
    odosil_lcm_lockstep_t end;
    uint8_t buf[64];
    int len;
    end.t_ns = 0;
    end.cycle = 0;
    end.n_events = n_events;
    end.status = 0;
    len = odosil_lcm_lockstep_t_encoded_size(&end);
    assert_true((len > 0) && (len <= (int)sizeof(buf)));
    assert_int_equal(odosil_lcm_lockstep_t_encode(buf, 0, len, &end), len);
    assert_int_equal(lcm_publish(pub, "ODOSIL_END", buf, (unsigned int)len), 0);
}

static void test_lcm_input_hands_out_the_odosil_channels_as_published_but_not_the_runners_own(void **s)
{
    char err[256];
    sil_lcm_input_t *in;
    lcm_t *pub;
    lcm_t *runner_like;
    sil_lcm_event_t ev;
    size_t i;
    int32_t expected = 0;
    static const uint8_t own[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    (void)s;
    in = sil_lcm_input_open(url, NULL, 5.0, err, sizeof(err));
    assert_non_null(in);
    pub = lcm_create(url);
    runner_like = lcm_create(url); /* another publisher on the URL, as the runner's reports are */
    assert_non_null(pub);
    assert_non_null(runner_like);
    assert_int_equal(lcm_publish(runner_like, "ODOSIL_REPORT_SCMT", own, sizeof(own)), 0);
    publish_all(pub);
    assert_int_equal(lcm_publish(runner_like, "ODOSIL_CAN0_TX", own, sizeof(own)), 0);
    for (i = 0; i < N_MSGS; i++)
        if (strncmp(k_msgs[i].channel, "ODOSIL_", 7) == 0) expected++;
    publish_end(pub, expected);
    for (i = 0; i < N_MSGS; i++)
    {
        if (strncmp(k_msgs[i].channel, "ODOSIL_", 7) != 0) continue;
        if (sil_lcm_input_next(in, &ev, err, sizeof(err)) != 1) fail_msg("message %zu: %s", i, err);
        assert_int_equal(ev.channel[ev.channellen], '\0');
        check_message(&k_msgs[i], ev.channel, ev.channellen, ev.data, (size_t)ev.datalen);
    }
    /* ODOSIL_END with the counts of what was handed out: the stream ended normally */
    assert_int_equal(sil_lcm_input_next(in, &ev, err, sizeof(err)), 0);
    lcm_destroy(runner_like);
    lcm_destroy(pub);
    assert_int_equal(sil_lcm_input_close(in), 0);
}

static void test_lcm_fifo_keeps_the_order_and_the_bytes_across_growth_and_reuse(void **s)
{
    sil_lcm_fifo_t f;
    sil_lcm_event_t ev;
    uint8_t data[3000];
    char ch[32];
    int k;
    (void)s;
    memset(&f, 0, sizeof(f));
    for (k = 0; k < 3000; k++) data[k] = (uint8_t)(k * 7);
    /* 100 pushes of up to 3000 bytes (beyond the first 64 KiB buffer), popped in two halves
       with pushes in between (the buffer compacted and reused) */
    for (k = 0; k < 100; k++)
    {
        snprintf(ch, sizeof(ch), "ODOSIL_%d", k);
        assert_int_equal(sil_lcm_fifo_push(&f, ch, strlen(ch), data, (size_t)(k * 30)), 0);
        if (k == 49)
        {
            int j;
            for (j = 0; j < 25; j++)
            {
                assert_int_equal(sil_lcm_fifo_pop(&f, &ev), 1);
                snprintf(ch, sizeof(ch), "ODOSIL_%d", j);
                assert_string_equal(ev.channel, ch);
                assert_int_equal(ev.datalen, j * 30);
                assert_memory_equal(ev.data, data, (size_t)ev.datalen);
            }
        }
    }
    for (k = 25; k < 100; k++)
    {
        assert_true(sil_lcm_fifo_pending(&f));
        assert_int_equal(sil_lcm_fifo_pop(&f, &ev), 1);
        snprintf(ch, sizeof(ch), "ODOSIL_%d", k);
        assert_string_equal(ev.channel, ch);
        assert_int_equal(ev.channellen, strlen(ch));
        assert_int_equal(ev.datalen, k * 30);
        assert_memory_equal(ev.data, data, (size_t)ev.datalen);
    }
    assert_false(sil_lcm_fifo_pending(&f));
    assert_int_equal(sil_lcm_fifo_pop(&f, &ev), 0);
    sil_lcm_fifo_free(&f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_lcm_fifo_keeps_the_order_and_the_bytes_across_growth_and_reuse),
        cmocka_unit_test(test_udpm_receive_decodes_liblcm_short_and_fragmented_messages_exactly_in_order),
        cmocka_unit_test(test_lcm_input_hands_out_the_odosil_channels_as_published_but_not_the_runners_own),
    };
    /* a port of this process's own: tests of other processes on the same group do not mix */
    snprintf(url, sizeof(url), "udpm://239.255.76.67:%d?ttl=0&recv_buf_size=4194304", 20000 + (int)(getpid() % 20000));
    return cmocka_run_group_tests(tests, NULL, NULL);
}
