/* Requirements: odosil-fw-runner (docs/interfaces.md, "Binaries", "Firmware parameter file"):
 * a hand-built event stream gives one report per tick and the report frames; --record copies
 * the input byte for byte; bad parameters exit 2 naming file, line and key; a stream that ends
 * inside a cycle or is damaged exits 1. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <cmocka.h>
#include <lcm/eventlog.h>
#include "odosil_lcm_header_t.h"
#include "odosil_lcm_tick_t.h"
#include "odosil_lcm_git_edges_t.h"
#include "odosil_lcm_can_frame_t.h"
#include "odosil_lcm_odo_report_t.h"

static const char *runner;
static char work[1024];

#define L_TRUE 0.0036128315516282622
#define V_MPS 10.0
#define CYCLES 200

static char *path(const char *name)
{
    static char buf[8][1200];
    static int i;
    i = (i + 1) % 8;
    snprintf(buf[i], sizeof(buf[i]), "%s/%s", work, name);
    return buf[i];
}

static void put(lcm_eventlog_t *log, int64_t *num, int64_t t_ns, const char *ch, const void *data, int len)
{
    lcm_eventlog_event_t ev;
    ev.eventnum = (*num)++;
    ev.timestamp = t_ns / 1000;
    ev.channellen = (int32_t)strlen(ch);
    ev.datalen = len;
    ev.channel = (char *)ch;
    ev.data = (void *)data;
    assert_int_equal(lcm_eventlog_write_event(log, &ev), 0);
}

/* Two tachometers at constant V_MPS towards A; edges at k*L/V (quadrature, A leading B). */
static void write_stream(const char *file, int cycles, int cut_inside_last_cycle)
{
    lcm_eventlog_t *log = lcm_eventlog_create(file, "w");
    int64_t num = 0;
    uint8_t buf[65536];
    int64_t k_edge[2] = {1, 1};
    assert_non_null(log);
    {
        odosil_lcm_header_t h = {0, (char *)"runner-test", 1, 10000000, (char *)"test_runner"};
        int len = odosil_lcm_header_t_encoded_size(&h);
        odosil_lcm_header_t_encode(buf, 0, len, &h);
        put(log, &num, 0, "ODOSIL_HEADER", buf, len);
    }
    for (int c = 1; c <= cycles; c++)
    {
        const int64_t t_end = (int64_t)c * 10000000;
        for (int j = 0; j < 2; j++)
        {
            int64_t tn[64];
            int8_t ed[64];
            int n = 0;
            for (;;)
            {
                const int64_t te = (int64_t)llround((double)k_edge[j] * L_TRUE / V_MPS * 1e9);
                if (te > t_end) break;
                /* edge k (1-based) leaves state k-1: A toggles from even states */
                const int ch = ((k_edge[j] - 1) & 1) ? 1 : 0;
                const int st = (int)(k_edge[j] & 3); /* state after: 1 (1,0) 2 (1,1) 3 (0,1) 0 (0,0) */
                const int level = (ch == 0) ? (st == 1 || st == 2) : (st == 2 || st == 3);
                tn[n] = te;
                ed[n] = (int8_t)(ch | (level << 1));
                n++;
                k_edge[j]++;
            }
            odosil_lcm_git_edges_t g = {t_end, (int8_t)j, n, tn, ed};
            int len = odosil_lcm_git_edges_t_encoded_size(&g);
            odosil_lcm_git_edges_t_encode(buf, 0, len, &g);
            put(log, &num, t_end, "ODOSIL_GIT", buf, len);
        }
        if (cut_inside_last_cycle && c == cycles) break;
        odosil_lcm_tick_t tk = {t_end, c};
        int len = odosil_lcm_tick_t_encoded_size(&tk);
        odosil_lcm_tick_t_encode(buf, 0, len, &tk);
        put(log, &num, t_end, "ODOSIL_TICK", buf, len);
    }
    lcm_eventlog_destroy(log);
}

static void write_text(const char *file, const char *text)
{
    FILE *f = fopen(file, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static const char *good_params =
    "# SIL parameters\ncycle_us=10000\ntacho_count=2\ntacho.0.wheel_diameter_m=0.92\n"
    "tacho.0.pulses_per_rev=200\ntacho.1.wheel_diameter_m=0.92\ntacho.1.pulses_per_rev=200\n"
    "wheel_diameter_tolerance=0.01\nimu.present=0\nport.timer_start_us=4294000000\n";

static int run_runner(const char *args, const char *err_file)
{
    char cmd[16384];
    const int n = snprintf(cmd, sizeof(cmd), "%s %s 2>%s", runner, args, err_file);
    assert_true((n > 0) && ((size_t)n < sizeof(cmd)));
    int rc = system(cmd);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

static char *slurp(const char *file, long *n)
{
    FILE *f = fopen(file, "rb");
    char *b;
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    *n = ftell(f);
    fseek(f, 0, SEEK_SET);
    b = calloc(1, (size_t)*n + 1);
    assert_int_equal(fread(b, 1, (size_t)*n, f), (size_t)*n);
    fclose(f);
    return b;
}

static void test_runner_reports_every_tick_with_distance_of_the_pulse_train(void **s)
{
    char args[4096];
    (void)s;
    write_text(path("p.txt"), good_params);
    write_stream(path("in.lcmlog"), CYCLES, 0);
    snprintf(args, sizeof(args), "--params %s --in %s --out %s --record %s", path("p.txt"), path("in.lcmlog"),
             path("out.lcmlog"), path("rec.lcmlog"));
    assert_int_equal(run_runner(args, path("err.txt")), 0);

    lcm_eventlog_t *log = lcm_eventlog_create(path("out.lcmlog"), "r");
    lcm_eventlog_event_t *ev;
    int reports = 0, frames = 0, ins_reports = 0;
    odosil_lcm_odo_report_t last;
    memset(&last, 0, sizeof(last));
    assert_non_null(log);
    while ((ev = lcm_eventlog_read_next_event(log)) != NULL)
    {
        if (strcmp(ev->channel, "ODOSIL_REPORT_SCMT") == 0)
        {
            odosil_lcm_odo_report_t r;
            assert_true(odosil_lcm_odo_report_t_decode(ev->data, 0, ev->datalen, &r) >= 0);
            reports++;
            assert_int_equal(r.cycle, reports);
            assert_string_equal(r.algorithm, "scmt");
            /* timer = (timer_start + t_ns/1000) mod 2^32: it wraps during this run */
            assert_int_equal(r.timestamp_us, (int64_t)((4294000000ULL + (uint64_t)r.t_ns / 1000ULL) & 0xFFFFFFFFULL));
            const double d_true = V_MPS * (double)r.t_ns * 1e-9;
            assert_true(r.d_min_m <= d_true && d_true <= r.d_max_m);
            if (reports == CYCLES) last = r;
            else odosil_lcm_odo_report_t_decode_cleanup(&r);
        }
        else if (strcmp(ev->channel, "ODOSIL_REPORT_INS_GIT") == 0)
        {
            odosil_lcm_odo_report_t r;
            assert_true(odosil_lcm_odo_report_t_decode(ev->data, 0, ev->datalen, &r) >= 0);
            ins_reports++;
            assert_int_equal(r.cycle, ins_reports);
            assert_string_equal(r.algorithm, "ins_git");
            const double d_true = V_MPS * (double)r.t_ns * 1e-9;
            assert_true(r.d_min_m <= d_true && d_true <= r.d_max_m);
            odosil_lcm_odo_report_t_decode_cleanup(&r);
        }
        else if (strcmp(ev->channel, "ODOSIL_CAN0_TX") == 0)
        {
            frames++;
        }
        lcm_eventlog_free_event(ev);
    }
    lcm_eventlog_destroy(log);
    assert_int_equal(reports, CYCLES);
    assert_int_equal(ins_reports, CYCLES);
    assert_int_equal(frames, 8 * CYCLES); /* REPORT_A/B/C and DIAG for each algorithm */
    assert_float_equal(last.d_est_m, V_MPS * 2.0, 0.01);
    assert_float_equal(last.v_est_mps, V_MPS, 0.01);
    assert_int_equal(last.direction, 1);
    odosil_lcm_odo_report_t_decode_cleanup(&last);

    long n1, n2;
    char *a = slurp(path("in.lcmlog"), &n1);
    char *b = slurp(path("rec.lcmlog"), &n2);
    assert_int_equal(n1, n2);
    assert_memory_equal(a, b, (size_t)n1);
    free(a);
    free(b);
}

static void expect_params_error(const char *text, const char *needle)
{
    char args[4096];
    long n;
    write_text(path("bad.txt"), text);
    write_stream(path("in2.lcmlog"), 2, 0);
    snprintf(args, sizeof(args), "--params %s --in %s --out %s", path("bad.txt"), path("in2.lcmlog"), path("o2.lcmlog"));
    assert_int_equal(run_runner(args, path("err2.txt")), 2);
    char *err = slurp(path("err2.txt"), &n);
    if (strstr(err, needle) == NULL) print_error("stderr '%s' lacks '%s'\n", err, needle);
    assert_non_null(strstr(err, needle));
    free(err);
}

static void test_runner_params_unknown_key_exits_2_naming_file_line_key(void **s)
{
    char needle[1200];
    (void)s;
    snprintf(needle, sizeof(needle), "%s:3: key 'tacho.2.pulses_per_rev'", path("bad.txt"));
    expect_params_error("cycle_us=10000\ntacho_count=2\ntacho.2.pulses_per_rev=200\n", needle);
}

static void test_runner_params_bad_value_exits_2(void **s)
{
    char needle[1200];
    (void)s;
    snprintf(needle, sizeof(needle), "%s:2: key 'wheel_diameter_tolerance'", path("bad.txt"));
    expect_params_error("cycle_us=10000\nwheel_diameter_tolerance=nan\n", needle);
    snprintf(needle, sizeof(needle), "%s:1: key 'cycle_us'", path("bad.txt"));
    expect_params_error("cycle_us=10ms\n", needle);
    /* the flank error is a fraction of the edge spacing: an edge at most half-way to its neighbour */
    snprintf(needle, sizeof(needle), "%s:2: key 'tacho.1.flank_error': bad value '0.6', expected a number in [0, 0.5]",
             path("bad.txt"));
    expect_params_error("cycle_us=10000\ntacho.1.flank_error=0.6\n", needle);
}

static void test_runner_params_missing_key_exits_2(void **s)
{
    char needle[1200];
    (void)s;
    snprintf(needle, sizeof(needle), "key 'imu.present': missing");
    expect_params_error("cycle_us=10000\ntacho_count=2\ntacho.0.wheel_diameter_m=0.92\n"
                        "tacho.0.pulses_per_rev=200\ntacho.1.wheel_diameter_m=0.92\ntacho.1.pulses_per_rev=200\n"
                        "wheel_diameter_tolerance=0.01\n", needle);
}

static void test_runner_stream_ending_inside_a_cycle_exits_1(void **s)
{
    char args[4096];
    (void)s;
    write_text(path("p.txt"), good_params);
    write_stream(path("cut.lcmlog"), 5, 1);
    snprintf(args, sizeof(args), "--params %s --in - --out %s < %s", path("p.txt"), path("o3.lcmlog"), path("cut.lcmlog"));
    assert_int_equal(run_runner(args, path("err3.txt")), 1);
}

static void test_runner_damaged_stream_exits_1_with_offset(void **s)
{
    char args[4096];
    long n;
    (void)s;
    write_text(path("p.txt"), good_params);
    write_stream(path("dmg.lcmlog"), 5, 0);
    {
        char *b = slurp(path("dmg.lcmlog"), &n);
        FILE *f = fopen(path("dmg.lcmlog"), "wb");
        fwrite(b, 1, (size_t)(n - 7), f); /* truncated inside the last event */
        fclose(f);
        free(b);
    }
    snprintf(args, sizeof(args), "--params %s --in %s --out %s", path("p.txt"), path("dmg.lcmlog"), path("o4.lcmlog"));
    assert_int_equal(run_runner(args, path("err4.txt")), 1);
    char *err = slurp(path("err4.txt"), &n);
    assert_non_null(strstr(err, "byte offset"));
    free(err);
}

static void test_runner_version_is_one_json_line(void **s)
{
    char cmd[2048];
    char line[1024] = {0};
    (void)s;
    snprintf(cmd, sizeof(cmd), "%s --version", runner);
    FILE *p = popen(cmd, "r");
    assert_non_null(fgets(line, sizeof(line), p));
    assert_int_equal(pclose(p), 0);
    assert_non_null(strstr(line, "{\"firmware\":\"odo 0.1.0\",\"compiler\":\"gcc "));
    assert_non_null(strstr(line, "-ffp-contract=off"));
}

int main(int argc, char **argv)
{
    if (argc < 3) return 2;
    runner = argv[1];
    snprintf(work, sizeof(work), "%s", argv[2]);
    mkdir(work, 0755);
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_runner_reports_every_tick_with_distance_of_the_pulse_train),
        cmocka_unit_test(test_runner_params_unknown_key_exits_2_naming_file_line_key),
        cmocka_unit_test(test_runner_params_bad_value_exits_2),
        cmocka_unit_test(test_runner_params_missing_key_exits_2),
        cmocka_unit_test(test_runner_stream_ending_inside_a_cycle_exits_1),
        cmocka_unit_test(test_runner_damaged_stream_exits_1_with_offset),
        cmocka_unit_test(test_runner_version_is_one_json_line),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
