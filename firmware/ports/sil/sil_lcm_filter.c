/* sil_lcm_filter.c - see sil_lcm_filter.h. */
#define _GNU_SOURCE
#include "sil_lcm_filter.h"

#include <arpa/inet.h>
#include <linux/filter.h>
#include <netinet/in.h>
#include <poll.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>
#include "sil_lcm_wire.h"

/* Classic BPF over a UDP datagram (offset 0: the UDP header, 8 bytes; the LCM header at 8,
 * the channel of a short message at 16). A pattern with its NUL is an exact channel name,
 * without it a prefix. The data socket drops LCM short messages on the runner's own
 * channels and on the wake-up channels, and accepts everything else (fragments and other
 * channels are sorted in user space); the wake-up socket accepts only LCM short messages on
 * the wake-up channels. */
typedef struct
{
    const char *name;
    int exact;
} pattern_t;

static const pattern_t k_data_drops[] = {
    {"ODOSIL_REPORT_", 0}, {"ODOSIL_CAN0_TX", 1}, {"ODOSIL_LOCKSTEP_ACK", 1}, {"ODOSIL_TICK", 1}, {"ODOSIL_END", 1},
};
static const pattern_t k_wake_accepts[] = {{"ODOSIL_TICK", 1}, {"ODOSIL_END", 1}};

#define BPF_MAX 160
#define UDP_HDR 8U
#define BPF_KEEP 0xFFFFFFFFU

/* Builds the program: a datagram matching one of the patterns gets `on_match` (0: drop,
 * BPF_KEEP: accept), any other datagram `otherwise`. */
static size_t build_filter(struct sock_filter *prog, const pattern_t *pat, size_t npat, uint32_t on_match,
                           uint32_t otherwise)
{
    size_t n = 0, i, p;
    size_t other_jumps[2];
    size_t nother = 0;
    const uint32_t chan = UDP_HDR + LCM_SHORT_HEADER;
    prog[n++] = (struct sock_filter)BPF_STMT(BPF_LD | BPF_W | BPF_LEN, 0);
    other_jumps[nother++] = n;
    prog[n++] = (struct sock_filter)BPF_JUMP(BPF_JMP | BPF_JGE | BPF_K, chan + 4U, 0, 0);
    prog[n++] = (struct sock_filter)BPF_STMT(BPF_LD | BPF_W | BPF_ABS, UDP_HDR);
    other_jumps[nother++] = n;
    prog[n++] = (struct sock_filter)BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, LCM_MAGIC_SHORT, 0, 0);
    for (p = 0; p < npat; p++)
    {
        const size_t nb = strlen(pat[p].name) + (pat[p].exact ? 1U : 0U);
        const size_t words = (nb + 3U) / 4U;
        size_t next_jumps[1U + (LCM_MAX_CHANNEL + 4U) / 4U];
        size_t nnext = 0;
        prog[n++] = (struct sock_filter)BPF_STMT(BPF_LD | BPF_W | BPF_LEN, 0);
        next_jumps[nnext++] = n;
        prog[n++] = (struct sock_filter)BPF_JUMP(BPF_JMP | BPF_JGE | BPF_K, chan + 4U * (uint32_t)words, 0, 0);
        for (i = 0; i < words; i++)
        {
            uint32_t v = 0, mask = 0;
            size_t k;
            for (k = 0; k < 4U; k++)
            {
                const size_t at = 4U * i + k;
                v <<= 8;
                mask <<= 8;
                if (at < nb)
                {
                    v |= (uint8_t)pat[p].name[at]; /* the NUL of an exact name is 0 */
                    mask |= 0xFFU;
                }
            }
            prog[n++] = (struct sock_filter)BPF_STMT(BPF_LD | BPF_W | BPF_ABS, chan + 4U * (uint32_t)i);
            if (mask != 0xFFFFFFFFU) prog[n++] = (struct sock_filter)BPF_STMT(BPF_ALU | BPF_AND | BPF_K, mask);
            next_jumps[nnext++] = n;
            prog[n++] = (struct sock_filter)BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, v, 0, 0);
        }
        prog[n++] = (struct sock_filter)BPF_STMT(BPF_RET | BPF_K, on_match);
        for (i = 0; i < nnext; i++) prog[next_jumps[i]].jf = (uint8_t)(n - next_jumps[i] - 1U);
    }
    for (i = 0; i < nother; i++) prog[other_jumps[i]].jf = (uint8_t)(n - other_jumps[i] - 1U);
    prog[n++] = (struct sock_filter)BPF_STMT(BPF_RET | BPF_K, otherwise);
    return n;
}

int sil_lcm_filter_attach(int fd, int wake)
{
    struct sock_filter prog[BPF_MAX];
    struct sock_fprog fp;
    fp.len = wake ? (unsigned short)build_filter(prog, k_wake_accepts, sizeof(k_wake_accepts) / sizeof(k_wake_accepts[0]),
                                                 BPF_KEEP, 0)
                  : (unsigned short)build_filter(prog, k_data_drops, sizeof(k_data_drops) / sizeof(k_data_drops[0]), 0,
                                                 BPF_KEEP);
    fp.filter = prog;
    return setsockopt(fd, SOL_SOCKET, SO_ATTACH_FILTER, &fp, sizeof(fp));
}

static size_t short_message(uint8_t *b, size_t cap, const char *ch, const char *payload)
{
    const size_t chlen = strlen(ch) + 1U, plen = strlen(payload);
    if (LCM_SHORT_HEADER + chlen + plen > cap) return 0;
    b[0] = 0x4c;
    b[1] = 0x43;
    b[2] = 0x30;
    b[3] = 0x32;
    memset(b + 4, 0, 4);
    memcpy(b + LCM_SHORT_HEADER, ch, chlen);
    memcpy(b + LCM_SHORT_HEADER + chlen, payload, plen);
    return LCM_SHORT_HEADER + chlen + plen;
}

/* A filter does what it says on a loopback socket pair: of the channels sent, exactly the
 * expected ones pass, in order (else the runner reads one socket without filter and sorts
 * every datagram itself). */
int sil_lcm_filter_works(int wake)
{
    static const char *const sent[] = {"ODOSIL_REPORT_SCMT", "ODOSIL_CAN0", "ODOSIL_LOCKSTEP_ACK", "ODOSIL_CAN0_TX",
                                       "ODOSIL_TICK", "ODOSIL_GIT", "ODOSIL_END", "ODOSIL_TICKX"};
    static const char *const data_passed[] = {"ODOSIL_CAN0", "ODOSIL_GIT", "ODOSIL_TICKX"};
    static const char *const wake_passed[] = {"ODOSIL_TICK", "ODOSIL_END"};
    const char *const *passed = wake ? wake_passed : data_passed;
    const size_t npassed = wake ? 2U : 3U;
    const int rx = socket(AF_INET, SOCK_DGRAM, 0), tx = socket(AF_INET, SOCK_DGRAM, 0);
    int ok = 0;
    if ((rx >= 0) && (tx >= 0))
    {
        struct sockaddr_in a;
        socklen_t alen = sizeof(a);
        memset(&a, 0, sizeof(a));
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        if ((bind(rx, (struct sockaddr *)&a, sizeof(a)) == 0) && (getsockname(rx, (struct sockaddr *)&a, &alen) == 0) &&
            (sil_lcm_filter_attach(rx, wake) == 0))
        {
            uint8_t b[128];
            size_t i;
            struct pollfd pf;
            ok = 1;
            for (i = 0; i < sizeof(sent) / sizeof(sent[0]); i++)
            {
                const size_t n = short_message(b, sizeof(b), sent[i], "12345678abcdefgh");
                if (sendto(tx, b, n, 0, (struct sockaddr *)&a, sizeof(a)) != (ssize_t)n) ok = 0;
            }
            for (i = 0; ok && (i < npassed); i++)
            {
                ssize_t got;
                pf.fd = rx;
                pf.events = POLLIN;
                pf.revents = 0;
                if (poll(&pf, 1, 200) != 1)
                {
                    ok = 0;
                    break;
                }
                got = recv(rx, b, sizeof(b), MSG_DONTWAIT);
                ok = (got > (ssize_t)LCM_SHORT_HEADER) && (got < (ssize_t)sizeof(b)) &&
                     (strcmp((const char *)b + LCM_SHORT_HEADER, passed[i]) == 0);
            }
            pf.fd = rx;
            pf.events = POLLIN;
            pf.revents = 0;
            if (ok && (poll(&pf, 1, 20) != 0)) ok = 0; /* something that should be dropped came through */
        }
    }
    if (rx >= 0) (void)close(rx);
    if (tx >= 0) (void)close(tx);
    return ok;
}

void sil_lcm_filter_detach(int fd)
{
    (void)setsockopt(fd, SOL_SOCKET, SO_DETACH_FILTER, NULL, 0);
}
