/* A point's problem file (the base's tree, the overrides, the point's values, its own name) and the checks that
 * every point is a valid problem before anything runs; the sweep's life cycle and accessors. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/text.h"
#include "io/problem.h"
#include "sweep/sweep_internal.h"

static tldr_status nomem(tldr_error *err) { return tldr_error_set(err, TLDR_ERR_NOMEM, "sweep: out of memory"); }

tldr_status sweep_point_tree(const tldr_sweep *sw, int p, yt_node **root, tldr_error *err)
{
    *root = yt_copy(sw->base, -1);
    if (!*root) return nomem(err);
    tldr_status st = TLDR_OK;
    for (size_t i = 0; sw->overrides && i + 1 < sw->overrides->n && st == TLDR_OK; i += 2) {
        const yt_node *k = sw->overrides->items[i];
        yt_node *v = yt_copy(sw->overrides->items[i + 1], -1);
        st = v ? yt_set_path(root, k->text, v, k->line, k->col, err) : nomem(err);
        if (st == TLDR_ERR_INPUT)
            st = sweep_fail(sw, k->line, k->col, err, "override %s: %s", k->text, err ? err->msg : "");
    }
    for (int a = 0; a < sw->naxes && st == TLDR_OK; a++) {
        const sweep_axis *ax = &sw->axis[a];
        const sweep_value *val = &ax->values[sw->index[p * sw->naxes + a]];
        yt_node *v = yt_new_scalar(val->text, val->plain, val->line, val->col, ORIGIN_SWEEP);
        st = v ? yt_set_path(root, ax->key, v, ax->line, ax->col, err) : nomem(err);
        if (st == TLDR_ERR_INPUT)
            st = sweep_fail(sw, ax->line, ax->col, err, "axis %s: %s", ax->key, err ? err->msg : "");
    }
    if (st == TLDR_OK) {
        char name[128];
        const int room = (int)sizeof name - 2 - sw->id_width;
        snprintf(name, sizeof name, "%.*s-%s", room, sw->base_name, tldr_sweep_point_id(sw, p));
        yt_node *v = yt_new_scalar(name, 0, sw->name_line, sw->name_col, ORIGIN_MADE);
        st = v ? yt_set_path(root, "name", v, sw->name_line, sw->name_col, err) : nomem(err);
    }
    if (st != TLDR_OK) {
        yt_free(*root);
        *root = NULL;
    }
    return st;
}

/* "robot.rods.stroke = 0.08, robot.rods.max_force = 30" */
static void describe_point(const tldr_sweep *sw, int p, char *buf, size_t n)
{
    buf[0] = '\0';
    for (int a = 0; a < sw->naxes; a++)
        tldr_text_append(buf, n, ", ", "%s = %s", sw->axis[a].key, tldr_sweep_value(sw, p, a));
}

static void point_comment(const tldr_sweep *sw, int p, char *buf, size_t n)
{
    char values[512];
    describe_point(sw, p, values, sizeof values);
    /* no paths: the text must not depend on the working directory the sweep is run from (a rerun compares it) */
    snprintf(buf, n, "point %s of sweep %s: %s\nproblem %s with the sweep's overrides and this point's values, "
             "written by tldropt sweep", tldr_sweep_point_id(sw, p), sw->name, values, sw->base_name);
}

tldr_status tldr_sweep_point_text(const tldr_sweep *sw, int point, char **text, tldr_error *err)
{
    *text = NULL;
    if (!sw || point < 0 || point >= sw->npoints)
        return tldr_error_set(err, TLDR_ERR_INVALID, "tldr_sweep_point_text: no point %d", point);
    yt_node *root;
    tldr_status st = sweep_point_tree(sw, point, &root, err);
    if (st != TLDR_OK) return st;
    char comment[1024];
    point_comment(sw, point, comment, sizeof comment);
    size_t len;
    st = yt_emit(root, comment, text, &len, NULL, NULL, err);
    yt_free(root);
    return st;
}

/* A loader message about the point's text ("point:12:5: robot.rods.stroke must be > 0 m (got 0)") moved to where
 * the offending node came from: the sweep file, or the base problem file. */
static tldr_status point_error(const tldr_sweep *sw, int p, const yt_line_origin *lines, int nlines,
                               const char *msg, tldr_error *err)
{
    int line = 0, col = 0, used = 0;
    const char *rest = msg;
    if (sscanf(msg, "point:%d:%d: %n", &line, &col, &used) == 2 && used > 0) rest = msg + used;
    const yt_node *at = yt_origin_at(lines, nlines, line, col);
    const char *file = sw->path;
    int l = sw->axes_line, c = sw->axes_col;
    if (at && at->origin == ORIGIN_BASE && sw->base_path[0]) {
        file = sw->base_path;
        l = at->line;
        c = at->col;
    } else if (at && at->origin != ORIGIN_MADE) {
        l = at->line;
        c = at->col;
    }
    char values[512];
    describe_point(sw, p, values, sizeof values);
    return tldr_error_set(err, TLDR_ERR_INPUT, "%s:%d:%d: point %s (%s): %s", file, l, c, tldr_sweep_point_id(sw, p),
                          values, rest);
}

/* Every point's text through the problem loader, so that a bad value is found before anything runs. */
static tldr_status check_points(const tldr_sweep *sw, tldr_error *err)
{
    tldr_problem *prob = malloc(sizeof *prob);
    if (!prob) return nomem(err);
    tldr_status st = TLDR_OK;
    for (int p = 0; p < sw->npoints && st == TLDR_OK; p++) {
        yt_node *root;
        st = sweep_point_tree(sw, p, &root, err);
        char *text = NULL;
        size_t len;
        yt_line_origin *lines = NULL;
        int nlines = 0;
        if (st == TLDR_OK) st = yt_emit(root, NULL, &text, &len, &lines, &nlines, err);
        if (st == TLDR_OK) {
            tldr_error perr = {0};
            if (tldr_problem_parse_string(text, "point", prob, &perr) != TLDR_OK)
                st = perr.code == TLDR_ERR_INPUT ? point_error(sw, p, lines, nlines, perr.msg, err)
                                                 : tldr_error_set(err, perr.code, "%s", perr.msg);
        }
        free(lines);
        free(text);
        yt_free(root);
    }
    free(prob);
    return st;
}

tldr_status tldr_sweep_load(tldr_sweep **out, const char *path, tldr_error *err)
{
    if (!out || !path) return tldr_error_set(err, TLDR_ERR_INVALID, "tldr_sweep_load: NULL argument");
    *out = NULL;
    tldr_sweep *sw = calloc(1, sizeof *sw);
    if (!sw) return nomem(err);
    tldr_status st = TLDR_OK;
    if (snprintf(sw->path, sizeof sw->path, "%s", path) >= (int)sizeof sw->path)
        st = tldr_error_set(err, TLDR_ERR_IO, "sweep file path is longer than %zu characters", sizeof sw->path - 1);
    char *text = NULL;
    size_t len = 0;
    if (st == TLDR_OK) st = tldr_text_file_read(path, "sweep file", &text, &len, err);
    if (st == TLDR_OK) st = sweep_parse_file(sw, text, len, err);
    free(text);
    if (st == TLDR_OK) st = sweep_expand(sw, err);
    if (st == TLDR_OK) st = check_points(sw, err);
    if (st != TLDR_OK) {
        tldr_sweep_free(sw);
        return st;
    }
    *out = sw;
    return TLDR_OK;
}

void tldr_sweep_free(tldr_sweep *sw)
{
    if (!sw) return;
    for (int a = 0; a < sw->naxes; a++) {
        for (int k = 0; k < sw->axis[a].nvalues; k++) free(sw->axis[a].values[k].text);
        free(sw->axis[a].values);
    }
    yt_free(sw->base);
    yt_free(sw->overrides);
    free(sw->index);
    free(sw->ids);
    free(sw);
}

const char *tldr_sweep_name(const tldr_sweep *sw) { return sw->name; }
const char *tldr_sweep_path(const tldr_sweep *sw) { return sw->path; }
tldr_sweep_combine tldr_sweep_get_combine(const tldr_sweep *sw) { return sw->combine; }
int tldr_sweep_npoints(const tldr_sweep *sw) { return sw->npoints; }
int tldr_sweep_naxes(const tldr_sweep *sw) { return sw->naxes; }
const char *tldr_sweep_axis_key(const tldr_sweep *sw, int axis) { return sw->axis[axis].key; }
const char *tldr_sweep_axis_unit(const tldr_sweep *sw, int axis) { return sw->axis[axis].unit; }

const char *tldr_sweep_point_id(const tldr_sweep *sw, int point)
{
    return sw->ids + (size_t)point * (size_t)(sw->id_width + 1);
}

const char *tldr_sweep_value(const tldr_sweep *sw, int point, int axis)
{
    return sw->axis[axis].values[sw->index[point * sw->naxes + axis]].text;
}
