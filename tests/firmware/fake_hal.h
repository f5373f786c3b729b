/* fake_hal.h - test HAL: fake capture registers, CAN queues, timer and parameter block,
 * plus a wheel model that turns a closed-form wheel motion into quadrature edges. */
#ifndef FAKE_HAL_H
#define FAKE_HAL_H

#include <stdint.h>
#include "odo/odo.h"
#include "odo/odo_hal.h"

#define FAKE_RX_MAX 256
#define FAKE_TX_MAX 256

typedef struct
{
    uint32_t timer_us;
    odo_hal_capture_t cap[ODO_TACHO_MAX];
    int capture_fail;
    int tx_fail;
    odo_hal_can_frame_t rx[FAKE_RX_MAX];
    int rx_head, rx_len;
    odo_hal_can_frame_t tx[FAKE_TX_MAX];
    int tx_len;
    odo_params_t params;
} fake_hal_t;

extern fake_hal_t fake;

void fake_reset(void);
void fake_rx_push(uint32_t id, const uint8_t data[8], uint32_t rx_us);

/* Quadrature edges of one wheel: position index k = floor(s / L_true). */
typedef struct
{
    double edge_len_m; /* true edge length */
    int64_t k;         /* current edge index */
} wheel_t;

/* Move wheel `w` of tachometer `tacho` to position s_m at time t_us (one call per us step). */
void fake_wheel_move(wheel_t *w, uint32_t tacho, double s_m, uint32_t t_us);

/* The same, with each edge j off its nominal place j * L_true by flank_m, alternately ahead
   (j odd) and behind (j even): successive edges are L_true + 2 flank_m and L_true - 2 flank_m
   apart, the worst a disc with edges within flank_m gives (tooth spacing, duty cycle,
   quadrature phase). flank_m < L_true / 2; the wheel starts at 0 with k = 0. */
void fake_wheel_move_flanked(wheel_t *w, uint32_t tacho, double s_m, uint32_t t_us, double flank_m);

/* A valid parameter block: 0.92 m, 200 pulses, tolerance 1 %, cycle 10 ms. */
void fake_default_params(odo_params_t *p, uint32_t imu_present);

/* IMU_ACCEL frame with E2E (x in m/s^2, z = +9.81). */
void fake_imu_accel(uint8_t counter, float ax, uint32_t rx_us);

/* Any frame with the DBC's E2E protection (counter in byte 1 low nibble, CRC in byte 0). */
void fake_push_e2e(uint32_t id, uint8_t counter, uint8_t d[8], uint32_t rx_us);
/* IMU_ACCEL with all three axes [m/s^2]; IMU_GYRO [rad/s]. */
void fake_imu_accel3(uint8_t counter, float ax, float ay, float az, uint32_t rx_us);
void fake_imu_gyro(uint8_t counter, float wx, float wy, float wz, uint32_t rx_us);
/* BTM_BALISE: group id, position [m] (0.01 m resolution), accuracy in units of 0.5 m. */
void fake_balise(uint8_t counter, uint16_t group_id, double position_m, uint8_t accuracy_halfm, uint32_t rx_us);

#endif
