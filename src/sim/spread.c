/* spread.c — robustness sampling over perturbed robots, optionally in worker processes (see spread.h). */
#include "sim/spread.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/json.h"

tldr_status tldr_sim_spread_settings_set(tldr_sim_spread_settings *s, const char *key, const char *value,
                                         tldr_error *err)
{
    static const char *const fractions[] = {"friction", "mass", "force", "stiffness"};
    double *fields[] = {&s->friction, &s->mass, &s->force, &s->stiffness};
    char *end = NULL;
    errno = 0;
    const double v = strtod(value, &end);
    const int number = end != value && !*end && !errno && isfinite(v);
    for (int k = 0; k < 4; k++)
        if (strcmp(key, fractions[k]) == 0) {
            if (!number || v < 0 || v >= 1)
                return tldr_error_set(err, TLDR_ERR_INPUT, "spread %s must be a fraction in [0, 1) (got %s)", key, value);
            *fields[k] = v;
            return TLDR_OK;
        }
    const int integer = number && v == floor(v);
    if (strcmp(key, "samples") == 0 || strcmp(key, "jobs") == 0) {
        const double hi = key[0] == 's' ? 1e7 : 64;
        if (!integer || v < 1 || v > hi)
            return tldr_error_set(err, TLDR_ERR_INPUT, "spread %s must be an integer in 1 .. %.0f (got %s)", key, hi, value);
        if (key[0] == 's') s->samples = (int)v;
        else s->jobs = (int)v;
        return TLDR_OK;
    }
    if (strcmp(key, "seed") == 0) {
        if (!integer || v < 0 || v > 9007199254740992.0)
            return tldr_error_set(err, TLDR_ERR_INPUT, "spread seed must be an integer >= 0 (got %s)", value);
        s->seed = (uint64_t)v;
        return TLDR_OK;
    }
    return tldr_error_set(err, TLDR_ERR_INPUT, "unknown spread key %s; accepted: friction, mass, force, stiffness, "
                          "samples, seed, jobs", key);
}

void tldr_sim_spread_settings_default(tldr_sim_spread_settings *s)
{
    memset(s, 0, sizeof *s);
    s->friction = 0.2;
    s->mass = 0.05;
    s->samples = 100;
    s->seed = 1;
    s->jobs = 1;
}

/* splitmix64 (Steele, Lea, Flood 2014): a tiny, well-mixed generator; each sample gets its own stream. */
static uint64_t splitmix64(uint64_t *s)
{
    uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

/* Uniform in [-1, 1) from the top 53 bits. */
static double uniform_pm1(uint64_t *s) { return (double)(splitmix64(s) >> 11) * 0x1.0p-52 - 1.0; }

static tldr_status check_spread(const tldr_sim_spread_settings *sp, tldr_error *err)
{
    const double a[4] = {sp->friction, sp->mass, sp->force, sp->stiffness};
    const char *names[4] = {"friction", "mass", "force", "stiffness"};
    for (int k = 0; k < 4; k++)
        if (!(a[k] >= 0.0 && a[k] < 1.0))
            return tldr_error_set(err, TLDR_ERR_INPUT, "spread %s = %g: must be in [0, 1)", names[k], a[k]);
    if (sp->samples < 1) return tldr_error_set(err, TLDR_ERR_INPUT, "spread samples = %d: must be >= 1", sp->samples);
    if (sp->jobs < 1) return tldr_error_set(err, TLDR_ERR_INPUT, "spread jobs = %d: must be >= 1", sp->jobs);
    return TLDR_OK;
}

tldr_status tldr_sim_spread_perturb(const tldr_consistent_params *robot, const tldr_sim_settings *settings,
                                    const tldr_sim_spread_settings *spread, int k, tldr_consistent_params *robot_k,
                                    tldr_sim_settings *settings_k, tldr_sim_spread_sample *f, tldr_error *err)
{
    tldr_status st = check_spread(spread, err);
    if (st != TLDR_OK) return st;
    /* contact stiffness is a property of the surfaces: resolve it for the nominal robot, then scale it */
    if ((st = tldr_sim_settings_resolve(settings, robot, settings_k, err)) != TLDR_OK) return st;
    uint64_t s = spread->seed;
    s = splitmix64(&s) ^ (0xD1B54A32D192ED03ull * (uint64_t)(k + 1));
    memset(f, 0, sizeof *f);
    f->index = k;
    f->f_mu_s = 1.0 + spread->friction * uniform_pm1(&s);
    f->f_mu_t = 1.0 + spread->friction * uniform_pm1(&s);
    f->f_mu_E = 1.0 + spread->friction * uniform_pm1(&s);
    f->f_mass = 1.0 + spread->mass * uniform_pm1(&s);
    f->f_force = 1.0 + spread->force * uniform_pm1(&s);
    f->f_stiffness = 1.0 + spread->stiffness * uniform_pm1(&s);
    *robot_k = *robot;
    robot_k->mu_s *= f->f_mu_s;
    robot_k->mu_t *= f->f_mu_t;
    robot_k->mu_E *= f->f_mu_E;
    robot_k->M *= f->f_mass;
    robot_k->I0 *= f->f_mass;
    robot_k->F_max *= f->f_force;
    settings_k->contact.stiffness *= f->f_stiffness;
    return TLDR_OK;
}

/* One sample's replay. rec->completed = -1 marks an error (message in rec->verdict). */
static void run_sample(const tldr_consistent_params *robot, const tldr_sim_settings *settings,
                       const tldr_sim_task *task, const tldr_sim_spread_settings *spread, int k,
                       tldr_sim_setpoint_fn sp, void *sp_ctx, tldr_sim_plan_fn plan, void *plan_ctx,
                       tldr_sim_spread_sample *rec, double *cpu_s)
{
    tldr_consistent_params rk;
    tldr_sim_settings sk;
    tldr_error e = {TLDR_OK, ""};
    tldr_sim *sim = NULL;
    tldr_status st = tldr_sim_spread_perturb(robot, settings, spread, k, &rk, &sk, rec, &e);
    rec->edge_late_s = NAN;
    if (st == TLDR_OK) st = tldr_sim_create(&sim, &rk, &sk, task, &e);
    if (st == TLDR_OK) st = tldr_sim_run(sim, sp, sp_ctx, plan, plan_ctx, &e);
    if (st != TLDR_OK) {
        rec->completed = -1;
        rec->verified = (int)st; /* the status travels in this field on error */
        snprintf(rec->verdict, sizeof rec->verdict, "sample %d: %.280s", k, e.msg);
        tldr_sim_free(sim);
        return;
    }
    const tldr_sim_verification *v = tldr_sim_get_verification(sim);
    rec->verified = v->verified;
    rec->completed = v->completed;
    rec->worst_ratio = v->worst_ratio;
    rec->theta_end_rad = v->theta_end_rad;
    rec->theta_dot_end_radps = v->theta_dot_end_radps;
    rec->x_cm_end_m = v->x_cm_end_m;
    for (int i = 0; i < v->K; i++) rec->tracking_max_m = fmax(rec->tracking_max_m, v->tracking_max_m[i]);
    rec->contact_max_N = v->contact_max_N;
    rec->touchdown_max_mps = v->touchdown_max_mps;
    rec->liftoff_longest_s = v->liftoff_longest_s;
    rec->edge_late_s = v->edge_first_contact_s - v->plan_edge_from_s;
    snprintf(rec->verdict, sizeof rec->verdict, "%s", v->verdict);
    *cpu_s += v->cpu_s;
    tldr_sim_free(sim);
}

typedef struct worker_msg {
    tldr_sim_spread_sample rec;
    double cpu_s;
} worker_msg;

static int write_all(int fd, const void *buf, size_t n)
{
    const char *p = buf;
    while (n > 0) {
        ssize_t w = write(fd, p, n);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) return -1;
        p += w;
        n -= (size_t)w;
    }
    return 0;
}

static int read_all(int fd, void *buf, size_t n)
{
    char *p = buf;
    while (n > 0) {
        ssize_t r = read(fd, p, n);
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) return -1;
        p += r;
        n -= (size_t)r;
    }
    return 0;
}

typedef struct spread_job {
    const tldr_consistent_params *robot;
    const tldr_sim_settings *settings;
    const tldr_sim_task *task;
    const tldr_sim_spread_settings *spread;
    tldr_sim_setpoint_fn sp;
    void *sp_ctx;
    tldr_sim_plan_fn plan;
    void *plan_ctx;
} spread_job;

static tldr_status run_workers(const spread_job *J, tldr_sim_spread_result *res, tldr_error *err)
{
    const int jobs = J->spread->jobs < J->spread->samples ? J->spread->jobs : J->spread->samples;
    int fds[64];
    pid_t pids[64];
    const int nw = jobs > 64 ? 64 : jobs;
    int started = 0;
    tldr_status st = TLDR_OK;
    fflush(NULL); /* the workers must not write the parent's buffered output again */
    for (int w = 0; w < nw; w++) {
        int p[2];
        if (pipe(p) != 0) { st = tldr_error_set(err, TLDR_ERR_IO, "spread: pipe failed: %s", strerror(errno)); break; }
        pid_t pid = fork();
        if (pid < 0) {
            close(p[0]);
            close(p[1]);
            st = tldr_error_set(err, TLDR_ERR_IO, "spread: fork failed: %s", strerror(errno));
            break;
        }
        if (pid == 0) {
            close(p[0]);
            for (int k = 0; k < started; k++) close(fds[k]);
            for (int k = w; k < J->spread->samples; k += nw) {
                worker_msg m;
                memset(&m, 0, sizeof m);
                run_sample(J->robot, J->settings, J->task, J->spread, k, J->sp, J->sp_ctx, J->plan, J->plan_ctx,
                           &m.rec, &m.cpu_s);
                if (write_all(p[1], &m, sizeof m) != 0) _exit(2);
            }
            close(p[1]);
            _exit(0);
        }
        close(p[1]);
        fds[started] = p[0];
        pids[started] = pid;
        started++;
    }
    for (int w = 0; w < started; w++) {
        for (int k = w; k < J->spread->samples && st == TLDR_OK; k += nw) {
            worker_msg m;
            if (read_all(fds[w], &m, sizeof m) != 0) {
                st = tldr_error_set(err, TLDR_ERR_IO, "spread: worker %d stopped before sample %d", w, k);
                break;
            }
            res->sample[k] = m.rec;
            res->cpu_s += m.cpu_s;
        }
        close(fds[w]);
    }
    for (int w = 0; w < started; w++) {
        int status = 0;
        while (waitpid(pids[w], &status, 0) < 0 && errno == EINTR) {}
        if (st == TLDR_OK && !(WIFEXITED(status) && WEXITSTATUS(status) == 0))
            st = tldr_error_set(err, TLDR_ERR_IO, "spread: worker %d exited abnormally (status %d)", w, status);
    }
    return st;
}

tldr_status tldr_sim_spread_run(const tldr_consistent_params *robot, const tldr_sim_settings *settings,
                                const tldr_sim_task *task, const tldr_sim_spread_settings *spread,
                                tldr_sim_setpoint_fn setpoints, void *setpoint_ctx, tldr_sim_plan_fn plan,
                                void *plan_ctx, tldr_sim_spread_result **out, tldr_error *err)
{
    if (!robot || !settings || !task || !spread || !setpoints || !out)
        return tldr_error_set(err, TLDR_ERR_INVALID, "spread: NULL argument");
    *out = NULL;
    tldr_status st = check_spread(spread, err);
    if (st != TLDR_OK) return st;
    tldr_sim_spread_result *res = calloc(1, sizeof *res);
    if (res) res->sample = calloc((size_t)spread->samples, sizeof *res->sample);
    if (!res || !res->sample) {
        free(res);
        return tldr_error_set(err, TLDR_ERR_NOMEM, "spread: out of memory for %d samples", spread->samples);
    }
    res->samples = spread->samples;
    const spread_job J = {robot, settings, task, spread, setpoints, setpoint_ctx, plan, plan_ctx};
    if (spread->jobs == 1) {
        for (int k = 0; k < spread->samples; k++)
            run_sample(robot, settings, task, spread, k, setpoints, setpoint_ctx, plan, plan_ctx, &res->sample[k],
                       &res->cpu_s);
    } else if ((st = run_workers(&J, res, err)) != TLDR_OK) {
        tldr_sim_spread_free(res);
        return st;
    }
    for (int k = 0; k < res->samples; k++) {
        const tldr_sim_spread_sample *s = &res->sample[k];
        if (s->completed < 0) {
            st = tldr_error_set(err, s->verified > 0 ? (tldr_status)s->verified : TLDR_ERR_INVALID, "spread: %s",
                                s->verdict);
            tldr_sim_spread_free(res);
            return st;
        }
        res->verified += s->verified;
        if (s->worst_ratio > res->sample[res->worst].worst_ratio) res->worst = k;
    }
    res->success_rate = (double)res->verified / res->samples;
    *out = res;
    return TLDR_OK;
}

void tldr_sim_spread_free(tldr_sim_spread_result *r)
{
    if (!r) return;
    free(r->sample);
    free(r);
}

static void sample_json(FILE *f, const tldr_sim_spread_sample *s)
{
    fputs("{\"sample\": ", f);
    tldr_json_number(f, s->index);
    fputs(", \"verified\": ", f);
    fputs(s->verified ? "true" : "false", f);
    fputs(", \"worst_ratio\": ", f);
    tldr_json_number(f, s->worst_ratio);
    const char *keys[6] = {"mu_s", "mu_t", "mu_E", "mass", "force", "stiffness"};
    const double fac[6] = {s->f_mu_s, s->f_mu_t, s->f_mu_E, s->f_mass, s->f_force, s->f_stiffness};
    fputs(", \"factors\": {", f);
    for (int k = 0; k < 6; k++) {
        fprintf(f, "%s\"%s\": ", k ? ", " : "", keys[k]);
        tldr_json_number(f, fac[k]);
    }
    fputs("}, \"verdict\": ", f);
    tldr_json_string(f, s->verdict);
    fputc('}', f);
}

tldr_status tldr_sim_spread_write_json(const tldr_sim_spread_result *r, const tldr_sim_spread_settings *spread,
                                       FILE *f, tldr_error *err)
{
    if (!r || !spread || !f) return tldr_error_set(err, TLDR_ERR_INVALID, "spread JSON: NULL argument");
    fputs("  \"spread\": {\n    \"fractions\": {\"friction\": ", f);
    tldr_json_number(f, spread->friction);
    fputs(", \"mass\": ", f);
    tldr_json_number(f, spread->mass);
    fputs(", \"force\": ", f);
    tldr_json_number(f, spread->force);
    fputs(", \"stiffness\": ", f);
    tldr_json_number(f, spread->stiffness);
    fprintf(f, "},\n    \"seed\": %llu,\n    \"samples\": %d,\n    \"verified\": %d,\n    \"success_rate\": ",
            (unsigned long long)spread->seed, r->samples, r->verified);
    tldr_json_number(f, r->success_rate);
    fputs(",\n    \"worst\": ", f);
    sample_json(f, &r->sample[r->worst]);
    fputs(",\n    \"each\": [", f);
    for (int k = 0; k < r->samples; k++) {
        fputs(k ? ",\n      " : "\n      ", f);
        sample_json(f, &r->sample[k]);
    }
    fputs("\n    ]\n  }", f);
    if (ferror(f)) return tldr_error_set(err, TLDR_ERR_IO, "spread JSON: write failed");
    return TLDR_OK;
}

tldr_status tldr_sim_spread_write_csv(const tldr_sim_spread_result *r, FILE *f, tldr_error *err)
{
    if (!r || !f) return tldr_error_set(err, TLDR_ERR_INVALID, "spread.csv: NULL argument");
    fputs("sample,f_mu_s,f_mu_t,f_mu_E,f_mass,f_force,f_stiffness,verified,worst_ratio,theta_end [rad],"
          "theta_dot_end [rad/s],x_cm_end [m],tracking_max [m],contact_max [N],touchdown_max [m/s],"
          "liftoff_longest [s],edge_late [s],verdict\n", f);
    for (int k = 0; k < r->samples; k++) {
        const tldr_sim_spread_sample *s = &r->sample[k];
        fprintf(f, "%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,", s->index, s->f_mu_s,
                s->f_mu_t, s->f_mu_E, s->f_mass, s->f_force, s->f_stiffness, s->verified, s->worst_ratio,
                s->theta_end_rad, s->theta_dot_end_radps, s->x_cm_end_m, s->tracking_max_m, s->contact_max_N,
                s->touchdown_max_mps, s->liftoff_longest_s);
        if (!isnan(s->edge_late_s)) fprintf(f, "%.9g", s->edge_late_s); /* empty: no pivot, or never on the step */
        fputc(',', f);
        fputc('"', f); /* RFC 4180 quoting: the verdict has commas */
        for (const char *c = s->verdict; *c; c++) {
            if (*c == '"') fputc('"', f);
            fputc(*c, f);
        }
        fputs("\"\n", f);
    }
    if (ferror(f)) return tldr_error_set(err, TLDR_ERR_IO, "spread.csv: write failed");
    return TLDR_OK;
}
