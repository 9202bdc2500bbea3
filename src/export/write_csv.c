/* setpoints.csv: every knot of the table in time order, the integers and their SI values (docs/export-format.md). */
#include "core/json.h"
#include "export/table.h"

/* One knot's values, wherever they are stored. */
typedef struct knot_row {
    const char *kind; /* "tick", "before", "after" */
    uint32_t index, t_us;
    double t_s;
    const int32_t *l;
    const int16_t *v, *f;
    int32_t theta;
    uint32_t contact, phase;
} knot_row;

static void num(FILE *f, double v)
{
    fputc(',', f);
    tldr_json_number(f, v);
}

static void write_row(FILE *f, const tldr_export_table *t, const knot_row *k)
{
    const tldr_player_table *p = &t->player;
    const uint32_t R = p->rods;
    fprintf(f, "%s,%u,%u", k->kind, (unsigned)k->index, (unsigned)k->t_us);
    num(f, k->t_s);
    fprintf(f, ",%u,%ld", (unsigned)k->phase, (long)k->theta);
    for (uint32_t r = 0; r < R; r++) fprintf(f, ",%u", (unsigned)((k->contact >> r) & 1u));
    for (uint32_t r = 0; r < R; r++) fprintf(f, ",%ld", (long)k->l[r]);
    for (uint32_t r = 0; r < R; r++) fprintf(f, ",%d", (int)k->v[r]);
    for (uint32_t r = 0; r < R; r++) fprintf(f, ",%d", (int)k->f[r]);
    /* count x scale is an exact integer in sub-units: one division rounds it to the nearest double */
    num(f, k->theta / 1e6);
    for (uint32_t r = 0; r < R; r++) num(f, k->l[r] / 1e6);
    for (uint32_t r = 0; r < R; r++) num(f, (double)k->v[r] * p->v_lsb_nmps / 1e9);
    for (uint32_t r = 0; r < R; r++) num(f, (double)k->f[r] * p->f_lsb_uN / 1e6);
    fputc('\n', f);
}

static knot_row tick_row(const tldr_export_table *t, uint32_t k)
{
    const tldr_player_table *p = &t->player;
    const uint32_t R = p->rods, u = k + 1 < p->samples ? k * p->tick_us : p->duration_us;
    const double t_s = k + 1 < p->samples ? t->t0_s + (double)u * 1e-6 : t->tf_s;
    knot_row row = {"tick", k, u, t_s, p->l_um + k * R, p->v + k * R, p->f + k * R, p->theta_urad[k],
                    p->contact[k], p->phase[k]};
    return row;
}

static knot_row event_row(const tldr_export_table *t, uint32_t e, uint32_t side)
{
    const tldr_player_table *p = &t->player;
    const uint32_t R = p->rods, rec = e * 2 + side;
    knot_row row = {side ? "after" : "before", e, p->event_t_us[e], t->event_t_s[e], p->event_l_um + rec * R,
                    p->event_v + rec * R, p->event_f + rec * R, p->event_theta_urad[rec], p->event_contact[rec],
                    p->event_phase[rec]};
    return row;
}

tldr_status tldr_export_write_csv(const tldr_export_table *t, FILE *f, tldr_error *err)
{
    const tldr_player_table *p = &t->player;
    const uint32_t R = p->rods;
    fputs("knot,index,t [us],t [s],phase,theta [urad]", f);
    for (uint32_t r = 0; r < R; r++) fprintf(f, ",contact_%u", (unsigned)r);
    for (uint32_t r = 0; r < R; r++) fprintf(f, ",l_%u [um]", (unsigned)r);
    for (uint32_t r = 0; r < R; r++) fprintf(f, ",v_%u [count]", (unsigned)r);
    for (uint32_t r = 0; r < R; r++) fprintf(f, ",f_%u [count]", (unsigned)r);
    fputs(",theta [rad]", f);
    for (uint32_t r = 0; r < R; r++) fprintf(f, ",l_%u [m]", (unsigned)r);
    for (uint32_t r = 0; r < R; r++) fprintf(f, ",v_%u [m/s]", (unsigned)r);
    for (uint32_t r = 0; r < R; r++) fprintf(f, ",f_%u [N]", (unsigned)r);
    fputc('\n', f);
    /* time order; at one microsecond the event rows (before, after) come before the tick */
    uint32_t e = 0;
    for (uint32_t k = 0; k < p->samples; k++) {
        const uint32_t u = k + 1 < p->samples ? k * p->tick_us : p->duration_us;
        for (; e < p->events && p->event_t_us[e] <= u; e++) {
            knot_row before = event_row(t, e, 0), after = event_row(t, e, 1);
            write_row(f, t, &before);
            write_row(f, t, &after);
        }
        knot_row row = tick_row(t, k);
        write_row(f, t, &row);
    }
    if (ferror(f)) return tldr_error_set(err, TLDR_ERR_IO, "export: writing setpoints.csv failed");
    return TLDR_OK;
}
