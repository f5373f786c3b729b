/* odo_sil_params.c - the SIL parameter file (docs/interfaces.md, "Firmware parameter file"). */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "odo_sil_port.h"

/* the keys before K_TSTART are required; port.timer_start_us and the flank errors (0: an ideal
   disc) may be left out */
enum { K_CYCLE, K_COUNT, K_D0, K_N0, K_D1, K_N1, K_TOL, K_IMU, K_TSTART, K_F0, K_F1, K_NKEYS };
static const char *const key_names[K_NKEYS] = {
    "cycle_us", "tacho_count", "tacho.0.wheel_diameter_m", "tacho.0.pulses_per_rev",
    "tacho.1.wheel_diameter_m", "tacho.1.pulses_per_rev", "wheel_diameter_tolerance",
    "imu.present", "port.timer_start_us", "tacho.0.flank_error", "tacho.1.flank_error"};

static char *trim(char *s)
{
    char *e;
    while (isspace((unsigned char)*s)) s++;
    e = s + strlen(s);
    while ((e > s) && isspace((unsigned char)e[-1])) *--e = '\0';
    return s;
}

static int parse_u32(const char *v, uint32_t lo, uint32_t hi, uint32_t *out)
{
    char *end;
    unsigned long long x;
    if ((*v == '\0') || (*v == '-') || (*v == '+')) return -1;
    errno = 0;
    x = strtoull(v, &end, 10);
    if ((errno != 0) || (*end != '\0') || (x < lo) || (x > hi)) return -1;
    *out = (uint32_t)x;
    return 0;
}

static int parse_f(const char *v, double lo, double hi, float *out)
{
    char *end;
    double x;
    if (*v == '\0') return -1;
    errno = 0;
    x = strtod(v, &end);
    if ((errno != 0) || (*end != '\0') || !isfinite(x) || (x < lo) || (x > hi)) return -1;
    *out = (float)x;
    return 0;
}

int odo_sil_params_load(const char *path, odo_params_t *p, uint32_t *timer_start_us, char *err, size_t errlen)
{
    FILE *f = fopen(path, "r");
    char line[512];
    int seen[K_NKEYS] = {0};
    int lineno = 0;
    int k;
    if (f == NULL)
    {
        snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    memset(p, 0, sizeof(*p));
    *timer_start_us = 0U;
    while (fgets(line, sizeof(line), f) != NULL)
    {
        char *hash;
        char *eq;
        char *key;
        char *val;
        int bad;
        lineno++;
        hash = strchr(line, '#');
        if (hash != NULL) *hash = '\0';
        key = trim(line);
        if (*key == '\0') continue;
        eq = strchr(key, '=');
        if (eq == NULL)
        {
            snprintf(err, errlen, "%s:%d: key '%s': expected key=value", path, lineno, key);
            fclose(f);
            return -1;
        }
        *eq = '\0';
        val = trim(eq + 1);
        key = trim(key);
        for (k = 0; k < K_NKEYS; k++)
        {
            if (strcmp(key, key_names[k]) == 0) break;
        }
        if (k == K_NKEYS)
        {
            snprintf(err, errlen, "%s:%d: key '%s': unknown key", path, lineno, key);
            fclose(f);
            return -1;
        }
        if (seen[k])
        {
            snprintf(err, errlen, "%s:%d: key '%s': given twice", path, lineno, key);
            fclose(f);
            return -1;
        }
        seen[k] = lineno;
        switch (k)
        {
        case K_CYCLE: bad = parse_u32(val, 1000U, 100000U, &p->cycle_us); break;
        case K_COUNT: bad = parse_u32(val, 2U, 2U, &p->tacho_count); break;
        case K_D0: bad = parse_f(val, 0.3, 1.5, &p->tacho[0].wheel_diameter_m); break;
        case K_N0: bad = parse_u32(val, 1U, 1024U, &p->tacho[0].pulses_per_rev); break;
        case K_D1: bad = parse_f(val, 0.3, 1.5, &p->tacho[1].wheel_diameter_m); break;
        case K_N1: bad = parse_u32(val, 1U, 1024U, &p->tacho[1].pulses_per_rev); break;
        case K_TOL: bad = parse_f(val, 0.0, 0.2, &p->wheel_diameter_tolerance); break;
        case K_IMU: bad = parse_u32(val, 0U, 1U, &p->imu.present); break;
        case K_F0: bad = parse_f(val, 0.0, 0.5, &p->tacho[0].flank_error); break;
        case K_F1: bad = parse_f(val, 0.0, 0.5, &p->tacho[1].flank_error); break;
        default: bad = parse_u32(val, 0U, 0xFFFFFFFFU, timer_start_us); break;
        }
        if (bad)
        {
            static const char *const expect[K_NKEYS] = {
                "an integer in [1000, 100000]", "2 (SCMT needs two tachometers)",
                "a number in [0.3, 1.5]", "an integer in [1, 1024]", "a number in [0.3, 1.5]",
                "an integer in [1, 1024]", "a number in [0, 0.2]", "0 or 1", "an integer in [0, 4294967295]",
                "a number in [0, 0.5]", "a number in [0, 0.5]"};
            snprintf(err, errlen, "%s:%d: key '%s': bad value '%s', expected %s", path, lineno, key, val, expect[k]);
            fclose(f);
            return -1;
        }
    }
    fclose(f);
    for (k = 0; k < K_TSTART; k++)
    {
        if (!seen[k])
        {
            snprintf(err, errlen, "%s:%d: key '%s': missing", path, lineno, key_names[k]);
            return -1;
        }
    }
    p->crc32 = odo_params_crc32(p);
    return 0;
}
