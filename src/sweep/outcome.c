/* A point's folder: result set, outcome.json, summary.json; see point_state.h. */
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/json.h"
#include "core/result_set.h"
#include "sweep/json_read.h"
#include "sweep/point_state.h"
#include "sweep/sweep_internal.h"

static const char *const status_names[] = {"pending", "solved", "not_converged", "refused", "error"};

const char *pt_status_name(pt_status s) { return (unsigned)s < 5 ? status_names[s] : "error"; }

pt_status pt_status_from_name(const char *name)
{
    for (int i = 0; i < 5; i++)
        if (name && strcmp(name, status_names[i]) == 0) return (pt_status)i;
    return PT_ERROR;
}

int pt_has_result(const char *point_dir)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/result/%s", point_dir, TLDR_RESULT_SET_MARKER);
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

tldr_status pt_read_outcome(const char *point_dir, pt_outcome *o, int *present, tldr_error *err)
{
    memset(o, 0, sizeof *o);
    *present = 0;
    char path[4200];
    tldr_status st = sweep_path(path, sizeof path, err, "%s/outcome.json", point_dir);
    char *text = NULL;
    int missing = 0;
    if (st == TLDR_OK) st = sweep_read_small(path, &text, &missing, err);
    if (st != TLDR_OK || missing) return st;
    sj_value *v = NULL;
    st = sj_parse(text, path, &v, err);
    free(text);
    if (st != TLDR_OK) return st;
    const char *status = sj_get_string(v, "status"), *msg = sj_get_string(v, "message");
    if (!status) st = tldr_error_set(err, TLDR_ERR_INPUT, "%s: no \"status\"", path);
    o->status = pt_status_from_name(status);
    const double ex = sj_get_number(v, "exit_status"), sig = sj_get_number(v, "signal");
    o->exit_status = isfinite(ex) ? (int)ex : -1;
    o->signal = isfinite(sig) ? (int)sig : 0;
    snprintf(o->message, sizeof o->message, "%s", msg ? msg : "");
    o->cpu_s = sj_get_number(v, "cpu_s");
    o->wall_s = sj_get_number(v, "wall_s");
    sj_free(v);
    if (st == TLDR_OK) *present = 1;
    return st;
}

tldr_status pt_write_outcome(const char *point_dir, const char *id, const pt_outcome *o, tldr_error *err)
{
    char path[4200];
    tldr_status st = sweep_path(path, sizeof path, err, "%s/outcome.json", point_dir);
    if (st != TLDR_OK) return st;
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    if (!f) return tldr_error_set(err, TLDR_ERR_NOMEM, "%s: out of memory", path);
    fputs("{\n  \"point\": ", f);
    tldr_json_string(f, id);
    fputs(",\n  \"status\": ", f);
    tldr_json_string(f, pt_status_name(o->status));
    if (o->exit_status >= 0) fprintf(f, ",\n  \"exit_status\": %d", o->exit_status);
    else fputs(",\n  \"exit_status\": null", f);
    if (o->signal) fprintf(f, ",\n  \"signal\": %d", o->signal);
    else fputs(",\n  \"signal\": null", f);
    fputs(",\n  \"message\": ", f);
    tldr_json_string(f, o->message);
    fputs(",\n  \"cpu_s\": ", f);
    tldr_json_number(f, o->cpu_s);
    fputs(",\n  \"wall_s\": ", f);
    tldr_json_number(f, o->wall_s);
    fputs("\n}\n", f);
    if (fclose(f) != 0 || !buf) {
        free(buf);
        return tldr_error_set(err, TLDR_ERR_NOMEM, "%s: out of memory", path);
    }
    st = sweep_write_atomic(path, buf, len, err);
    free(buf);
    return st;
}

int pt_done(const char *point_dir, int retry_failed)
{
    if (pt_has_result(point_dir)) return 1;
    pt_outcome o;
    int present = 0;
    if (pt_read_outcome(point_dir, &o, &present, NULL) != TLDR_OK || !present) return 0;
    return o.status != PT_SOLVED && o.status != PT_PENDING && !retry_failed;
}

/* The last "tldropt: " line of the solve's stderr: its error message. */
static void last_message(const char *point_dir, char *out, size_t n)
{
    out[0] = '\0';
    char path[4200];
    snprintf(path, sizeof path, "%s/stderr.txt", point_dir);
    char *text = NULL;
    int missing = 0;
    if (sweep_read_small(path, &text, &missing, NULL) != TLDR_OK || !text) return;
    for (char *line = strtok(text, "\n"); line; line = strtok(NULL, "\n"))
        if (strncmp(line, "tldropt: ", 9) == 0 && strncmp(line, "tldropt: warning: ", 18) != 0)
            snprintf(out, n, "%s", line + 9);
    free(text);
}

static int ends_with(const char *s, const char *tail)
{
    const size_t n = strlen(s), m = strlen(tail);
    return n >= m && strcmp(s + n - m, tail) == 0;
}

void pt_classify(const char *point_dir, int wait_status, pt_outcome *o)
{
    o->signal = 0;
    o->exit_status = -1;
    last_message(point_dir, o->message, sizeof o->message);
    if (WIFSIGNALED(wait_status)) {
        o->signal = WTERMSIG(wait_status);
        o->status = PT_ERROR;
        if (!o->message[0]) snprintf(o->message, sizeof o->message, "killed by signal %d (%s)", o->signal,
                                     strsignal(o->signal));
        return;
    }
    o->exit_status = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1;
    switch (o->exit_status) {
    case 0:
        o->status = pt_has_result(point_dir) ? PT_SOLVED : PT_ERROR;
        if (o->status == PT_ERROR) snprintf(o->message, sizeof o->message, "the solve exited 0 but left no result set");
        break;
    case 1:
        /* tldropt solve adds "(NAME: nothing written)" to its message once the solver has run; a check that refuses
         * the task before solving (TLDR_ERR_INFEASIBLE) has no such tail */
        o->status = ends_with(o->message, ": nothing written)") ? PT_NOT_CONVERGED : PT_REFUSED;
        break;
    default: o->status = PT_ERROR; break;
    }
}

tldr_status pt_read_summary(const char *point_dir, pt_summary *s, tldr_error *err)
{
    memset(s, 0, sizeof *s);
    s->objective = s->final_time_s = s->peak_force_N = NAN;
    char path[4200];
    tldr_status st = sweep_path(path, sizeof path, err, "%s/result/summary.json", point_dir);
    char *text = NULL;
    if (st == TLDR_OK) st = sweep_read_small(path, &text, NULL, err);
    if (st != TLDR_OK) return st;
    sj_value *v = NULL;
    st = sj_parse(text, path, &v, err);
    free(text);
    if (st != TLDR_OK) return st;
    const char *status = sj_get_string(v, "status"), *unit = sj_get_string(v, "objective_unit");
    snprintf(s->status, sizeof s->status, "%s", status ? status : "solved");
    snprintf(s->objective_unit, sizeof s->objective_unit, "%s", unit ? unit : "");
    s->objective = sj_get_number(v, "objective");
    s->final_time_s = sj_get_number(v, "final_time");
    const sj_value *rods = sj_get(v, "rods");
    for (size_t i = 0; rods && rods->kind == SJ_ARRAY && i < rods->n; i++) {
        const double f = sj_get_number(&rods->items[i], "peak_force_N");
        if (isfinite(f) && !(f <= s->peak_force_N)) s->peak_force_N = f;
    }
    const char *verdict = sj_get_string(sj_get(v, "verification"), "verdict");
    snprintf(s->verdict, sizeof s->verdict, "%s", verdict ? verdict : "");
    sj_free(v);
    return TLDR_OK;
}
