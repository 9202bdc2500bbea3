/* A copy of an OCP description (phases, bounds, objective, links, jump maps, neighbour products; not the built
 * layout), so one task description can be transcribed on many meshes: a homotopy step, each mesh of a refinement. */
#include "ocp/ocp_internal.h"

#include <string.h>

static void copy_values(double *dst, const double *src, int n) { memcpy(dst, src, sizeof(double) * (size_t)n); }

static tldr_status copy_phase(tldr_ocp *dst, const tldr_phase *a, tldr_error *err)
{
    tldr_phase *b;
    tldr_status st = tldr_ocp_add_phase(dst, a->model, a->intervals, &b, err);
    if (st != TLDR_OK) return st;
    const int nx = a->nx, nu = a->nu, nc = a->nc, ny = nx + nu + nc;
    copy_values(b->x_lo, a->x_lo, nx); copy_values(b->x_hi, a->x_hi, nx);
    copy_values(b->x0_lo, a->x0_lo, nx); copy_values(b->x0_hi, a->x0_hi, nx);
    copy_values(b->xf_lo, a->xf_lo, nx); copy_values(b->xf_hi, a->xf_hi, nx);
    copy_values(b->u_lo, a->u_lo, nu); copy_values(b->u_hi, a->u_hi, nu);
    copy_values(b->u0_lo, a->u0_lo, nu); copy_values(b->u0_hi, a->u0_hi, nu);
    copy_values(b->uf_lo, a->uf_lo, nu); copy_values(b->uf_hi, a->uf_hi, nu);
    copy_values(b->c_lo, a->c_lo, nc); copy_values(b->c_hi, a->c_hi, nc);
    copy_values(b->cf_lo, a->cf_lo, nc); copy_values(b->cf_hi, a->cf_hi, nc);
    copy_values(b->lag_lin, a->lag_lin, ny); copy_values(b->lag_quad, a->lag_quad, ny);
    copy_values(b->rate_quad, a->rate_quad, nu);
    copy_values(b->x_scale, a->x_scale, nx); copy_values(b->u_scale, a->u_scale, nu);
    copy_values(b->c_scale, a->c_scale, nc); copy_values(b->c_backoff, a->c_backoff, nc);
    copy_values(b->x_guess0, a->x_guess0, nx); copy_values(b->x_guessf, a->x_guessf, nx);
    copy_values(b->u_guess, a->u_guess, nu);
    b->duration_lo_s = a->duration_lo_s;
    b->duration_hi_s = a->duration_hi_s;
    b->duration_guess_s = a->duration_guess_s;
    b->duration_scale_s = a->duration_scale_s;
    b->mayer_duration = a->mayer_duration;
    return TLDR_OK;
}

tldr_status tldr_ocp_copy(const tldr_ocp *src, tldr_ocp **out, tldr_error *err)
{
    *out = NULL;
    tldr_ocp *o;
    tldr_status st = tldr_ocp_create(&o, &src->settings, err);
    if (st != TLDR_OK) return st;
    for (int p = 0; p < src->nphases && st == TLDR_OK; p++) {
        const tldr_phase *a = &src->phases[p];
        st = copy_phase(o, a, err);
        if (st == TLDR_OK && a->mesh) st = tldr_ocp_set_mesh(o, p, a->intervals, a->mesh, err);
    }
    for (int k = 0; k < src->nlinks && st == TLDR_OK; k++)
        st = tldr_ocp_link(o, src->links[k].to_phase, src->links[k].from_state, src->links[k].to_state, err);
    for (int k = 0; k < src->njumps && st == TLDR_OK; k++)
        st = tldr_ocp_link_map(o, src->jumps[k].to_phase, src->jumps[k].map, err);
    for (int k = 0; k < src->nnbrs && st == TLDR_OK; k++) {
        const ocp_neighbour *nb = &src->nbrs[k];
        st = tldr_ocp_add_neighbour_product(o, nb->phase, nb->var, nb->out, nb->like, nb->sides, err);
    }
    if (st != TLDR_OK) {
        tldr_ocp_free(o);
        return tldr_error_prefix(err, "ocp copy: ");
    }
    *out = o;
    return TLDR_OK;
}

int tldr_solution_intervals(const tldr_solution *sol)
{
    int n = 0;
    for (int p = 0; p < sol->nphases; p++) n += sol->phases[p].intervals;
    return n;
}

tldr_transcription tldr_ocp_transcription(const tldr_ocp *o) { return o->settings.transcription; }
