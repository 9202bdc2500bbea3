/* OCP description, validation, NLP layout and sparsity (built once). */
#include "ocp/ocp_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void tldr_ocp_settings_default(tldr_ocp_settings *s)
{
    s->transcription = TLDR_TRAPEZOID;
    s->obj_scale = 0.0;
    s->bound_midpoints = 1;
}

tldr_status tldr_ocp_create(tldr_ocp **out, const tldr_ocp_settings *s, tldr_error *err)
{
    *out = NULL;
    tldr_ocp *o = calloc(1, sizeof *o);
    if (!o) return tldr_error_set(err, TLDR_ERR_NOMEM, "ocp: out of memory");
    if (s) o->settings = *s;
    else tldr_ocp_settings_default(&o->settings);
    if (o->settings.transcription != TLDR_TRAPEZOID && o->settings.transcription != TLDR_HERMITE_SIMPSON) {
        free(o);
        return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: unknown transcription %d", (int)s->transcription);
    }
    *out = o;
    return TLDR_OK;
}

static void free_layout(phase_layout *L)
{
    free(L->beta); free(L->hfrac); free(L->sfrac); free(L->path_idx); free(L->final_idx); free(L->mid_idx); free(L->rate_idx); free(L->nbr_var); free(L->jmask); free(L->hmask);
    free(L->hb_i); free(L->hb_j); free(L->hc_j); free(L->y); free(L->J); free(L->dynw);
    free(L->H); free(L->w); free(L->v); free(L->grad);
    memset(L, 0, sizeof *L);
}

static void free_phase_arrays(tldr_phase *ph)
{
    /* every array of a phase lives in one block starting at x_lo; the mesh is separate */
    free(ph->x_lo);
    free(ph->mesh);
}

void tldr_ocp_free(tldr_ocp *o)
{
    if (!o) return;
    for (int p = 0; p < o->nphases; p++) {
        free_phase_arrays(&o->phases[p]);
        if (o->lay) free_layout(&o->lay[p]);
    }
    for (int k = 0; k < o->njumps; k++) {
        ocp_jump *j = &o->jumps[k];
        free(j->jmask); free(j->hmask); free(j->hb_i); free(j->hb_j); free(j->y); free(j->J); free(j->H); free(j->w);
    }
    free(o->phases); free(o->lay); free(o->links); free(o->nbrs);
    free(o->x_lo); free(o->x_hi); free(o->g_lo); free(o->g_hi); free(o->x_scale); free(o->g_scale);
    free(o->jac_row); free(o->jac_col); free(o->hess_row); free(o->hess_col); free(o->x_cached);
    free(o);
}

tldr_status tldr_ocp_add_phase(tldr_ocp *o, const tldr_model *model, int intervals, tldr_phase **out,
                               tldr_error *err)
{
    if (o->built) return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: cannot add a phase after build");
    if (!model || !model->ops || model->nx <= 0 || model->nu < 0 || model->nc < 0)
        return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: phase %d: invalid model", o->nphases);
    if (intervals < 1 || intervals > 1000000)
        return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: phase %d: intervals must be in 1..1000000 (got %d)",
                              o->nphases, intervals);
    if (o->nphases == o->cap_phases) {
        int cap = o->cap_phases ? 2 * o->cap_phases : 4;
        tldr_phase *np = realloc(o->phases, sizeof *np * (size_t)cap);
        if (!np) return tldr_error_set(err, TLDR_ERR_NOMEM, "ocp: out of memory");
        o->phases = np;
        o->cap_phases = cap;
    }
    tldr_phase *ph = &o->phases[o->nphases];
    memset(ph, 0, sizeof *ph);
    const int nx = model->nx, nu = model->nu, nc = model->nc, ny = nx + nu + nc;
    /* one block: 16 bound arrays (x: 6 of nx, u: 6 of nu, c: 4 of nc), lag 2*ny, scales, back-offs, guesses */
    size_t total = (size_t)6 * nx + 6 * (size_t)nu + 5 * (size_t)nc + 2 * (size_t)ny + (size_t)(nx + nu + nc) +
                   2 * (size_t)nx + 2 * (size_t)nu + 1;
    double *b = malloc(sizeof *b * total);
    if (!b) return tldr_error_set(err, TLDR_ERR_NOMEM, "ocp: out of memory");
    double *q = b;
#define TAKE(ptr, k) (ptr = q, q += (k))
    TAKE(ph->x_lo, nx); TAKE(ph->x_hi, nx); TAKE(ph->x0_lo, nx); TAKE(ph->x0_hi, nx);
    TAKE(ph->xf_lo, nx); TAKE(ph->xf_hi, nx);
    TAKE(ph->u_lo, nu); TAKE(ph->u_hi, nu); TAKE(ph->u0_lo, nu); TAKE(ph->u0_hi, nu);
    TAKE(ph->uf_lo, nu); TAKE(ph->uf_hi, nu);
    TAKE(ph->c_lo, nc); TAKE(ph->c_hi, nc); TAKE(ph->cf_lo, nc); TAKE(ph->cf_hi, nc);
    TAKE(ph->lag_lin, ny); TAKE(ph->lag_quad, ny);
    TAKE(ph->x_scale, nx); TAKE(ph->u_scale, nu); TAKE(ph->c_scale, nc); TAKE(ph->c_backoff, nc);
    TAKE(ph->x_guess0, nx); TAKE(ph->x_guessf, nx); TAKE(ph->u_guess, nu); TAKE(ph->rate_quad, nu);
#undef TAKE
    for (int i = 0; i < nx; i++) {
        ph->x_lo[i] = ph->x0_lo[i] = ph->xf_lo[i] = -INFINITY;
        ph->x_hi[i] = ph->x0_hi[i] = ph->xf_hi[i] = INFINITY;
        ph->x_scale[i] = 0;
        ph->x_guess0[i] = ph->x_guessf[i] = NAN;
    }
    for (int i = 0; i < nu; i++) {
        ph->u_lo[i] = ph->u0_lo[i] = ph->uf_lo[i] = -INFINITY;
        ph->u_hi[i] = ph->u0_hi[i] = ph->uf_hi[i] = INFINITY;
        ph->u_scale[i] = 0; ph->u_guess[i] = NAN;
        ph->rate_quad[i] = 0;
    }
    for (int i = 0; i < nc; i++) {
        ph->c_lo[i] = ph->cf_lo[i] = -INFINITY; ph->c_hi[i] = ph->cf_hi[i] = INFINITY; ph->c_scale[i] = 0;
        ph->c_backoff[i] = 0;
    }
    for (int i = 0; i < ny; i++) ph->lag_lin[i] = ph->lag_quad[i] = 0;
    ph->model = model;
    ph->nx = nx; ph->nu = nu; ph->nc = nc;
    ph->intervals = intervals;
    ph->duration_lo_s = 0;
    ph->duration_hi_s = INFINITY;
    ph->duration_guess_s = NAN;
    ph->duration_scale_s = 0;
    ph->mayer_duration = 0;
    o->nphases++;
    *out = ph;
    return TLDR_OK;
}

tldr_status tldr_ocp_link(tldr_ocp *o, int to_phase, int from_state, int to_state, tldr_error *err)
{
    if (o->built) return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: cannot add a link after build");
    if (to_phase < 1 || to_phase >= o->nphases)
        return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: link into phase %d: phases are 1..%d", to_phase,
                              o->nphases - 1);
    if (from_state < 0 || from_state >= o->phases[to_phase - 1].nx || to_state < 0 ||
        to_state >= o->phases[to_phase].nx)
        return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: link into phase %d: state index out of range (%d -> %d)",
                              to_phase, from_state, to_state);
    if (o->nlinks == o->cap_links) {
        int cap = o->cap_links ? 2 * o->cap_links : 8;
        ocp_link *nl = realloc(o->links, sizeof *nl * (size_t)cap);
        if (!nl) return tldr_error_set(err, TLDR_ERR_NOMEM, "ocp: out of memory");
        o->links = nl;
        o->cap_links = cap;
    }
    o->links[o->nlinks++] = (ocp_link){to_phase, from_state, to_state};
    return TLDR_OK;
}

tldr_status tldr_ocp_add_neighbour_product(tldr_ocp *o, int p, int var, int out, int like, tldr_neighbour_sides sides,
                                           tldr_error *err)
{
    if (o->built) return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: cannot add a neighbour product after build");
    if (p < 0 || p >= o->nphases)
        return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: neighbour product: no phase %d", p);
    const tldr_phase *ph = &o->phases[p];
    if (var < 0 || var >= ph->nx + ph->nu || out < 0 || out >= ph->nc || like < 0 || like >= ph->nc)
        return tldr_error_set(err, TLDR_ERR_INVALID,
                              "ocp: phase %d: neighbour product of variable %d and output %d (like %d) out of range "
                              "(%d variables, %d outputs)", p, var, out, like, ph->nx + ph->nu, ph->nc);
    if (sides != TLDR_NEIGHBOUR_BOTH && sides != TLDR_NEIGHBOUR_BEFORE)
        return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: phase %d: neighbour product: sides %d unknown", p, (int)sides);
    if (o->nnbrs == o->cap_nbrs) {
        int cap = o->cap_nbrs ? 2 * o->cap_nbrs : 16;
        ocp_neighbour *nn = realloc(o->nbrs, sizeof *nn * (size_t)cap);
        if (!nn) return tldr_error_set(err, TLDR_ERR_NOMEM, "ocp: out of memory");
        o->nbrs = nn;
        o->cap_nbrs = cap;
    }
    o->nbrs[o->nnbrs++] = (ocp_neighbour){p, var, out, like, sides};
    return TLDR_OK;
}

tldr_status tldr_ocp_link_all(tldr_ocp *o, int to_phase, tldr_error *err)
{
    if (to_phase < 1 || to_phase >= o->nphases)
        return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: link into phase %d: phases are 1..%d", to_phase,
                              o->nphases - 1);
    if (o->phases[to_phase - 1].nx != o->phases[to_phase].nx)
        return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: link_all into phase %d: state counts differ (%d vs %d)",
                              to_phase, o->phases[to_phase - 1].nx, o->phases[to_phase].nx);
    for (int i = 0; i < o->phases[to_phase].nx; i++) {
        tldr_status st = tldr_ocp_link(o, to_phase, i, i, err);
        if (st != TLDR_OK) return st;
    }
    return TLDR_OK;
}

tldr_status tldr_ocp_link_map(tldr_ocp *o, int to_phase, const tldr_model *map, tldr_error *err)
{
    if (o->built) return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: cannot add a jump map after build");
    if (to_phase < 1 || to_phase >= o->nphases)
        return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: jump map into phase %d: phases are 1..%d", to_phase,
                              o->nphases - 1);
    const int nx = o->phases[to_phase].nx;
    if (!map || !map->ops || map->nu != 0 || map->nx != nx || o->phases[to_phase - 1].nx != nx)
        return tldr_error_set(err, TLDR_ERR_INVALID,
                              "ocp: jump map into phase %d must map %d states to %d with no controls", to_phase,
                              o->phases[to_phase - 1].nx, nx);
    if (o->njumps == (int)(sizeof o->jumps / sizeof o->jumps[0]))
        return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: too many jump maps");
    ocp_jump *j = &o->jumps[o->njumps];
    memset(j, 0, sizeof *j);
    j->to_phase = to_phase;
    j->map = map;
    j->nx = nx;
    const size_t ny = (size_t)tldr_model_ny(map);
    j->jmask = calloc(ny * (size_t)nx + 1, 1);
    j->hmask = calloc((size_t)nx * nx + 1, 1);
    j->hb_i = malloc(sizeof(int) * ((size_t)nx * nx + 1));
    j->hb_j = malloc(sizeof(int) * ((size_t)nx * nx + 1));
    j->y = malloc(sizeof(double) * ny);
    j->J = malloc(sizeof(double) * ny * (size_t)nx);
    j->H = malloc(sizeof(double) * (size_t)nx * nx);
    j->w = calloc(ny, sizeof(double));
    o->njumps++; /* counted now so tldr_ocp_free releases whatever was allocated */
    if (!j->jmask || !j->hmask || !j->hb_i || !j->hb_j || !j->y || !j->J || !j->H || !j->w)
        return tldr_error_set(err, TLDR_ERR_NOMEM, "ocp: out of memory (jump map)");
    map->ops->jac_mask(map, j->jmask);
    map->ops->hess_mask(map, j->hmask);
    for (int a = 0; a < nx; a++)
        for (int b = 0; b <= a; b++)
            if (j->hmask[a * nx + b] || j->hmask[b * nx + a]) { j->hb_i[j->nhb] = a; j->hb_j[j->nhb] = b; j->nhb++; }
    return TLDR_OK;
}

int tldr_ocp_num_phases(const tldr_ocp *o) { return o->nphases; }
tldr_phase *tldr_ocp_phase(tldr_ocp *o, int p) { return (p >= 0 && p < o->nphases) ? &o->phases[p] : NULL; }
const tldr_phase *tldr_ocp_phase_const(const tldr_ocp *o, int p) { return (p >= 0 && p < o->nphases) ? &o->phases[p] : NULL; }

tldr_status tldr_ocp_set_mesh(tldr_ocp *o, int p, int intervals, const double *fr, tldr_error *err)
{
    if (o->built) return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: cannot change a mesh after build");
    if (p < 0 || p >= o->nphases) return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: set_mesh: no phase %d", p);
    if (intervals < 1 || intervals > 1000000)
        return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: phase %d: intervals must be in 1..1000000 (got %d)", p,
                              intervals);
    tldr_phase *ph = &o->phases[p];
    double *mesh = NULL;
    if (fr) {
        if (fr[0] != 0.0 || fr[intervals] != 1.0)
            return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: phase %d: mesh must run from 0 to 1 (got %g .. %g)", p,
                                  fr[0], fr[intervals]);
        for (int k = 0; k < intervals; k++)
            if (!(fr[k + 1] > fr[k]))
                return tldr_error_set(err, TLDR_ERR_INVALID,
                                      "ocp: phase %d: mesh fractions must increase (interval %d: %g .. %g)", p, k,
                                      fr[k], fr[k + 1]);
        mesh = malloc(sizeof(double) * (size_t)(intervals + 1));
        if (!mesh) return tldr_error_set(err, TLDR_ERR_NOMEM, "ocp: phase %d: out of memory (mesh)", p);
        memcpy(mesh, fr, sizeof(double) * (size_t)(intervals + 1));
    }
    free(ph->mesh);
    ph->mesh = mesh;
    ph->intervals = intervals;
    return TLDR_OK;
}

/* Unit-interval coefficients; each interval's rows scale gamma by its length fraction hfrac_k. */
static void set_transcription_tables(phase_layout *L, tldr_transcription tr, int N)
{
    if (tr == TLDR_TRAPEZOID) {
        L->stride = 1; L->noffsets = 2; L->nsets = 1;
        L->sets[0] = (defect_set){{-1, 1, 0}, {-0.5, -0.5, 0}};
        L->npoints = N + 1;
    } else {
        L->stride = 2; L->noffsets = 3; L->nsets = 2;
        /* midpoint interpolation: x_m - (x_a + x_b)/2 - h/8 (f_a - f_b) */
        L->sets[0] = (defect_set){{-0.5, 1, -0.5}, {-1.0 / 8, 0, 1.0 / 8}};
        /* Simpson: x_b - x_a - h/6 (f_a + 4 f_m + f_b) */
        L->sets[1] = (defect_set){{-1, 0, 1}, {-1.0 / 6, -4.0 / 6, -1.0 / 6}};
        L->npoints = 2 * N + 1;
    }
}

/* Interval fractions, point times and quadrature weights (trapezoid / Simpson per interval) from the mesh. */
static void set_mesh_tables(phase_layout *L, tldr_transcription tr, int N, const double *mesh)
{
    for (int k = 0; k < N; k++) L->hfrac[k] = mesh ? mesh[k + 1] - mesh[k] : 1.0 / N;
    for (int q = 0; q < L->npoints; q++) L->beta[q] = 0;
    double s = 0;
    for (int k = 0; k < N; k++) {
        const double h = L->hfrac[k];
        if (tr == TLDR_TRAPEZOID) {
            L->sfrac[k] = s;
            L->beta[k] += 0.5 * h;
            L->beta[k + 1] += 0.5 * h;
        } else {
            L->sfrac[2 * k] = s;
            L->sfrac[2 * k + 1] = s + 0.5 * h;
            L->beta[2 * k] += h / 6;
            L->beta[2 * k + 1] += 4 * h / 6;
            L->beta[2 * k + 2] += h / 6;
        }
        s = mesh ? mesh[k + 1] : (double)(k + 1) / N;
    }
    L->sfrac[L->npoints - 1] = 1.0;
}

/* Hessian pattern within one point and its coupling with T (see transcription.c for the values). */
static tldr_status build_hessian_pattern(const tldr_phase *ph, phase_layout *L, tldr_error *err)
{
    const int nx = ph->nx, nz = L->nz, ny = L->ny;
    unsigned char *blk = calloc((size_t)nz * nz, 1), *cross = calloc((size_t)nz + 1, 1);
    if (!blk || !cross) { free(blk); free(cross); return tldr_error_set(err, TLDR_ERR_NOMEM, "ocp: out of memory"); }
    for (int i = 0; i < nz * nz; i++) blk[i] = L->hmask[i];
    for (int j = 0; j < nz; j++)
        if (ph->lag_quad[j] != 0) blk[j * nz + j] = 1;
    for (int k = 0; k < ph->nc; k++) {
        const unsigned char *row = L->jmask + (size_t)(nx + k) * nz;
        if (ph->lag_quad[nz + k] != 0)
            for (int i = 0; i < nz; i++)
                for (int j = 0; j < nz; j++)
                    if (row[i] && row[j]) blk[i * nz + j] = 1;
        if (ph->lag_quad[nz + k] != 0 || ph->lag_lin[nz + k] != 0)
            for (int j = 0; j < nz; j++) cross[j] |= row[j];
    }
    for (int i = 0; i < nx; i++)
        for (int j = 0; j < nz; j++) cross[j] |= L->jmask[(size_t)i * nz + j];
    for (int j = 0; j < nz; j++)
        if (ph->lag_quad[j] != 0 || ph->lag_lin[j] != 0) cross[j] = 1;
    (void)ny;
    int nb = 0, nc = 0;
    for (int i = 0; i < nz; i++)
        for (int j = 0; j <= i; j++) nb += blk[i * nz + j] || blk[j * nz + i];
    for (int j = 0; j < nz; j++) nc += cross[j];
    L->hb_i = malloc(sizeof(int) * (size_t)(nb + 1));
    L->hb_j = malloc(sizeof(int) * (size_t)(nb + 1));
    L->hc_j = malloc(sizeof(int) * (size_t)(nc + 1));
    if (!L->hb_i || !L->hb_j || !L->hc_j) {
        free(blk); free(cross);
        return tldr_error_set(err, TLDR_ERR_NOMEM, "ocp: out of memory");
    }
    L->nhb = L->nhc = 0;
    for (int i = 0; i < nz; i++)
        for (int j = 0; j <= i; j++)
            if (blk[i * nz + j] || blk[j * nz + i]) { L->hb_i[L->nhb] = i; L->hb_j[L->nhb] = j; L->nhb++; }
    for (int j = 0; j < nz; j++)
        if (cross[j]) L->hc_j[L->nhc++] = j;
    free(blk); free(cross);
    return TLDR_OK;
}

static tldr_status layout_phase(tldr_ocp *o, int p, int *var, int *row, tldr_error *err)
{
    tldr_phase *ph = &o->phases[p];
    phase_layout *L = &o->lay[p];
    const tldr_model *mdl = ph->model;
    L->nz = ph->nx + ph->nu;
    L->ny = ph->nx + ph->nc;
    set_transcription_tables(L, o->settings.transcription, ph->intervals);
    const size_t np = (size_t)L->npoints, nz = (size_t)L->nz, ny = (size_t)L->ny;
    L->beta = malloc(sizeof(double) * np);
    L->sfrac = malloc(sizeof(double) * np);
    L->hfrac = malloc(sizeof(double) * (size_t)ph->intervals);
    L->jmask = calloc(ny * nz + 1, 1);
    L->hmask = calloc(nz * nz + 1, 1);
    L->path_idx = malloc(sizeof(int) * (size_t)(ph->nc + 1));
    L->final_idx = malloc(sizeof(int) * (size_t)(ph->nc + 1));
    L->mid_idx = malloc(sizeof(int) * (size_t)(ph->nx + 1));
    L->rate_idx = malloc(sizeof(int) * (size_t)(ph->nu + 1));
    L->nbr_var = malloc(sizeof(int) * (4 * (size_t)o->nnbrs + 1)); /* nbr_out, nbr_like, nbr_sides follow */
    L->y = malloc(sizeof(double) * np * ny);
    L->J = malloc(sizeof(double) * np * ny * nz);
    L->dynw = malloc(sizeof(double) * np * (size_t)ph->nx);
    L->H = malloc(sizeof(double) * nz * nz);
    L->w = malloc(sizeof(double) * ny);
    L->v = malloc(sizeof(double) * nz);
    L->grad = malloc(sizeof(double) * nz);
    if (!L->beta || !L->sfrac || !L->hfrac || !L->jmask || !L->hmask || !L->path_idx || !L->final_idx || !L->mid_idx || !L->rate_idx || !L->nbr_var || !L->y || !L->J || !L->dynw ||
        !L->H || !L->w || !L->v || !L->grad)
        return tldr_error_set(err, TLDR_ERR_NOMEM, "ocp: phase %d: out of memory (%zu points, nz %zu)", p, np, nz);
    set_mesh_tables(L, o->settings.transcription, ph->intervals, ph->mesh);
    mdl->ops->jac_mask(mdl, L->jmask);
    mdl->ops->hess_mask(mdl, L->hmask);
    L->npath = L->nfinal = 0;
    for (int j = 0; j < ph->nc; j++) {
        if (isfinite(ph->c_lo[j]) || isfinite(ph->c_hi[j])) L->path_idx[L->npath++] = j;
        if (isfinite(ph->cf_lo[j]) || isfinite(ph->cf_hi[j])) L->final_idx[L->nfinal++] = j;
    }
    L->nrate = 0;
    for (int j = 0; j < ph->nu; j++)
        if (ph->rate_quad[j] != 0) L->rate_idx[L->nrate++] = j;
    L->nmid = 0;
    if (o->settings.transcription == TLDR_TRAPEZOID && o->settings.bound_midpoints)
        for (int i = 0; i < ph->nx; i++)
            if (isfinite(ph->x_lo[i]) || isfinite(ph->x_hi[i])) L->mid_idx[L->nmid++] = i;
    L->midset[0] = (defect_set){{1, 0, 0}, {0.5, 0, 0}}; /* the Bernstein control point x_a + (h/2) f_a */
    L->nbr_out = L->nbr_var + o->nnbrs;
    L->nbr_like = L->nbr_out + o->nnbrs;
    L->nbr_sides = L->nbr_like + o->nnbrs;
    L->nnbr = 0;
    for (int k = 0; k < o->nnbrs; k++) {
        const ocp_neighbour *nb = &o->nbrs[k];
        if (nb->phase != p || !(isfinite(ph->c_lo[nb->like]) || isfinite(ph->c_hi[nb->like]))) continue;
        L->nbr_var[L->nnbr] = nb->var;
        L->nbr_out[L->nnbr] = nb->out;
        L->nbr_like[L->nnbr] = nb->like;
        L->nbr_sides[L->nnbr] = (int)nb->sides;
        L->nnbr++;
    }
    tldr_status st = build_hessian_pattern(ph, L, err);
    if (st != TLDR_OK) return st;
    L->var_T = (*var)++;
    L->var_z0 = *var;
    *var += L->npoints * L->nz;
    L->row_def0 = *row;
    *row += ph->intervals * L->nsets * ph->nx;
    L->row_path0 = *row;
    *row += L->npoints * L->npath;
    L->row_final0 = *row;
    *row += L->nfinal;
    L->row_mid0 = *row;
    *row += ph->intervals * TLDR_OCP_NSUB * L->nmid;
    L->row_nbr0 = *row;
    *row += (L->npoints - 1) * L->nnbr * 2;
    return TLDR_OK;
}

static tldr_status validate_phase(const tldr_phase *ph, int p, tldr_error *err)
{
    const tldr_model *m = ph->model;
    if (!(ph->duration_lo_s >= 0) || !(ph->duration_hi_s >= ph->duration_lo_s) || ph->duration_hi_s <= 0)
        return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: phase %d: duration bounds [%g, %g] s are not 0 <= lo <= hi, hi > 0",
                              p, ph->duration_lo_s, ph->duration_hi_s);
    for (int i = 0; i < ph->nx; i++) {
        const char *nm = m->ops->var_info(m, TLDR_VAR_STATE, i).name;
        if (!(ph->x_lo[i] <= ph->x_hi[i]))
            return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: phase %d: state '%s' bounds [%g, %g] are empty", p,
                                  nm, ph->x_lo[i], ph->x_hi[i]);
        if (!(fmax(ph->x_lo[i], ph->x0_lo[i]) <= fmin(ph->x_hi[i], ph->x0_hi[i])))
            return tldr_error_set(err, TLDR_ERR_INVALID,
                                  "ocp: phase %d: initial bounds [%g, %g] of state '%s' lie outside its bounds [%g, %g]",
                                  p, ph->x0_lo[i], ph->x0_hi[i], nm, ph->x_lo[i], ph->x_hi[i]);
        if (!(fmax(ph->x_lo[i], ph->xf_lo[i]) <= fmin(ph->x_hi[i], ph->xf_hi[i])))
            return tldr_error_set(err, TLDR_ERR_INVALID,
                                  "ocp: phase %d: final bounds [%g, %g] of state '%s' lie outside its bounds [%g, %g]",
                                  p, ph->xf_lo[i], ph->xf_hi[i], nm, ph->x_lo[i], ph->x_hi[i]);
    }
    for (int i = 0; i < ph->nu; i++)
        if (!(ph->rate_quad[i] >= 0) || !isfinite(ph->rate_quad[i]))
            return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: phase %d: control '%s' rate weight %g is not >= 0", p,
                                  m->ops->var_info(m, TLDR_VAR_CONTROL, i).name, ph->rate_quad[i]);
        else if (!(ph->u_lo[i] <= ph->u_hi[i]))
            return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: phase %d: control '%s' bounds [%g, %g] are empty", p,
                                  m->ops->var_info(m, TLDR_VAR_CONTROL, i).name, ph->u_lo[i], ph->u_hi[i]);
        else if (!(fmax(ph->u_lo[i], ph->u0_lo[i]) <= fmin(ph->u_hi[i], ph->u0_hi[i])) ||
                 !(fmax(ph->u_lo[i], ph->uf_lo[i]) <= fmin(ph->u_hi[i], ph->uf_hi[i])))
            return tldr_error_set(err, TLDR_ERR_INVALID,
                                  "ocp: phase %d: first-point bounds [%g, %g] or last-point bounds [%g, %g] of control "
                                  "'%s' lie outside its bounds [%g, %g]", p, ph->u0_lo[i], ph->u0_hi[i], ph->uf_lo[i],
                                  ph->uf_hi[i], m->ops->var_info(m, TLDR_VAR_CONTROL, i).name, ph->u_lo[i],
                                  ph->u_hi[i]);
    for (int i = 0; i < ph->nc; i++)
        if (!(ph->c_lo[i] <= ph->c_hi[i]) || !(ph->cf_lo[i] <= ph->cf_hi[i]))
            return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: phase %d: output '%s' bounds are empty", p,
                                  m->ops->var_info(m, TLDR_VAR_OUTPUT, i).name);
        else if (!(ph->c_backoff[i] >= 0 && isfinite(ph->c_backoff[i])) ||
                 (ph->c_lo[i] < ph->c_hi[i] && !(ph->c_lo[i] + ph->c_backoff[i] <= ph->c_hi[i] - ph->c_backoff[i])))
            return tldr_error_set(err, TLDR_ERR_INVALID,
                                  "ocp: phase %d: output '%s' back-off %g is negative, not finite or empties its bounds "
                                  "[%g, %g]", p, m->ops->var_info(m, TLDR_VAR_OUTPUT, i).name, ph->c_backoff[i],
                                  ph->c_lo[i], ph->c_hi[i]);
    return TLDR_OK;
}

static tldr_status build_sparsity(tldr_ocp *o, tldr_error *err)
{
    int count = 0;
    tldr_ocp_jac_walk(o, NULL, NULL, NULL, NULL, &count);
    o->nnz_jac = count;
    o->jac_row = malloc(sizeof(int) * (size_t)(count + 1));
    o->jac_col = malloc(sizeof(int) * (size_t)(count + 1));
    if (!o->jac_row || !o->jac_col) return tldr_error_set(err, TLDR_ERR_NOMEM, "ocp: out of memory (Jacobian)");
    tldr_ocp_jac_walk(o, NULL, o->jac_row, o->jac_col, NULL, &count);
    count = 0;
    tldr_ocp_hess_structure(o, NULL, NULL, &count);
    o->nnz_hess = count;
    o->hess_row = malloc(sizeof(int) * (size_t)(count + 1));
    o->hess_col = malloc(sizeof(int) * (size_t)(count + 1));
    if (!o->hess_row || !o->hess_col) return tldr_error_set(err, TLDR_ERR_NOMEM, "ocp: out of memory (Hessian)");
    tldr_ocp_hess_structure(o, o->hess_row, o->hess_col, &count);
    return TLDR_OK;
}

tldr_status tldr_ocp_build(tldr_ocp *o, tldr_error *err)
{
    if (o->built) return TLDR_OK;
    if (o->nphases == 0) return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: no phases");
    for (int p = 0; p < o->nphases; p++) {
        tldr_status st = validate_phase(&o->phases[p], p, err);
        if (st != TLDR_OK) return st;
    }
    o->lay = calloc((size_t)o->nphases, sizeof *o->lay);
    if (!o->lay) return tldr_error_set(err, TLDR_ERR_NOMEM, "ocp: out of memory");
    int var = 0, row = 0;
    for (int p = 0; p < o->nphases; p++) {
        tldr_status st = layout_phase(o, p, &var, &row, err);
        if (st != TLDR_OK) return st;
    }
    o->row_link0 = row;
    row += o->nlinks;
    for (int k = 0; k < o->njumps; k++) {
        o->jumps[k].row0 = row;
        row += o->jumps[k].nx;
    }
    o->n = var;
    o->m = row;
    const size_t n = (size_t)o->n, m = (size_t)o->m;
    o->x_lo = malloc(sizeof(double) * n); o->x_hi = malloc(sizeof(double) * n);
    o->x_scale = malloc(sizeof(double) * n); o->x_cached = malloc(sizeof(double) * n);
    o->g_lo = malloc(sizeof(double) * (m + 1)); o->g_hi = malloc(sizeof(double) * (m + 1));
    o->g_scale = malloc(sizeof(double) * (m + 1));
    if (!o->x_lo || !o->x_hi || !o->x_scale || !o->x_cached || !o->g_lo || !o->g_hi || !o->g_scale)
        return tldr_error_set(err, TLDR_ERR_NOMEM, "ocp: out of memory (%zu variables, %zu constraints)", n, m);
    tldr_status st = build_sparsity(o, err);
    if (st != TLDR_OK) return st;
    o->built = 1;
    return TLDR_OK;
}

/* Automatic scale: the largest finite magnitude among the given bounds, else 1. */
static double auto_scale(double given, const double *vals, int nvals)
{
    if (given > 0) return given;
    double s = 0;
    for (int i = 0; i < nvals; i++)
        if (isfinite(vals[i])) s = fmax(s, fabs(vals[i]));
    return s > 1e-12 ? s : 1.0;
}

void tldr_ocp_refresh_bounds(tldr_ocp *o)
{
    for (int p = 0; p < o->nphases; p++) {
        const tldr_phase *ph = &o->phases[p];
        const phase_layout *L = &o->lay[p];
        const int nx = ph->nx, nu = ph->nu, nz = L->nz;
        double tb[3] = {ph->duration_lo_s, ph->duration_hi_s, ph->duration_guess_s};
        o->x_lo[L->var_T] = ph->duration_lo_s;
        o->x_hi[L->var_T] = ph->duration_hi_s;
        o->x_scale[L->var_T] = auto_scale(ph->duration_scale_s, tb, 3);
        for (int q = 0; q < L->npoints; q++) {
            double *lo = o->x_lo + L->var_z0 + (size_t)q * nz, *hi = o->x_hi + L->var_z0 + (size_t)q * nz;
            double *sc = o->x_scale + L->var_z0 + (size_t)q * nz;
            for (int i = 0; i < nx; i++) {
                lo[i] = ph->x_lo[i];
                hi[i] = ph->x_hi[i];
                if (q == 0) { lo[i] = fmax(lo[i], ph->x0_lo[i]); hi[i] = fmin(hi[i], ph->x0_hi[i]); }
                if (q == L->npoints - 1) { lo[i] = fmax(lo[i], ph->xf_lo[i]); hi[i] = fmin(hi[i], ph->xf_hi[i]); }
                double b[6] = {ph->x_lo[i], ph->x_hi[i], ph->x0_lo[i], ph->x0_hi[i], ph->xf_lo[i], ph->xf_hi[i]};
                sc[i] = auto_scale(ph->x_scale[i], b, 6);
            }
            for (int i = 0; i < nu; i++) {
                lo[nx + i] = ph->u_lo[i];
                hi[nx + i] = ph->u_hi[i];
                if (q == 0) { lo[nx + i] = fmax(lo[nx + i], ph->u0_lo[i]); hi[nx + i] = fmin(hi[nx + i], ph->u0_hi[i]); }
                if (q == L->npoints - 1) {
                    lo[nx + i] = fmax(lo[nx + i], ph->uf_lo[i]);
                    hi[nx + i] = fmin(hi[nx + i], ph->uf_hi[i]);
                }
                double b[2] = {ph->u_lo[i], ph->u_hi[i]}; /* the path bounds set the scale */
                sc[nx + i] = auto_scale(ph->u_scale[i], b, 2);
            }
        }
        for (int k = 0; k < ph->intervals * L->nsets; k++)
            for (int i = 0; i < nx; i++) {
                int r = L->row_def0 + k * nx + i;
                o->g_lo[r] = o->g_hi[r] = 0;
                o->g_scale[r] = o->x_scale[L->var_z0 + i];
            }
        for (int q = 0; q < L->npoints; q++)
            for (int j = 0; j < L->npath; j++) {
                int r = L->row_path0 + q * L->npath + j, c = L->path_idx[j];
                const double back = ph->c_lo[c] < ph->c_hi[c] ? ph->c_backoff[c] : 0.0; /* inf +- b stays inf */
                o->g_lo[r] = ph->c_lo[c] + back;
                o->g_hi[r] = ph->c_hi[c] - back;
                double b[2] = {ph->c_lo[c], ph->c_hi[c]};
                o->g_scale[r] = auto_scale(ph->c_scale[c], b, 2);
            }
        for (int k = 0; k < ph->intervals * TLDR_OCP_NSUB; k++)
            for (int j = 0; j < L->nmid; j++) {
                int r = L->row_mid0 + k * L->nmid + j, i = L->mid_idx[j];
                o->g_lo[r] = ph->x_lo[i];
                o->g_hi[r] = ph->x_hi[i];
                o->g_scale[r] = o->x_scale[L->var_z0 + i];
            }
        for (int r = L->row_nbr0; r < L->row_nbr0 + (L->npoints - 1) * L->nnbr * 2; r++) {
            const int j = ((r - L->row_nbr0) / 2) % L->nnbr, c = L->nbr_like[j];
            const int unbounded = (r - L->row_nbr0) % 2 == 1 && L->nbr_sides[j] == TLDR_NEIGHBOUR_BEFORE;
            o->g_lo[r] = unbounded ? -INFINITY : ph->c_lo[c];
            o->g_hi[r] = unbounded ? INFINITY : ph->c_hi[c];
            double b[2] = {ph->c_lo[c], ph->c_hi[c]};
            o->g_scale[r] = auto_scale(ph->c_scale[c], b, 2);
        }
        for (int j = 0; j < L->nfinal; j++) {
            int r = L->row_final0 + j, c = L->final_idx[j];
            o->g_lo[r] = ph->cf_lo[c];
            o->g_hi[r] = ph->cf_hi[c];
            double b[4] = {ph->cf_lo[c], ph->cf_hi[c], ph->c_lo[c], ph->c_hi[c]};
            o->g_scale[r] = auto_scale(ph->c_scale[c], b, 4);
        }
    }
    for (int k = 0; k < o->nlinks; k++) {
        int r = o->row_link0 + k;
        o->g_lo[r] = o->g_hi[r] = 0;
        const phase_layout *L = &o->lay[o->links[k].to_phase];
        o->g_scale[r] = o->x_scale[L->var_z0 + o->links[k].to_state];
    }
    for (int k = 0; k < o->njumps; k++)
        for (int i = 0; i < o->jumps[k].nx; i++) {
            int r = o->jumps[k].row0 + i;
            o->g_lo[r] = o->g_hi[r] = 0;
            o->g_scale[r] = o->x_scale[o->lay[o->jumps[k].to_phase].var_z0 + i];
        }
}

tldr_status tldr_ocp_nlp(tldr_ocp *o, tldr_nlp *nlp, tldr_error *err)
{
    if (!o->built) return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: tldr_ocp_nlp before tldr_ocp_build");
    for (int p = 0; p < o->nphases; p++) {
        tldr_status st = validate_phase(&o->phases[p], p, err);
        if (st != TLDR_OK) return st;
    }
    tldr_ocp_refresh_bounds(o);
    o->have_y = o->have_J = 0;
    memset(nlp, 0, sizeof *nlp);
    nlp->n = o->n;
    nlp->m = o->m;
    nlp->x_lo = o->x_lo; nlp->x_hi = o->x_hi;
    nlp->g_lo = o->g_lo; nlp->g_hi = o->g_hi;
    nlp->nnz_jac = o->nnz_jac; nlp->jac_row = o->jac_row; nlp->jac_col = o->jac_col;
    nlp->nnz_hess = o->nnz_hess; nlp->hess_row = o->hess_row; nlp->hess_col = o->hess_col;
    nlp->x_scale = o->x_scale;
    nlp->g_scale = o->g_scale;
    nlp->obj_scale = o->settings.obj_scale;
    nlp->ops = &tldr_ocp_nlp_ops;
    nlp->ctx = o;
    return TLDR_OK;
}

static double clamp(double v, double lo, double hi) { return fmin(fmax(v, lo), hi); }

/* A point inside [lo, hi]: the midpoint if both finite, else the finite one, else 0 clamped. */
static double inside(double lo, double hi)
{
    if (isfinite(lo) && isfinite(hi)) return 0.5 * (lo + hi);
    if (isfinite(lo)) return fmax(lo, 0.0);
    if (isfinite(hi)) return fmin(hi, 0.0);
    return 0.0;
}

tldr_status tldr_ocp_initial_guess(tldr_ocp *o, double *xn, tldr_error *err)
{
    if (!o->built) return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: initial guess before build");
    tldr_ocp_refresh_bounds(o);
    for (int p = 0; p < o->nphases; p++) {
        const tldr_phase *ph = &o->phases[p];
        const phase_layout *L = &o->lay[p];
        double T = ph->duration_guess_s;
        if (!isfinite(T)) {
            if (ph->duration_lo_s == ph->duration_hi_s) T = ph->duration_lo_s;
            else if (isfinite(ph->duration_hi_s)) T = 0.5 * (ph->duration_lo_s + ph->duration_hi_s);
            else T = ph->duration_lo_s > 0 ? 2 * ph->duration_lo_s : 1.0;
        }
        xn[L->var_T] = clamp(T, ph->duration_lo_s, ph->duration_hi_s);
        for (int q = 0; q < L->npoints; q++) {
            double s = L->sfrac[q];
            double *z = xn + L->var_z0 + (size_t)q * L->nz;
            const double *lo = o->x_lo + L->var_z0 + (size_t)q * L->nz, *hi = o->x_hi + L->var_z0 + (size_t)q * L->nz;
            for (int i = 0; i < ph->nx; i++) {
                double a = isfinite(ph->x_guess0[i]) ? ph->x_guess0[i]
                                                     : inside(fmax(ph->x_lo[i], ph->x0_lo[i]), fmin(ph->x_hi[i], ph->x0_hi[i]));
                double b = isfinite(ph->x_guessf[i]) ? ph->x_guessf[i]
                                                     : inside(fmax(ph->x_lo[i], ph->xf_lo[i]), fmin(ph->x_hi[i], ph->xf_hi[i]));
                z[i] = clamp(a + s * (b - a), lo[i], hi[i]);
            }
            for (int i = 0; i < ph->nu; i++) {
                double g = isfinite(ph->u_guess[i]) ? ph->u_guess[i] : inside(ph->u_lo[i], ph->u_hi[i]);
                z[ph->nx + i] = clamp(g, lo[ph->nx + i], hi[ph->nx + i]);
            }
        }
    }
    return TLDR_OK;
}
