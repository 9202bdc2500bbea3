/* Robustness: every prefix of problems/roll-ideal.yaml, and the file with each byte replaced by characters that matter
 * to YAML, must either load or fail with TLDR_ERR_INPUT and a well-formed "FILE:LINE:COL: " message whose
 * position lies inside the text. Under ASan this also checks that no error path leaks or reads out of bounds.
 * Usage: test_problem_robust PROBLEMS_DIR */
#include <stdlib.h>
#include <string.h>

#include "io/problem.h"
#include "tap.h"

typedef struct tally {
    int runs, ok, input_errors, bad;
    char first_bad[1200];
} tally;

/* Parses text and checks the outcome; counts instead of emitting one TAP line per case. */
static void run(const char *text, int text_lines, tally *t)
{
    tldr_problem p;
    tldr_error err = {0};
    tldr_status st = tldr_problem_parse_string(text, "fuzz", &p, &err);
    t->runs++;
    int line = 0, col = 0, used = 0;
    int well_formed = sscanf(err.msg, "fuzz:%d:%d: %n", &line, &col, &used) == 2 && used > 0 && err.msg[used] &&
                      line >= 1 && line <= text_lines + 1 && col >= 1;
    if (st == TLDR_OK) {
        t->ok++;
    } else if (st == TLDR_ERR_INPUT && well_formed) {
        t->input_errors++;
    } else {
        if (!t->bad) snprintf(t->first_bad, sizeof t->first_bad, "status %d: %s", (int)st, err.msg);
        t->bad++;
    }
}

static int count_lines(const char *s)
{
    int n = 1;
    for (; *s; s++) n += *s == '\n';
    return n;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        tap_ok(0, "usage: test_problem_robust PROBLEMS_DIR");
        return tap_done();
    }
    char path[1024];
    snprintf(path, sizeof path, "%s/roll-ideal.yaml", argv[1]);
    FILE *f = fopen(path, "rb");
    if (!tap_ok(f != NULL, "open %s", path)) return tap_done();
    char text[8192];
    size_t len = fread(text, 1, sizeof text - 1, f);
    fclose(f);
    text[len] = '\0';
    int lines = count_lines(text);

    tally prefixes = {0};
    char *buf = malloc(len + 1);
    for (size_t n = 0; n <= len; n++) {
        memcpy(buf, text, n);
        buf[n] = '\0';
        run(buf, lines, &prefixes);
    }
    tap_ok(prefixes.bad == 0, "%d prefixes: %d load, %d well-formed input errors, %d bad", prefixes.runs,
           prefixes.ok, prefixes.input_errors, prefixes.bad);
    if (prefixes.bad) tap_diag("first bad: %s", prefixes.first_bad);
    /* The full text loads, the empty prefix does not; most prefixes cut a required section off. */
    tap_ok(prefixes.ok >= 1 && prefixes.input_errors >= 1, "both outcomes occur among prefixes");

    static const char subst[] = {':', '-', '{', '[', '"', '\'', '\t', 'x', '0', '#', ' ', '\n', '&', '*', '!', '\x01'};
    tally mutants = {0};
    for (size_t i = 0; i < len; i++) {
        for (size_t k = 0; k < sizeof subst; k++) {
            memcpy(buf, text, len + 1);
            buf[i] = subst[k];
            run(buf, lines + 1, &mutants);
        }
    }
    tap_ok(mutants.bad == 0, "%d one-byte mutants: %d load, %d well-formed input errors, %d bad", mutants.runs,
           mutants.ok, mutants.input_errors, mutants.bad);
    if (mutants.bad) tap_diag("first bad: %s", mutants.first_bad);
    free(buf);
    return tap_done();
}
