/* solver.ipopt from the problem file into the solver's options (solver_options.h). */
#include "app/solver_options.h"

tldr_status tldr_app_ipopt_options(const tldr_problem *p, tldr_ipopt_option out[TLDR_MAX_IPOPT_OPTIONS], int *n,
                                   tldr_error *err)
{
    *n = p->solver.n_ipopt;
    for (int k = 0; k < *n; k++) {
        const tldr_problem_ipopt_option *o = &p->solver.ipopt[k];
        out[k] = (tldr_ipopt_option){o->name, TLDR_IPOPT_STRING, o->text, o->integer, o->number};
        if (o->kind == TLDR_IPOPT_VALUE_INTEGER) out[k].kind = TLDR_IPOPT_INTEGER;
        else if (o->kind == TLDR_IPOPT_VALUE_NUMBER) out[k].kind = TLDR_IPOPT_NUMBER;
    }
    int failed = -1;
    tldr_error e = {TLDR_OK, ""};
    if (*n == 0 || tldr_solver_check_options(out, *n, &failed, &e) == TLDR_OK) return TLDR_OK;
    if (failed < 0) return tldr_error_set(err, e.code, "%s: solver.ipopt: %s", p->source_path, e.msg);
    const tldr_problem_ipopt_option *o = &p->solver.ipopt[failed];
    return tldr_error_set(err, e.code, "%s:%d:%d: solver.ipopt: %s", p->source_path, o->loc.line, o->loc.col, e.msg);
}
