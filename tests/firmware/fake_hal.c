#include <string.h>
#include <math.h>
#include "fake_hal.h"

fake_hal_t fake;

void fake_reset(void)
{
    memset(&fake, 0, sizeof(fake));
}

void fake_rx_push(uint32_t id, const uint8_t data[8], uint32_t rx_us)
{
    odo_hal_can_frame_t *f = &fake.rx[(fake.rx_head + fake.rx_len) % FAKE_RX_MAX];
    f->id = id;
    f->extended = 0;
    f->dlc = 8;
    memcpy(f->data, data, 8);
    f->rx_us = rx_us;
    fake.rx_len++;
}

static void edge(uint32_t tacho, int ch, uint32_t t_us, int up)
{
    odo_hal_capture_t *c = &fake.cap[tacho];
    c->edge_count[ch]++;
    c->last_edge_us[ch] = t_us;
    c->level[ch] ^= 1U;
    c->quad_count += up ? 1U : 0xFFFFFFFFU;
}

void fake_wheel_move(wheel_t *w, uint32_t tacho, double s_m, uint32_t t_us)
{
    const int64_t k = (int64_t)floor(s_m / w->edge_len_m);
    /* state k mod 4: 0 (0,0), 1 (1,0), 2 (1,1), 3 (0,1): A toggles leaving even states upwards */
    while (w->k < k)
    {
        edge(tacho, ((w->k & 1) == 0) ? 0 : 1, t_us, 1);
        w->k++;
    }
    while (w->k > k)
    {
        w->k--;
        edge(tacho, ((w->k & 1) == 0) ? 0 : 1, t_us, 0);
    }
}

static double flanked_edge_m(const wheel_t *w, int64_t j, double flank_m)
{
    return ((double)j * w->edge_len_m) + (((j & 1) != 0) ? flank_m : -flank_m);
}

void fake_wheel_move_flanked(wheel_t *w, uint32_t tacho, double s_m, uint32_t t_us, double flank_m)
{
    while (s_m >= flanked_edge_m(w, w->k + 1, flank_m))
    {
        edge(tacho, ((w->k & 1) == 0) ? 0 : 1, t_us, 1);
        w->k++;
    }
    while (s_m < flanked_edge_m(w, w->k, flank_m))
    {
        w->k--;
        edge(tacho, ((w->k & 1) == 0) ? 0 : 1, t_us, 0);
    }
}

void fake_default_params(odo_params_t *p, uint32_t imu_present)
{
    memset(p, 0, sizeof(*p));
    p->cycle_us = 10000;
    p->tacho_count = 2;
    p->tacho[0].wheel_diameter_m = 0.92f;
    p->tacho[0].pulses_per_rev = 200;
    p->tacho[1].wheel_diameter_m = 0.92f;
    p->tacho[1].pulses_per_rev = 200;
    p->wheel_diameter_tolerance = 0.01f;
    p->imu.present = imu_present;
    p->crc32 = odo_params_crc32(p);
}

/* independent CRC-8/SAE-J1850, table-free, written from the definition */
static uint8_t ref_crc8(const uint8_t *b, int n)
{
    uint8_t c = 0xFF;
    for (int i = 0; i < n; i++)
    {
        c ^= b[i];
        for (int j = 0; j < 8; j++) c = (c & 0x80) ? (uint8_t)((c << 1) ^ 0x1D) : (uint8_t)(c << 1);
    }
    return (uint8_t)(c ^ 0xFF);
}

void fake_push_e2e(uint32_t id, uint8_t counter, uint8_t d[8], uint32_t rx_us)
{
    uint8_t buf[9];
    d[1] = (uint8_t)((d[1] & 0xF0U) | (counter & 0x0FU));
    buf[0] = (uint8_t)(id & 0xFFU); /* data ID: the identifier, low byte first */
    buf[1] = (uint8_t)((id >> 8) & 0xFFU);
    memcpy(buf + 2, d + 1, 7);
    d[0] = ref_crc8(buf, 9);
    fake_rx_push(id, d, rx_us);
}

static void put_i16(uint8_t *b, float x, float lsb)
{
    const long r = lrintf(x / lsb);
    const int16_t v = (int16_t)((r > 32767L) ? 32767L : ((r < -32768L) ? -32768L : r));
    b[0] = (uint8_t)((uint16_t)v & 0xFF);
    b[1] = (uint8_t)((uint16_t)v >> 8);
}

void fake_imu_accel3(uint8_t counter, float ax, float ay, float az, uint32_t rx_us)
{
    uint8_t d[8] = {0};
    put_i16(d + 2, ax, 0.001f);
    put_i16(d + 4, ay, 0.001f);
    put_i16(d + 6, az, 0.001f);
    fake_push_e2e(0x100, counter, d, rx_us);
}

void fake_imu_accel(uint8_t counter, float ax, uint32_t rx_us)
{
    fake_imu_accel3(counter, ax, 0.0f, 9.81f, rx_us);
}

void fake_imu_gyro(uint8_t counter, float wx, float wy, float wz, uint32_t rx_us)
{
    uint8_t d[8] = {0};
    put_i16(d + 2, wx, 0.0001f);
    put_i16(d + 4, wy, 0.0001f);
    put_i16(d + 6, wz, 0.0001f);
    fake_push_e2e(0x101, counter, d, rx_us);
}

void fake_balise(uint8_t counter, uint16_t group_id, double position_m, uint8_t accuracy_halfm, uint32_t rx_us)
{
    uint8_t d[8] = {0};
    const int32_t cm = (int32_t)llround(position_m * 100.0);
    const uint32_t u = (uint32_t)cm;
    d[1] = (uint8_t)((accuracy_halfm & 0x0FU) << 4);
    d[2] = (uint8_t)(group_id & 0xFFU);
    d[3] = (uint8_t)(group_id >> 8);
    d[4] = (uint8_t)(u & 0xFFU);
    d[5] = (uint8_t)((u >> 8) & 0xFFU);
    d[6] = (uint8_t)((u >> 16) & 0xFFU);
    d[7] = (uint8_t)((u >> 24) & 0xFFU);
    fake_push_e2e(0x120, counter, d, rx_us);
}

/* ---- odo_hal.h ---- */
uint32_t odo_hal_timer_us(void) { return fake.timer_us; }

odo_status_t odo_hal_capture_read(uint32_t tacho, odo_hal_capture_t *cap)
{
    if (cap == NULL) return ODO_E_NULL;
    if ((tacho >= ODO_TACHO_MAX) || fake.capture_fail) return ODO_E_HAL;
    *cap = fake.cap[tacho];
    return ODO_OK;
}

odo_status_t odo_hal_can_receive(odo_hal_can_frame_t *frame)
{
    if (frame == NULL) return ODO_E_NULL;
    if (fake.rx_len == 0) return ODO_E_EMPTY;
    *frame = fake.rx[fake.rx_head];
    fake.rx_head = (fake.rx_head + 1) % FAKE_RX_MAX;
    fake.rx_len--;
    return ODO_OK;
}

odo_status_t odo_hal_can_transmit(const odo_hal_can_frame_t *frame)
{
    if (frame == NULL) return ODO_E_NULL;
    if (fake.tx_fail || (fake.tx_len >= FAKE_TX_MAX)) return ODO_E_TX;
    fake.tx[fake.tx_len++] = *frame;
    return ODO_OK;
}

odo_status_t odo_hal_params_read(odo_params_t *params)
{
    if (params == NULL) return ODO_E_NULL;
    *params = fake.params;
    return ODO_OK;
}
