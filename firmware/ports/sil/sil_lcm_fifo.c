/* sil_lcm_fifo.c - see sil_lcm_fifo.h. */
#include "sil_lcm_fifo.h"

#include <stdlib.h>
#include <string.h>

static size_t entry_size(size_t chlen, size_t datalen)
{
    return (8U + chlen + 1U + datalen + 7U) & ~(size_t)7U;
}

int sil_lcm_fifo_push(sil_lcm_fifo_t *f, const char *ch, size_t chlen, const uint8_t *data, size_t datalen)
{
    const size_t need = entry_size(chlen, datalen);
    uint8_t *e;
    uint32_t v;
    if (f->off == f->len) f->off = f->len = 0;
    if (f->len + need > f->cap)
    {
        if (f->off > 0U)
        {
            memmove(f->buf, f->buf + f->off, f->len - f->off);
            f->len -= f->off;
            f->off = 0;
        }
        if (f->len + need > f->cap)
        {
            size_t cap = (f->cap > 0U) ? f->cap : (size_t)1 << 16;
            uint8_t *b;
            while (cap < f->len + need) cap *= 2U;
            b = realloc(f->buf, cap);
            if (b == NULL) return -1;
            f->buf = b;
            f->cap = cap;
        }
    }
    e = f->buf + f->len;
    v = (uint32_t)chlen;
    memcpy(e, &v, 4);
    v = (uint32_t)datalen;
    memcpy(e + 4, &v, 4);
    memcpy(e + 8, ch, chlen);
    e[8 + chlen] = 0;
    if (datalen > 0U) memcpy(e + 9 + chlen, data, datalen);
    f->len += need;
    return 0;
}

int sil_lcm_fifo_pop(sil_lcm_fifo_t *f, sil_lcm_event_t *ev)
{
    uint32_t chlen, datalen;
    const uint8_t *e;
    if (f->off >= f->len) return 0;
    e = f->buf + f->off;
    memcpy(&chlen, e, 4);
    memcpy(&datalen, e + 4, 4);
    ev->channel = (const char *)(e + 8);
    ev->channellen = chlen;
    ev->data = e + 9 + chlen;
    ev->datalen = (int)datalen;
    f->off += entry_size(chlen, datalen);
    return 1;
}

int sil_lcm_fifo_pending(const sil_lcm_fifo_t *f)
{
    return f->off < f->len;
}

void sil_lcm_fifo_free(sil_lcm_fifo_t *f)
{
    free(f->buf);
    memset(f, 0, sizeof(*f));
}
