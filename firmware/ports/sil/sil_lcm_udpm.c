/* sil_lcm_udpm.c - see sil_lcm_udpm.h. */
#define _GNU_SOURCE
#include "sil_lcm_udpm.h"

#include <arpa/inet.h>
#include <errno.h>
#include <inttypes.h>
#include <netinet/in.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>
#include "sil_lcm_filter.h"

#define RX_BATCH 64            /* datagrams taken per recvmmsg(2) */
#define RX_SLOT 65536          /* bytes per datagram buffer (a UDP payload is at most 65507) */
#define MAX_SOURCES 8          /* publishers heard on the URL */
#define MAX_HELD 1024          /* messages of a publisher held behind a missing one */
#define GAP_TIMEOUT_S 2.0      /* a missing datagram that has not come by then is lost */

/* A message held until the ones before it have come: channel, NUL, data. */
typedef struct
{
    uint32_t seq;
    uint32_t chlen;
    uint32_t datalen;
    uint8_t *bytes;
} held_t;

/* One publisher on the URL (its address and port), with its LCM sequence numbers. */
typedef struct
{
    struct in_addr addr;
    uint16_t port; /* network order */
    uint32_t next_seq;
    held_t *held;
    size_t nheld, held_cap;
    double gap_since; /* when the oldest gap opened (held messages waiting) */
    /* the fragmented message being assembled (LC03) */
    int frag_active;
    uint32_t frag_seq, frag_size;
    uint16_t frag_count, frag_got;
    uint8_t *frag_data;
    uint8_t *frag_have;
    char frag_channel[LCM_MAX_CHANNEL + 1U];
    int frag_channel_set;
} source_t;

struct sil_lcm_udpm
{
    int fd;      /* the data socket */
    int fd_wake; /* the wake-up socket (ticks, end), or -1 without kernel filters */
    int connected; /* the sockets take only the plant's datagrams (connected to it) */
    uint8_t *rx;               /* RX_BATCH slots of RX_SLOT bytes */
    struct mmsghdr mm[RX_BATCH];
    struct iovec iov[RX_BATCH];
    struct sockaddr_in from[RX_BATCH];
    source_t src[MAX_SOURCES];
    size_t nsrc;
    sil_lcm_deliver_t deliver;
    void *user;
    sil_lcm_err_t *err;
};

static source_t *source_of(sil_lcm_udpm_t *u, const struct sockaddr_in *from)
{
    size_t i;
    for (i = 0; i < u->nsrc; i++)
        if ((u->src[i].addr.s_addr == from->sin_addr.s_addr) && (u->src[i].port == from->sin_port)) return &u->src[i];
    if (u->nsrc == MAX_SOURCES)
    {
        sil_lcm_fail(u->err, "more than %d publishers on the URL (another run on the same URL?)", MAX_SOURCES);
        return NULL;
    }
    memset(&u->src[u->nsrc], 0, sizeof(u->src[0]));
    u->src[u->nsrc].addr = from->sin_addr;
    u->src[u->nsrc].port = from->sin_port;
    u->src[u->nsrc].next_seq = 0;
    u->src[u->nsrc].gap_since = -1.0; /* marks "no message yet" until the first */
    return &u->src[u->nsrc++];
}

static const char *source_name(const source_t *s, char *buf, size_t len)
{
    char a[INET_ADDRSTRLEN];
    if (inet_ntop(AF_INET, &s->addr, a, sizeof(a)) == NULL) snprintf(a, sizeof(a), "?");
    snprintf(buf, len, "%s:%u", a, (unsigned)ntohs(s->port));
    return buf;
}

/* One complete LCM message from publisher s with sequence number seq: handed on in the
 * publisher's order. The first message heard from a publisher sets where its numbers
 * start; a later gap holds what follows until the missing message comes (a datagram that
 * overtook another on the loopback) or is declared lost. */
static void sequenced_message(sil_lcm_udpm_t *u, source_t *s, uint32_t seq, const char *ch, size_t chlen,
                              const uint8_t *data, size_t datalen)
{
    int32_t d;
    char name[48];
    if (s->gap_since < -0.5)
    {
        s->next_seq = seq;
        s->gap_since = 0.0;
    }
    d = (int32_t)(seq - s->next_seq);
    if (d < 0)
    {
        sil_lcm_fail(u->err, "publisher %s: LCM message %" PRIu32 " (%.*s) came after message %" PRIu32
                 ": duplicated, or it was overtaken by later ones before the first of them was heard",
             source_name(s, name, sizeof(name)), seq, (int)chlen, ch, s->next_seq - 1U);
        return;
    }
    if (d > 0)
    {
        held_t *h;
        if (s->nheld == MAX_HELD)
        {
            sil_lcm_fail(u->err, "publisher %s: LCM message %" PRIu32 " was lost (%d later messages came without it; "
                     "the receive buffer may be too small for the lockstep window)",
                 source_name(s, name, sizeof(name)), s->next_seq, MAX_HELD);
            return;
        }
        if (s->nheld == s->held_cap)
        {
            const size_t cap = (s->held_cap > 0U) ? 2U * s->held_cap : 16U;
            held_t *nh = realloc(s->held, cap * sizeof(*nh));
            if (nh == NULL)
            {
                sil_lcm_fail(u->err, "out of memory while receiving");
                return;
            }
            s->held = nh;
            s->held_cap = cap;
        }
        h = &s->held[s->nheld];
        h->bytes = malloc(chlen + 1U + datalen);
        if (h->bytes == NULL)
        {
            sil_lcm_fail(u->err, "out of memory while receiving");
            return;
        }
        memcpy(h->bytes, ch, chlen);
        h->bytes[chlen] = 0;
        if (datalen > 0U) memcpy(h->bytes + chlen + 1U, data, datalen);
        h->seq = seq;
        h->chlen = (uint32_t)chlen;
        h->datalen = (uint32_t)datalen;
        if (s->nheld == 0U) s->gap_since = sil_lcm_now_s();
        s->nheld++;
        return;
    }
    u->deliver(u->user, ch, chlen, data, datalen);
    s->next_seq++;
    while (s->nheld > 0U)
    {
        size_t i;
        for (i = 0; (i < s->nheld) && (s->held[i].seq != s->next_seq); i++)
        {
        }
        if (i == s->nheld)
        {
            s->gap_since = sil_lcm_now_s(); /* another gap: its own clock */
            break;
        }
        u->deliver(u->user, (const char *)s->held[i].bytes, s->held[i].chlen, s->held[i].bytes + s->held[i].chlen + 1U,
                       s->held[i].datalen);
        free(s->held[i].bytes);
        s->held[i] = s->held[s->nheld - 1U];
        s->nheld--;
        s->next_seq++;
    }
}

static void fragment(sil_lcm_udpm_t *u, const struct sockaddr_in *from, const uint8_t *b, size_t len)
{
    source_t *s;
    char name[48];
    const uint32_t seq = sil_lcm_be32(b + 4), size = sil_lcm_be32(b + 8), off = sil_lcm_be32(b + 12);
    const uint16_t no = sil_lcm_be16(b + 16), count = sil_lcm_be16(b + 18);
    const uint8_t *p = b + LCM_LONG_HEADER;
    size_t plen = len - LCM_LONG_HEADER;
    const char *ch = NULL;
    size_t chlen = 0;
    if (no == 0U)
    {
        const size_t maxch = (plen < LCM_MAX_CHANNEL + 1U) ? plen : LCM_MAX_CHANNEL + 1U;
        const uint8_t *nul = memchr(p, 0, maxch);
        if (nul == NULL) return; /* not an LCM fragment: ignored, as liblcm does */
        ch = (const char *)p;
        chlen = (size_t)(nul - p);
        p += chlen + 1U;
        plen -= chlen + 1U;
    }
    if ((size > SIL_LCM_MAX_MESSAGE) || (count == 0U) || (no >= count) || ((uint64_t)off + plen > size)) return;
    s = source_of(u, from);
    if (s == NULL) return;
    if (s->frag_active && (s->frag_seq != seq))
    {
        sil_lcm_fail(u->err, "publisher %s: a fragment of LCM message %" PRIu32 " came before message %" PRIu32
                 " was complete (a fragment lost or reordered)", source_name(s, name, sizeof(name)), seq, s->frag_seq);
        return;
    }
    if (!s->frag_active)
    {
        s->frag_data = malloc(size > 0U ? size : 1U);
        s->frag_have = calloc(count, 1);
        if ((s->frag_data == NULL) || (s->frag_have == NULL))
        {
            free(s->frag_data);
            free(s->frag_have);
            s->frag_data = s->frag_have = NULL;
            sil_lcm_fail(u->err, "out of memory while receiving");
            return;
        }
        s->frag_active = 1;
        s->frag_seq = seq;
        s->frag_size = size;
        s->frag_count = count;
        s->frag_got = 0;
        s->frag_channel_set = 0;
    }
    if ((size != s->frag_size) || (count != s->frag_count) || s->frag_have[no])
    {
        sil_lcm_fail(u->err, "publisher %s: inconsistent or repeated fragment %u of LCM message %" PRIu32,
             source_name(s, name, sizeof(name)), (unsigned)no, seq);
        return;
    }
    s->frag_have[no] = 1;
    s->frag_got++;
    if (plen > 0U) memcpy(s->frag_data + off, p, plen);
    if (ch != NULL)
    {
        memcpy(s->frag_channel, ch, chlen);
        s->frag_channel[chlen] = 0;
        s->frag_channel_set = 1;
    }
    if (s->frag_got == s->frag_count)
    {
        s->frag_active = 0;
        if (s->frag_channel_set)
            sequenced_message(u, s, seq, s->frag_channel, strlen(s->frag_channel), s->frag_data, s->frag_size);
        free(s->frag_data);
        free(s->frag_have);
        s->frag_data = s->frag_have = NULL;
    }
}

/* The publisher of the header is the plant: from now on the kernel hands the sockets its
 * datagrams only (a connected UDP socket receives from its peer alone), so the runner's
 * own messages and any other publisher's are not even copied to them. Only a saving:
 * without it they are filtered or dropped as before. */
static void connect_to_plant(sil_lcm_udpm_t *u, const struct sockaddr_in *from)
{
    u->connected = 1;
    (void)connect(u->fd, (const struct sockaddr *)from, sizeof(*from));
    if (u->fd_wake >= 0) (void)connect(u->fd_wake, (const struct sockaddr *)from, sizeof(*from));
}

static void datagram(sil_lcm_udpm_t *u, const struct sockaddr_in *from, const uint8_t *b, size_t len)
{
    uint32_t magic;
    if (len < LCM_SHORT_HEADER) return; /* not LCM: ignored, as liblcm does */
    magic = sil_lcm_be32(b);
    if (magic == LCM_MAGIC_SHORT)
    {
        const size_t rest = len - LCM_SHORT_HEADER;
        const size_t maxch = (rest < LCM_MAX_CHANNEL + 1U) ? rest : LCM_MAX_CHANNEL + 1U;
        const uint8_t *ch = b + LCM_SHORT_HEADER;
        const uint8_t *nul = memchr(ch, 0, maxch);
        source_t *s;
        size_t chlen;
        if (nul == NULL) return;
        chlen = (size_t)(nul - ch);
        if (!u->connected && (chlen == 13U) && (memcmp(ch, "ODOSIL_HEADER", 13) == 0)) connect_to_plant(u, from);
        s = source_of(u, from);
        if (s != NULL) sequenced_message(u, s, sil_lcm_be32(b + 4), (const char *)ch, chlen, nul + 1, rest - chlen - 1U);
    }
    else if ((magic == LCM_MAGIC_LONG) && (len >= LCM_LONG_HEADER))
    {
        fragment(u, from, b, len);
    }
}

/* Takes every datagram waiting on fd, up to RX_BATCH (no wait): >0 read, 0 none, -1 failed. */
static int rx_batch(sil_lcm_udpm_t *u, int fd)
{
    int n, i;
    for (i = 0; i < RX_BATCH; i++)
    {
        u->mm[i].msg_hdr.msg_namelen = sizeof(u->from[i]);
        u->mm[i].msg_hdr.msg_flags = 0;
    }
    n = recvmmsg(fd, u->mm, RX_BATCH, MSG_DONTWAIT, NULL);
    if (n < 0)
    {
        if ((errno == EAGAIN) || (errno == EWOULDBLOCK) || (errno == EINTR)) return 0;
        sil_lcm_fail(u->err, "LCM receive failed (%s)", strerror(errno));
        return -1;
    }
    for (i = 0; (i < n) && !u->err->failed; i++)
        if (u->mm[i].msg_hdr.msg_namelen >= sizeof(struct sockaddr_in))
            datagram(u, &u->from[i], u->rx + (size_t)i * RX_SLOT, u->mm[i].msg_len);
    return u->err->failed ? -1 : n;
}

/* Group, port and receive buffer of a udpm:// URL (liblcm's defaults 239.255.76.67:7667). */
static int parse_udpm(const char *url, struct in_addr *group, uint16_t *port, long *recv_buf, char *err, size_t errlen)
{
    char host[64];
    const char *hp = url + 7, *q = strchr(hp, '?');
    const size_t hlen = (q != NULL) ? (size_t)(q - hp) : strlen(hp);
    const char *colon;
    long p = 7667;
    *recv_buf = 0;
    if (hlen >= sizeof(host))
    {
        snprintf(err, errlen, "%s: the address part is too long", url);
        return -1;
    }
    memcpy(host, hp, hlen);
    host[hlen] = 0;
    if (hlen == 0U) snprintf(host, sizeof(host), "239.255.76.67:7667");
    colon = strchr(host, ':');
    if (colon != NULL)
    {
        char *end = NULL;
        p = strtol(colon + 1, &end, 10);
        if ((end == colon + 1) || (*end != 0) || (p < 0) || (p > 65535))
        {
            snprintf(err, errlen, "%s: bad port (expected 0..65535)", url);
            return -1;
        }
        host[colon - host] = 0;
    }
    if (inet_aton(host, group) == 0)
    {
        snprintf(err, errlen, "%s: bad multicast address '%s'", url, host);
        return -1;
    }
    *port = (uint16_t)p;
    while (q != NULL)
    {
        const char *key = q + 1;
        q = strchr(key, '&');
        if (strncmp(key, "recv_buf_size=", 14) == 0)
        {
            char *end = NULL;
            const long v = strtol(key + 14, &end, 0);
            if ((end == key + 14) || ((*end != 0) && (*end != '&')) || (v < 0))
            {
                snprintf(err, errlen, "%s: recv_buf_size: expected a number of bytes >= 0", url);
                return -1;
            }
            *recv_buf = v;
        }
    }
    return 0;
}

static int join(int *fd, const struct in_addr *group, uint16_t port, long recv_buf)
{
    const int one = 1;
    struct sockaddr_in a;
    struct ip_mreq mreq;
    *fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (*fd < 0) return -1;
    if ((recv_buf > 0) && (recv_buf <= 0x7FFFFFFF))
    {
        const int rb = (int)recv_buf; /* the kernel grants at most net.core.rmem_max */
        (void)setsockopt(*fd, SOL_SOCKET, SO_RCVBUF, &rb, sizeof(rb));
    }
    memset(&a, 0, sizeof(a));
    a.sin_family = AF_INET;
    a.sin_addr = *group;
    a.sin_port = htons(port);
    memset(&mreq, 0, sizeof(mreq));
    mreq.imr_multiaddr = *group;
    mreq.imr_interface.s_addr = htonl(INADDR_ANY);
    if ((setsockopt(*fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one)) != 0) ||
        (bind(*fd, (struct sockaddr *)&a, sizeof(a)) != 0) ||
        (setsockopt(*fd, IPPROTO_IP, IP_ADD_MEMBERSHIP, &mreq, sizeof(mreq)) != 0))
        return -1;
    return 0;
}

/* The data socket and, where the kernel filters work, the wake-up socket; both joined to
 * the URL's group and port, both with the URL's receive buffer. */
static int open_sockets(sil_lcm_udpm_t *u, const char *url, char *err, size_t errlen)
{
    struct in_addr group;
    uint16_t port;
    long recv_buf;
    int i;
    if (parse_udpm(url, &group, &port, &recv_buf, err, errlen) != 0) return -1;
    if (join(&u->fd, &group, port, recv_buf) != 0)
    {
        snprintf(err, errlen, "%s: cannot join the multicast group (%s; is multicast usable on the loopback? If not, "
                 "use the pipe transport)", url, strerror(errno));
        return -1;
    }
    if (sil_lcm_filter_works(0) && sil_lcm_filter_works(1))
    {
        if ((join(&u->fd_wake, &group, port, recv_buf) != 0) || (sil_lcm_filter_attach(u->fd_wake, 1) != 0) ||
            (sil_lcm_filter_attach(u->fd, 0) != 0))
        {
            /* back to one socket that takes everything */
            if (u->fd_wake >= 0) (void)close(u->fd_wake);
            u->fd_wake = -1;
            sil_lcm_filter_detach(u->fd);
        }
    }
    u->rx = malloc((size_t)RX_BATCH * RX_SLOT);
    if (u->rx == NULL)
    {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    for (i = 0; i < RX_BATCH; i++)
    {
        u->iov[i].iov_base = u->rx + (size_t)i * RX_SLOT;
        u->iov[i].iov_len = RX_SLOT;
        memset(&u->mm[i], 0, sizeof(u->mm[i]));
        u->mm[i].msg_hdr.msg_name = &u->from[i];
        u->mm[i].msg_hdr.msg_namelen = sizeof(u->from[i]);
        u->mm[i].msg_hdr.msg_iov = &u->iov[i];
        u->mm[i].msg_hdr.msg_iovlen = 1;
    }
    return 0;
}

static double oldest_gap(const sil_lcm_udpm_t *u, const source_t **which)
{
    double t = -1.0;
    size_t i;
    *which = NULL;
    for (i = 0; i < u->nsrc; i++)
        if ((u->src[i].nheld > 0U) && ((t < 0.0) || (u->src[i].gap_since < t)))
        {
            t = u->src[i].gap_since;
            *which = &u->src[i];
        }
    return t;
}

sil_lcm_udpm_t *sil_lcm_udpm_open(const char *url, sil_lcm_deliver_t deliver, void *user, sil_lcm_err_t *fail,
                                  char *err, size_t errlen)
{
    sil_lcm_udpm_t *u = calloc(1, sizeof(*u));
    if (u == NULL)
    {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    u->fd = -1;
    u->fd_wake = -1;
    u->deliver = deliver;
    u->user = user;
    u->err = fail;
    if (open_sockets(u, url, err, errlen) != 0)
    {
        sil_lcm_udpm_close(u);
        return NULL;
    }
    return u;
}

int sil_lcm_udpm_receive(sil_lcm_udpm_t *u)
{
    int got = rx_batch(u, u->fd);
    if ((got >= 0) && (u->fd_wake >= 0))
    {
        const int w = rx_batch(u, u->fd_wake);
        got = (w < 0) ? w : got + w;
    }
    return got;
}

int sil_lcm_udpm_gap(sil_lcm_udpm_t *u, double now_s)
{
    const source_t *gap;
    const double gap_t = oldest_gap(u, &gap);
    if (gap == NULL) return 0;
    if (now_s - gap_t > GAP_TIMEOUT_S)
    {
        char name[48];
        sil_lcm_fail(u->err, "publisher %s: LCM message %" PRIu32 " was lost (%zu later messages came without it "
                             "within %g s)", source_name(gap, name, sizeof(name)), gap->next_seq, gap->nheld, GAP_TIMEOUT_S);
        return -1;
    }
    return 1;
}

int sil_lcm_udpm_wait(sil_lcm_udpm_t *u, int gap_open, int wait_ms)
{
    struct pollfd pf[2];
    nfds_t npf = 0;
    /* Asleep until a tick (or the end) comes: the events before it are on the data
     * socket by then and are read with it, in one batch. While a datagram is missing
     * (one overtaken on the loopback), the data socket wakes too. */
    if ((u->fd_wake < 0) || gap_open)
    {
        pf[npf].fd = u->fd;
        pf[npf].events = POLLIN;
        pf[npf].revents = 0;
        npf++;
    }
    if (u->fd_wake >= 0)
    {
        pf[npf].fd = u->fd_wake;
        pf[npf].events = POLLIN;
        pf[npf].revents = 0;
        npf++;
    }
    return poll(pf, npf, wait_ms);
}

int sil_lcm_udpm_kernel_filter(const sil_lcm_udpm_t *u)
{
    return (u != NULL) && (u->fd_wake >= 0);
}

void sil_lcm_udpm_close(sil_lcm_udpm_t *u)
{
    size_t i, k;
    if (u == NULL) return;
    if (u->fd >= 0) (void)close(u->fd);
    if (u->fd_wake >= 0) (void)close(u->fd_wake);
    for (i = 0; i < u->nsrc; i++)
    {
        for (k = 0; k < u->src[i].nheld; k++) free(u->src[i].held[k].bytes);
        free(u->src[i].held);
        free(u->src[i].frag_data);
        free(u->src[i].frag_have);
    }
    free(u->rx);
    free(u);
}
