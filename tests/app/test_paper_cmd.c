/* `tldropt paper` (tldr_app_paper) end to end in a temporary directory, and the SVG writer it uses
 * (src/plot/svg.h): nice ticks, escaping, gaps, fixed ranges, atomic save, error paths. */
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "app/app.h"
#include "plot/svg.h"
#include "reference_file.h" /* slurp */
#include "tap.h"

static size_t count(const char *hay, const char *needle)
{
    size_t n = 0;
    for (const char *p = hay; (p = strstr(p, needle)); p += strlen(needle)) n++;
    return n;
}

static void remove_dir(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d) return;
    struct dirent *e;
    char path[4096];
    while ((e = readdir(d))) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        if (snprintf(path, sizeof path, "%s/%s", dir, e->d_name) < (int)sizeof path) remove(path);
    }
    closedir(d);
    rmdir(dir);
}

static int dir_has_tmp(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d) return 0;
    struct dirent *e;
    int found = 0;
    while ((e = readdir(d)))
        if (strstr(e->d_name, ".tmp.")) found = 1;
    closedir(d);
    return found;
}

static void test_ticks(void)
{
    tldr_error err;
    double first = 0, step = 0;
    int n = 0;
    tap_ok(tldr_svg_nice_ticks(0.0, 6.283185307, 8, &first, &step, &n, &err) == TLDR_OK && step == 1.0 &&
               first == 0.0 && n == 7,
           "ticks over [0, 2 pi]: first %g step %g count %d", first, step, n);
    tldr_svg_nice_ticks(-0.37, 1.52, 6, &first, &step, &n, &err);
    tap_ok(fabs(step - 0.5) < 1e-15 && fabs(first - 0.0) < 1e-15 && n == 4,
           "ticks over [-0.37, 1.52]: first %g step %g count %d", first, step, n);
    tldr_svg_nice_ticks(0.0, 1.5, 6, &first, &step, &n, &err);
    tap_ok(fabs(step - 0.25) < 1e-15 && n == 7, "ticks over [0, 1.5]: step %g count %d", step, n);
    tldr_svg_nice_ticks(1e-4, 9e-4, 6, &first, &step, &n, &err);
    tap_ok(fabs(step - 2e-4) < 1e-18 && n >= 4, "ticks over [1e-4, 9e-4]: step %g count %d", step, n);
    tap_ok(tldr_svg_nice_ticks(1.0, 1.0, 6, &first, &step, &n, &err) == TLDR_ERR_INVALID, "empty range rejected");
}

static void test_chart(const char *dir)
{
    tldr_error err;
    char path[4096];
    snprintf(path, sizeof path, "%s/chart.svg", dir);
    tldr_svg_chart *ch = NULL;
    tap_ok(tldr_svg_chart_create(&ch, &err) == TLDR_OK, "chart created");
    const double x[5] = {0, 1, NAN, 3, 4}, y[5] = {0, 1, 5, 9, 16};
    tldr_svg_chart_title(ch, "a < b & \"c\"", &err);
    tldr_svg_chart_xlabel(ch, "t", "s", &err);
    tldr_svg_chart_ylabel(ch, "x", NULL, &err);
    tldr_svg_style dots = {.marker = TLDR_SVG_MARKER_SQUARE, .no_line = 1};
    tap_ok(tldr_svg_chart_add_series(ch, "with gap", x, y, 5, NULL, &err) == TLDR_OK, "series added");
    tap_ok(tldr_svg_chart_add_series(ch, "markers", x, y, 5, &dots, &err) == TLDR_OK, "marker series added");
    tap_ok(tldr_svg_chart_add_vline(ch, 2.5, "limit", NULL, &err) == TLDR_OK, "vline added");
    tap_ok(tldr_svg_chart_add_note(ch, 1, 1, "note <1>", 1, &err) == TLDR_OK, "note added");
    tap_ok(tldr_svg_chart_add_series(ch, "empty", x, y, 0, NULL, &err) == TLDR_ERR_INVALID, "empty series rejected");
    tldr_svg_style bad = {.color = "red\" onload=\"x"};
    tap_ok(tldr_svg_chart_add_series(ch, "bad", x, y, 5, &bad, &err) == TLDR_ERR_INVALID,
           "colour with markup rejected");
    tap_ok(tldr_svg_chart_xrange(ch, 2, 1, &err) == TLDR_ERR_INVALID, "inverted range rejected");
    tap_ok(tldr_svg_chart_save(ch, path, 600, 400, &err) == TLDR_OK, "chart saved: %s", err.msg);
    char *s = slurp(path);
    tap_ok(s && strstr(s, "<svg") && strstr(s, "</svg>"), "chart file is an SVG document");
    tap_ok(s && strstr(s, "a &lt; b &amp; &quot;c&quot;") && strstr(s, "note &lt;1&gt;"), "text is XML-escaped");
    tap_ok(s && strstr(s, "t [s]") && strstr(s, ">x<"), "axis labels with and without unit");
    /* the gap splits the line into two pieces: two M commands in the series path */
    const char *p = s ? strstr(s, "<path d=\"") : NULL;
    int pieces = 0;
    if (p)
        for (const char *q = p + 9; *q && *q != '"'; q++) pieces += *q == 'M';
    tap_ok(pieces == 2, "NaN makes a gap (%d pieces)", pieces);
    tap_ok(s && count(s, "<rect") >= 4 + 1, "square markers drawn (%zu rects)", s ? count(s, "<rect") : 0);
    tap_ok(s && strstr(s, ">20<") && !strstr(s, ">25<"), "automatic y range: data max 16 -> top tick 20, no 25");
    tap_ok(!dir_has_tmp(dir), "no temporary file left behind");
    free(s);
    tap_ok(tldr_svg_chart_save(ch, "/nonexistent-dir/x.svg", 600, 400, &err) == TLDR_ERR_IO,
           "unwritable path reported: %s", err.msg);
    tap_ok(tldr_svg_chart_save(ch, path, 100, 50, &err) == TLDR_ERR_INVALID, "too small viewport rejected");
    tldr_svg_chart_free(ch);

    /* primitives on a canvas, written to a FILE* */
    tldr_svg_canvas *cv = NULL;
    tap_ok(tldr_svg_canvas_create(200, 100, &cv, &err) == TLDR_OK, "canvas created");
    tldr_svg_paint pt = {"blue", 2, "none", "4 2", 0.5};
    tldr_svg_circle(cv, 50, 50, 10, &pt, &err);
    tldr_svg_line(cv, 0, 0, 200, 100, NULL, &err);
    tldr_svg_text(cv, 10, 90, "ζ̇ [rad/s]", 12, TLDR_SVG_ANCHOR_START, 0, NULL, &err);
    tap_ok(tldr_svg_circle(cv, NAN, 1, 1, NULL, &err) == TLDR_ERR_INVALID, "non-finite circle rejected");
    FILE *tf = tmpfile();
    tap_ok(tf && tldr_svg_canvas_write(cv, tf, &err) == TLDR_OK, "canvas written to FILE*");
    if (tf) {
        rewind(tf);
        char buf[4096] = {0};
        size_t n = fread(buf, 1, sizeof buf - 1, tf);
        buf[n] = '\0';
        tap_ok(strstr(buf, "<circle") && strstr(buf, "stroke-dasharray=\"4 2\"") && strstr(buf, "ζ̇ [rad/s]") &&
                   strstr(buf, "</svg>"),
               "canvas holds circle, dashes, UTF-8 text, closing tag");
        fclose(tf);
    }
    tldr_svg_canvas_free(cv);
}

static void test_paper_cmd(const char *dir)
{
    tldr_error err;
    char outdir[4096], path[4096];
    snprintf(outdir, sizeof outdir, "%s/paper", dir); /* does not exist yet: must be created */
    FILE *out = tmpfile();
    tldr_status st = tldr_app_paper(outdir, out, &err);
    tap_ok(st == TLDR_OK, "tldr_app_paper succeeds (%s)", st == TLDR_OK ? "" : err.msg);
    char *table = NULL;
    if (out) {
        long n = ftell(out);
        rewind(out);
        table = n > 0 ? calloc((size_t)n + 1, 1) : NULL;
        if (table && fread(table, 1, (size_t)n, out) != (size_t)n) table[0] = '\0';
        fclose(out);
    }
    tap_ok(table && strstr(table, "quantity") && strstr(table, "corrected"), "table has its header");
    tap_ok(table && strstr(table, "2.2866"), "table shows the printed closed form 2.2866");
    tap_ok(table && strstr(table, "0.0112466") && strstr(table, "0.160686"), "table shows mu_min 0.0112466/0.1606869");
    tap_ok(table && strstr(table, "5.99281") && strstr(table, "15.0616"), "table shows the no-slip values");
    tap_ok(table && strstr(table, "0.0062860"), "table shows the consistent model's leverage friction 0.0062861 next to the paper's 0.012");
    tap_ok(table && count(table, "FAILS") == 1, "table reports exactly one failing check (printed mu = 0)");
    tap_ok(table && strstr(table, "0.8092223") && strstr(table, "6.607273"), "table shows the ODE travel times");
    free(table);
    const char *names[2] = {"phase_portrait.svg", "force_vs_geometry.svg"};
    for (int i = 0; i < 2; i++) {
        char *s = snprintf(path, sizeof path, "%s/%s", outdir, names[i]) < (int)sizeof path ? slurp(path) : NULL;
        tap_ok(s && strstr(s, "<svg") && strstr(s, "</svg>"), "%s written and complete", names[i]);
        tap_ok(s && strstr(s, "rad/s") && strstr(s, "ζ [rad]") && strstr(s, "stroke limit"),
               "%s has axis units and the stroke limit", names[i]);
        tap_ok(s && !strstr(s, "nan") && !strstr(s, "inf"), "%s has no nan/inf coordinates", names[i]);
        if (i == 0) tap_ok(s && count(s, "separatrix") >= 2, "phase portrait: two panels with a separatrix each");
        if (i == 1) tap_ok(s && strstr(s, "19.6°") && strstr(s, "29.2°"), "force figure marks the crossings");
        free(s);
    }
    tap_ok(!dir_has_tmp(outdir), "no temporary files left in outdir");
    tap_ok(tldr_app_paper("/dev/null/paper", NULL, &err) == TLDR_ERR_INPUT, "an outdir under a file is refused: %s",
           err.msg);
    tap_ok(tldr_app_paper(NULL, NULL, &err) == TLDR_OK, "table only (no outdir, no output) works");
    remove_dir(outdir);
}

int main(void)
{
    char tmpl[] = "/tmp/tldr-paper-test-XXXXXX";
    char *dir = mkdtemp(tmpl);
    if (!tap_ok(dir != NULL, "temporary directory created")) return tap_done();
    test_ticks();
    test_chart(dir);
    test_paper_cmd(dir);
    char path[4096];
    snprintf(path, sizeof path, "%s/chart.svg", dir);
    remove(path);
    rmdir(dir);
    return tap_done();
}
