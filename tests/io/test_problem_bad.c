/* The loader on bad input: every file of the catalogue tests/bad/expected.txt fails with TLDR_ERR_INPUT and its
 * exact message prefix ("FILE:LINE:COL: ...") and leaves the output struct untouched; I/O errors and files that
 * are not regular (a FIFO must not block, a device must not be read); string-input errors.
 * Usage: test_problem_bad TESTS_DIR */
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io/problem.h"
#include "tap.h"

/* One catalogue entry of tests/bad/expected.txt: every bad/ file must fail to load with TLDR_ERR_INPUT and a
 * message that starts with the expected text (its path prefixed with the tests directory), and leave the output
 * struct untouched. The gen/ entries (fifo, devices, ...) are made at test time by tests/bad/test_catalogue.sh;
 * check_io_errors covers their kinds here. */
static void check_bad_file(const char *dir, const char *rel, const char *want_rel)
{
    char path[2200], want[2200];
    snprintf(path, sizeof path, "%s/%s", dir, rel);
    snprintf(want, sizeof want, "%s/%s", dir, want_rel);

    tldr_problem p, before;
    memset(&p, 0x5A, sizeof p); /* a sentinel pattern: a failed load must not touch the output */
    before = p;
    tldr_error err = {0};
    tldr_status st = tldr_problem_load(path, &p, &err);
    if (!tap_ok(st == TLDR_ERR_INPUT && err.code == TLDR_ERR_INPUT && strncmp(err.msg, want, strlen(want)) == 0,
                "%s: TLDR_ERR_INPUT, %s", rel, want_rel))
        tap_diag("status %d, message: %s", (int)st, err.msg);
    tap_ok(memcmp(&p, &before, sizeof p) == 0, "%s: output struct untouched on failure", rel);
}

static void check_catalogue(const char *dir)
{
    char index[1024];
    snprintf(index, sizeof index, "%s/bad/expected.txt", dir);
    FILE *f = fopen(index, "r");
    if (!tap_ok(f != NULL, "open %s", index)) return;
    char line[2048];
    int files = 0;
    while (fgets(line, sizeof line, f)) {
        line[strcspn(line, "\n")] = '\0';
        if (line[0] == '#' || line[0] == '\0' || strncmp(line, "bad/", 4) != 0) continue;
        char *code = strchr(line, ' ');
        char *msg = code ? strchr(code + 1, ' ') : NULL;
        if (!tap_ok(msg != NULL && strncmp(code + 1, "2 ", 2) == 0, "catalogue line \"%.60s\" is PATH 2 MESSAGE", line))
            continue;
        *code = '\0';
        check_bad_file(dir, line, msg + 1);
        files++;
    }
    fclose(f);
    tap_ok(files >= 60, "the catalogue lists %d files in bad/", files);
}

static void check_exact_messages(const char *dir)
{
    /* The issue's own example, byte for byte (modulo the directory). */
    char path[1024], want[1200];
    snprintf(path, sizeof path, "%s/bad/mass_negative.yaml", dir);
    snprintf(want, sizeof want, "%s:4:9: robot.mass must be > 0 kg (got -3)", path);
    tldr_problem p;
    tldr_error err = {0};
    tldr_problem_load(path, &p, &err);
    if (!tap_ok(strcmp(err.msg, want) == 0, "whole message for a negative mass")) tap_diag("got: %s", err.msg);
}

static void check_io_errors(const char *dir)
{
    char path[1024];
    tldr_problem p;
    tldr_error err = {0};
    snprintf(path, sizeof path, "%s/bad/no-such-file.yaml", dir);
    tldr_status st = tldr_problem_load(path, &p, &err);
    char want[1200];
    snprintf(want, sizeof want, "%s: cannot open problem file: No such file or directory", path);
    if (!tap_ok(st == TLDR_ERR_IO && strcmp(err.msg, want) == 0, "nonexistent file: TLDR_ERR_IO with strerror"))
        tap_diag("status %d, message: %s", (int)st, err.msg);

    st = tldr_problem_load(dir, &p, &err);
    if (!tap_ok(st == TLDR_ERR_IO && strstr(err.msg, "Is a directory") != NULL, "a directory: TLDR_ERR_IO"))
        tap_diag("status %d, message: %s", (int)st, err.msg);

    /* a FIFO with no writer: a blocking open would hang here forever; alarm() turns that into a failure */
    const char *tmp = getenv("TMPDIR");
    char fifo_dir[512], fifo[600];
    snprintf(fifo_dir, sizeof fifo_dir, "%s/tldr-fifo-XXXXXX", tmp && tmp[0] ? tmp : "/tmp");
    if (mkdtemp(fifo_dir)) {
        snprintf(fifo, sizeof fifo, "%s/problem.yaml", fifo_dir);
        mkfifo(fifo, 0600);
        alarm(10);
        st = tldr_problem_load(fifo, &p, &err);
        alarm(0);
        snprintf(want, sizeof want, "%s: not a regular file (fifo)", fifo);
        if (!tap_ok(st == TLDR_ERR_INPUT && strcmp(err.msg, want) == 0, "a FIFO: TLDR_ERR_INPUT at once, no block"))
            tap_diag("status %d, message: %s", (int)st, err.msg);
        unlink(fifo);
        rmdir(fifo_dir);
    }
    st = tldr_problem_load("/dev/zero", &p, &err);
    if (!tap_ok(st == TLDR_ERR_INPUT && strcmp(err.msg, "/dev/zero: not a regular file (character device)") == 0,
                "/dev/zero: TLDR_ERR_INPUT, not read"))
        tap_diag("status %d, message: %s", (int)st, err.msg);
}

/* String input: FILE is the display name; errors deep in flow style still get exact positions. */
static void check_string_errors(void)
{
    static const struct {
        const char *text, *want;
    } s[] = {
        {"robot: {radius: 0.4, mass: 1e999}\n", "mem:1:28: robot.mass is too large for a double (got 1e999)"},
        {"robot: {radius: 0.4, mass: 2}\ntask: {type: roll, distance: -.INF}\n",
         "mem:2:30: task.distance must be a finite number (got -.INF)"},
        {"robot: {radius: 0.4, mass: 2}\ntask: {type: roll, distance: 1}\nlimits: {max_force: nan}\n",
         "mem:3:21: limits.max_force must be a finite number (got nan)"},
        {"robot: {radius: 0x10, mass: 2}\n", "mem:1:17: robot.radius must be a number in m (got 0x10)"},
        {"robot: {radius: 1_000, mass: 2}\n", "mem:1:17: robot.radius must be a number in m (got 1_000)"},
        {"solver: {max_iter: 99999999999999999999}\n",
         "mem:1:20: solver.max_iter must be an integer >= 0 (got 99999999999999999999)"},
        {"solver: {max_iter: 1e3}\n",
         "mem:1:20: solver.max_iter must be an integer, not a fraction or exponent (got 1e3)"},
        {"robot:\n  radius: 0.4\n  mass: 25 kg\n",
         "mem:3:9: robot.mass must be a number in kg (got 25 kg; write the number only, in kg)"},
        {"robot: {radius: 0.4, mass: 25, Mass: 3}\n",
         "mem:1:32: unknown key robot.Mass (did you mean \"mass\"?); accepted keys in robot: radius, mass, inertia, rods"},
        {"model: |\n  ideal-push\n", "mem:1:8: unknown model \"ideal-push\\x0A\" (did you mean \"ideal-push\"?); "
                                  "accepted: ideal-push, consistent, paper, paper-corrected"},
        {"solver: {derivative_test: 1}\n", "mem:1:27: solver.derivative_test must be true or false (got 1)"},
        {"{robot: 1}: 2\n", "mem:1:1: keys in the top level must be plain words (got a mapping as a key)"},
        {"name: \"a\\0b\"\n", "mem:1:7: name \"a\\x00b\" contains a NUL character"},
        {"robot:\n  radius: 0.4\n  mass: 25\ntask:\n  type: roll\n  distance: 1\nlimits:\n  max_force: 10\n"
         "objective: min_effort\nhorizon:\n",
         "mem:10:1: horizon has no value; expected a number in s"},
    };
    for (size_t i = 0; i < sizeof s / sizeof s[0]; i++) {
        tldr_problem p;
        tldr_error err = {0};
        tldr_status st = tldr_problem_parse_string(s[i].text, "mem", &p, &err);
        if (!tap_ok(st == TLDR_ERR_INPUT && strcmp(err.msg, s[i].want) == 0, "string case %zu: %s", i, s[i].want))
            tap_diag("status %d, message: %s", (int)st, err.msg);
    }
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        tap_ok(0, "usage: test_problem_bad TESTS_DIR");
        return tap_done();
    }
    check_catalogue(argv[1]);
    check_exact_messages(argv[1]);
    check_io_errors(argv[1]);
    check_string_errors();
    return tap_done();
}
