/* odo_frames.h - the CAN frames the core transmits: one report of one algorithm as
 * ODO_REPORT_A/B/C and ODO_DIAG (layout and scales: the DBC), each E2E-protected with its
 * own alive counter. Internal to the core. */
#ifndef ODO_FRAMES_H
#define ODO_FRAMES_H

#include <stdint.h>
#include "odo/odo.h"

#define ODO_ID_REPORT_A 0x200U
#define ODO_ID_REPORT_B 0x201U
#define ODO_ID_REPORT_C 0x202U
#define ODO_ID_DIAG     0x210U
#define ODO_TX_FRAMES   4U /**< frames per report, each with its alive counter */

/** Alive counters of the four frames to 0. Cannot fail. */
void odo_frames_init(uint8_t counter[ODO_TX_FRAMES]);

/** Encodes report `r` of algorithm `algo` (odo_algo_t) into the four frames, protects each
    with its counter (then advanced) and hands them to odo_hal_can_transmit(). All four are
    offered whatever happens to one; ODO_OK, or ODO_E_TX when the transmitter refused one. */
odo_status_t odo_frames_transmit(uint8_t counter[ODO_TX_FRAMES], const odo_report_t *r, uint32_t algo);

#endif
