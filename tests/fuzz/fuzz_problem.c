/* libFuzzer target for the problem loader (tests/fuzz/run builds and runs it; docs in that script).
 *
 * Each input is parsed with tldr_problem_parse_string. Besides the sanitizers' checks (memory errors, leaks,
 * undefined behaviour), two properties abort on violation, so that libFuzzer saves the input:
 *  - a refused input gives TLDR_ERR_INPUT and a message "fuzz:LINE:COL: text" with LINE and COL >= 1 and LINE
 *    within the input (a NUL byte ends the text, as for any C string);
 *  - an accepted input prints (tldr_problem_print) to text that loads again and prints to the same text. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/problem.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static char *print_problem(const tldr_problem *p)
{
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    if (!f) abort();
    tldr_problem_print(f, p);
    fclose(f);
    return text;
}

static void check_message(const char *text, const tldr_error *err, tldr_status st)
{
    int line = 0, col = 0, used = 0, lines = 1;
    for (const char *c = text; *c; c++) lines += *c == '\n' || (*c == '\r' && c[1] != '\n');
    if (st != TLDR_ERR_INPUT || sscanf(err->msg, "fuzz:%d:%d: %n", &line, &col, &used) != 2 || used == 0 ||
        !err->msg[used] || line < 1 || line > lines + 1 || col < 1) {
        fprintf(stderr, "bad refusal: status %d, %d lines, message: %s\n", (int)st, lines, err->msg);
        abort();
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = malloc(size + 1);
    if (!text) return 0;
    memcpy(text, data, size);
    text[size] = '\0';
    tldr_problem p;
    tldr_error err = {0};
    tldr_status st = tldr_problem_parse_string(text, "fuzz", &p, &err);
    if (st != TLDR_OK) {
        check_message(text, &err, st);
        free(text);
        return 0;
    }
    char *printed = print_problem(&p);
    tldr_problem q;
    tldr_error err2 = {0};
    if (tldr_problem_parse_string(printed, "printed", &q, &err2) != TLDR_OK) {
        fprintf(stderr, "the printed problem does not load: %s\n--- printed:\n%s", err2.msg, printed);
        abort();
    }
    char *again = print_problem(&q);
    if (strcmp(printed, again) != 0) {
        fprintf(stderr, "print -> load -> print changed the text\n--- first:\n%s--- second:\n%s", printed, again);
        abort();
    }
    free(again);
    free(printed);
    free(text);
    return 0;
}
