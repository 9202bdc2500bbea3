/* solver.ipopt end to end: YAML text -> tldr_problem (io) -> tldr_ipopt_option (the conversion the app does) ->
 * tldr_solver_check_options (Ipopt's own option list) -> FILE:LINE:COL message; and the options reaching a solve.
 *
 * Ipopt prints its complaints on stdout; this is a TAP program, so any of that text leaking through would break
 * the test under meson. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "io/problem.h"
#include "solver/solver.h"
#include "tap.h"

#define BASE_PROBLEM                                                                                                  \
    "robot: {radius: 0.2, mass: 2.0}\n"                                                                                \
    "limits: {max_force: 1.0}\n"                                                                                       \
    "task: {type: roll, distance: 1.0}\n"                                                                              \
    "solver:\n"
static const char *const base = BASE_PROBLEM "  ipopt:\n";

/* What the caller (src/app) does: copy the loader's records into the solver's option type. */
static int convert(const tldr_problem *p, tldr_ipopt_option *o)
{
    for (int k = 0; k < p->solver.n_ipopt; k++) {
        const tldr_problem_ipopt_option *r = &p->solver.ipopt[k];
        o[k] = (tldr_ipopt_option){.name = r->name, .kind = (tldr_ipopt_kind)r->kind, .text = r->text,
                                   .integer = r->integer, .number = r->number};
    }
    return p->solver.n_ipopt;
}

typedef struct checked {
    tldr_status load, check;
    int failed;
    char msg[2 * TLDR_ERROR_MSG_LEN];
    tldr_problem p;
    tldr_ipopt_option opts[TLDR_MAX_IPOPT_OPTIONS];
    int n;
} checked;

/* Loads base + lines and checks the options; a refusal becomes "<string>:LINE:COL: ..." at the option's value. */
static void load_and_check(const char *lines, checked *c)
{
    char text[2048];
    snprintf(text, sizeof text, "%s%s", base, lines);
    tldr_error err = {0};
    memset(c, 0, sizeof *c);
    c->failed = -1;
    c->load = tldr_problem_parse_string(text, "<string>", &c->p, &err);
    if (c->load != TLDR_OK) {
        snprintf(c->msg, sizeof c->msg, "%s", err.msg);
        return;
    }
    c->n = convert(&c->p, c->opts);
    c->check = tldr_solver_check_options(c->opts, c->n, &c->failed, &err);
    if (c->check != TLDR_OK) {
        const tldr_src_loc at = c->p.solver.ipopt[c->failed].loc;
        snprintf(c->msg, sizeof c->msg, "%.256s:%d:%d: %s", c->p.source_path, at.line, at.col, err.msg);
    }
}

static void expect_refused(const char *lines, const char *where, const char *says, const char *what)
{
    checked c;
    load_and_check(lines, &c);
    tap_ok(c.load == TLDR_OK && c.check == TLDR_ERR_INPUT && strncmp(c.msg, where, strlen(where)) == 0 &&
               strstr(c.msg, says) != NULL,
           "%s: refused at %s, saying \"%s\" (%s)", what, where, says, c.msg);
}

static void expect_load_error(const char *lines, const char *where, const char *says, const char *what)
{
    checked c;
    load_and_check(lines, &c);
    tap_ok(c.load == TLDR_ERR_INPUT && strncmp(c.msg, where, strlen(where)) == 0 && strstr(c.msg, says) != NULL,
           "%s: the loader refuses it at %s (%s)", what, where, c.msg);
}

/* A one-variable NLP, min (x - 2)^2 on [0, 10], to see the options reach a solve. */
static tldr_status qf(void *c, const double *x, int nx, double *v, tldr_error *e)
{
    (void)c; (void)nx; (void)e;
    *v = (x[0] - 2) * (x[0] - 2);
    return TLDR_OK;
}
static tldr_status qgf(void *c, const double *x, int nx, double *g, tldr_error *e)
{
    (void)c; (void)nx; (void)e;
    g[0] = 2 * (x[0] - 2);
    return TLDR_OK;
}
static tldr_status qg(void *c, const double *x, int nx, double *v, tldr_error *e)
{
    (void)c; (void)x; (void)nx; (void)v; (void)e;
    return TLDR_OK;
}
static tldr_status qh(void *c, const double *x, int nx, double s, const double *l, int nl, double *v, tldr_error *e)
{
    (void)c; (void)x; (void)nx; (void)l; (void)nl; (void)e;
    v[0] = 2 * s;
    return TLDR_OK;
}
static const tldr_nlp_ops q_ops = {qf, qgf, qg, qg, qh};

int main(void)
{
    checked c;
    load_and_check("    mu_strategy: adaptive\n"
                   "    max_soc: 0\n"
                   "    mu_init: 1\n"
                   "    bound_push: 1e-3\n"
                   "    print_user_options: true\n"
                   "    mumps_pivot_order: 2\n",
                   &c);
    tap_ok(c.load == TLDR_OK && c.p.solver.n_ipopt == 6, "six options load (%s)", c.msg);
    tap_ok(c.p.solver.ipopt[0].kind == TLDR_IPOPT_VALUE_STRING && strcmp(c.p.solver.ipopt[0].text, "adaptive") == 0 &&
               c.p.solver.ipopt[1].kind == TLDR_IPOPT_VALUE_INTEGER && c.p.solver.ipopt[1].integer == 0 &&
               c.p.solver.ipopt[3].kind == TLDR_IPOPT_VALUE_NUMBER && c.p.solver.ipopt[3].number == 1e-3 &&
               c.p.solver.ipopt[4].kind == TLDR_IPOPT_VALUE_STRING && strcmp(c.p.solver.ipopt[4].text, "yes") == 0,
           "value kinds follow the YAML: word -> string, 0 -> integer, 1e-3 -> number, true -> \"yes\"");
    tap_ok(c.p.solver.ipopt[0].loc.line == 6 && c.p.solver.ipopt[0].loc.col == 18,
           "each value's position is recorded (mu_strategy's at %d:%d, want 6:18)", c.p.solver.ipopt[0].loc.line,
           c.p.solver.ipopt[0].loc.col);
    tap_ok(c.check == TLDR_OK && c.failed == -1, "Ipopt accepts them all (%s)", c.msg);
    tap_ok(c.opts[2].kind == TLDR_IPOPT_NUMBER && c.opts[2].number == 1.0 && c.opts[1].kind == TLDR_IPOPT_INTEGER,
           "mu_init: 1 (a number option written as an integer) is passed on as the number 1; max_soc stays integer");

    /* printed back, they load to the same options (strings stay strings, 1e-3 stays a number) */
    {
        char *printed = NULL;
        size_t len = 0;
        FILE *mem = open_memstream(&printed, &len);
        tldr_problem_print_ipopt(mem, &c.p);
        fclose(mem);
        char text[4096];
        snprintf(text, sizeof text, "%s%s", BASE_PROBLEM, printed);
        tldr_problem q;
        tldr_error err = {0};
        tldr_status st = tldr_problem_parse_string(text, "<printed>", &q, &err);
        int same = st == TLDR_OK && q.solver.n_ipopt == c.p.solver.n_ipopt;
        for (int k = 0; same && k < q.solver.n_ipopt; k++) {
            const tldr_problem_ipopt_option *a = &c.p.solver.ipopt[k], *b = &q.solver.ipopt[k];
            same = strcmp(a->name, b->name) == 0 && a->kind == b->kind && strcmp(a->text, b->text) == 0 &&
                   a->integer == b->integer && a->number == b->number;
        }
        tap_ok(same, "tldr_problem_print_ipopt's text loads back to the same six options (%s)", err.msg);
        free(printed);
    }

    /* the options reach Ipopt: print_user_options lists what was set, in Ipopt's own output file */
    {
        char path[64];
        snprintf(path, sizeof path, "/tmp/tldropt-test-ipopt-options.%ld.txt", (long)getpid());
        tldr_ipopt_option opts[TLDR_MAX_IPOPT_OPTIONS + 2];
        int n = c.n;
        memcpy(opts, c.opts, sizeof(tldr_ipopt_option) * (size_t)n);
        opts[n++] = (tldr_ipopt_option){.name = "output_file", .kind = TLDR_IPOPT_STRING, .text = path};
        opts[n++] = (tldr_ipopt_option){.name = "file_print_level", .kind = TLDR_IPOPT_INTEGER, .integer = 5};
        int failed;
        tldr_error err = {0};
        tldr_status st = tldr_solver_check_options(opts, n, &failed, &err);
        double lo = 0, hi = 10, x = 7;
        int hr = 0, hc = 0;
        tldr_nlp nlp = {.n = 1, .m = 0, .x_lo = &lo, .x_hi = &hi, .nnz_hess = 1, .hess_row = &hr, .hess_col = &hc,
                        .ops = &q_ops};
        tldr_solver_settings s;
        tldr_solver_settings_default(&s);
        s.ipopt_options = opts;
        s.n_ipopt_options = n;
        tldr_solver_result r;
        if (st == TLDR_OK) st = tldr_solver_solve(&nlp, &s, &x, NULL, NULL, NULL, &r, &err);
        tap_ok(st == TLDR_OK && fabs(x - 2) < 1e-6, "a solve with the options converges (x = %g, %s)", x, err.msg);
        char line[512];
        int adaptive = 0, pivot = 0, bound_push = 0;
        FILE *fp = fopen(path, "r");
        while (fp && fgets(line, sizeof line, fp)) {
            if (strstr(line, "mu_strategy") && strstr(line, "adaptive")) adaptive = 1;
            if (strstr(line, "mumps_pivot_order") && strstr(line, "= 2")) pivot = 1;
            if (strstr(line, "bound_push") && strstr(line, "0.001")) bound_push = 1;
        }
        if (fp) fclose(fp);
        remove(path);
        tap_ok(adaptive && pivot && bound_push,
               "Ipopt's list of user options shows mu_strategy = adaptive, mumps_pivot_order = 2 (over the tool's "
               "default 0) and bound_push = 0.001");
    }

    /* refusals from Ipopt, at the value's FILE:LINE:COL */
    expect_refused("    mu_stratgy: adaptive\n", "<string>:6:17:", "not a valid option", "a misspelt name");
    expect_refused("    max_soc: 0\n    mu_strategy: fast\n", "<string>:7:18:", "monotone",
                   "a string outside the valid settings (the message lists them)");
    expect_refused("    max_soc: 1.5\n", "<string>:6:14:", "of type Integer", "a fraction for an integer option");
    expect_refused("    max_soc: -1\n", "<string>:6:14:", "0 <= (4) <= +inf", "an integer below the option's range");
    expect_refused("    mu_init: 0\n", "<string>:6:14:", "0 < (0.1)", "a number outside the option's range");
    expect_refused("    mu_init: small\n", "<string>:6:14:", "of type Number", "a word for a number option");
    expect_refused("    mu_init: \"0.1\"\n", "<string>:6:14:", "not of type String", "quoted text is a string");
    /* refusals of the tool's own options, naming the key to use */
    expect_refused("    tol: 1e-6\n", "<string>:6:10:", "set solver.tol", "tol");
    expect_refused("    max_iter: 10\n", "<string>:6:15:", "set solver.max_iter", "max_iter");
    expect_refused("    linear_solver: ma27\n", "<string>:6:20:", "set solver.linear_solver", "linear_solver");
    expect_refused("    hessian_approximation: limited-memory\n", "<string>:6:28:", "set solver.hessian",
                   "hessian_approximation");
    expect_refused("    option_file_name: my.opt\n", "<string>:6:23:", "ipopt.opt", "option_file_name");
    expect_refused("    nlp_scaling_method: gradient-based\n", "<string>:6:25:", "scaling", "nlp_scaling_method");
    expect_refused("    warm_start_target_mu: 1e-4\n", "<string>:6:27:", "segmentation fault", "warm_start_target_mu");
    tap_ok(tldr_solver_option_warning("warm_start_init_point") != NULL && tldr_solver_option_warning("mu_init") &&
               tldr_solver_option_warning("mu_strategy") == NULL,
           "warm_start_init_point and mu_init come with a warning (the re-solves set them), mu_strategy without");

    /* what the loader itself refuses */
    expect_load_error("    Mu_Init: 1\n", "<string>:6:5:", "lower-case", "a name that is not Ipopt's spelling");
    expect_load_error("    mu_init: 1\n    mu_init: 2\n", "<string>:7:5:", "duplicate key solver.ipopt.mu_init",
                      "a duplicate option");
    expect_load_error("    mu_init: .nan\n", "<string>:6:14:", "finite", "a non-finite number");
    expect_load_error("    mu_init:\n", "<string>:6:5:", "has no value", "an option without a value");
    expect_load_error("    mu_init: [1, 2]\n", "<string>:6:14:", "single value", "a list");
    expect_load_error("    007\n", "<string>:6:5:", "mapping", "not a mapping");
    return tap_done();
}
