/* io/yaml_doc.h: the tree writer reads back to the same tree (every shipped problem, awkward strings), a written
 * problem loads to the same problem, key paths are set and refused as documented, and each output line knows the
 * node it came from. Usage: test_yaml_emit PROBLEMS_DIR */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/problem.h"
#include "io/yaml_doc.h"
#include "tap.h"

static int same_tree(const yt_node *a, const yt_node *b)
{
    if (!a || !b) return a == b;
    if (a->kind != b->kind || a->n != b->n) return 0;
    if (a->kind == YT_SCALAR)
        return a->len == b->len && memcmp(a->text, b->text, a->len) == 0 && a->plain == b->plain;
    for (size_t i = 0; i < a->n; i++)
        if (!same_tree(a->items[i], b->items[i])) return 0;
    return 1;
}

static yt_node *parse(const char *text, const char *name)
{
    yt_node *root = NULL;
    int l, c;
    tldr_error err = {0};
    if (yt_parse(text, strlen(text), name, &root, &l, &c, &err) != TLDR_OK) {
        tap_diag("%s", err.msg);
        return NULL;
    }
    return root;
}

/* Parse, write, parse again: the same tree; the written text loads to the same problem (printed alike). */
static void round_trip_file(const char *dir, const char *file)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, file);
    char *text = NULL;
    size_t len = 0;
    tldr_error err = {0};
    if (!tap_ok(tldr_text_file_read(path, "problem file", &text, &len, &err) == TLDR_OK, "%s: read", file)) return;
    yt_node *a = parse(text, path);
    char *out = NULL;
    size_t out_len = 0;
    tldr_status st = yt_emit(a, "a comment\nover two lines", &out, &out_len, NULL, NULL, &err);
    yt_node *b = st == TLDR_OK ? parse(out, "emitted") : NULL;
    tap_ok(a && b && same_tree(a, b), "%s: written and read back, the same tree", file);
    tldr_problem *p = malloc(sizeof *p), *q = malloc(sizeof *q);
    tldr_status s1 = tldr_problem_parse_string(text, "original", p, &err);
    tldr_status s2 = tldr_problem_parse_string(out ? out : "", "emitted", q, &err);
    char *pa = NULL, *pb = NULL;
    size_t na = 0, nb = 0;
    if (s1 == TLDR_OK && s2 == TLDR_OK) {
        FILE *fa = open_memstream(&pa, &na), *fb = open_memstream(&pb, &nb);
        tldr_problem_print(fa, p);
        tldr_problem_print(fb, q);
        fclose(fa);
        fclose(fb);
    }
    tap_ok(s1 == TLDR_OK && s2 == TLDR_OK && pa && pb && strcmp(pa, pb) == 0,
           "%s: the written text loads to the same problem", file);
    free(pa);
    free(pb);
    free(p);
    free(q);
    free(out);
    yt_free(a);
    yt_free(b);
    free(text);
}

static void awkward_strings(void)
{
    const char *text = "a: \"quote \\\" backslash \\\\ tab \\t nl \\n nul \\0 bell \\x07 ok\"\n"
                       "b: 'single ''quoted'''\n"
                       "c: |\n  block\n  scalar\n"
                       "d: [1, \"two, three\", four]\n"
                       "e: [x, y]\n"
                       "f: {}\n"
                       "g: []\n"
                       "h:\n"
                       "i:\n  - k: 1\n    l: [2]\n  - - nested\n    - list\n"
                       "j: plain, with a comma\n"
                       "\"quoted key\": 1\n"
                       "k: héllo wörld\n";
    yt_node *a = parse(text, "awkward");
    char *out = NULL;
    size_t len = 0;
    tldr_error err = {0};
    tldr_status st = yt_emit(a, NULL, &out, &len, NULL, NULL, &err);
    yt_node *b = st == TLDR_OK ? parse(out, "emitted") : NULL;
    if (!tap_ok(a && b && same_tree(a, b), "quotes, escapes, NUL, block scalars, flow and nested lists, empty "
                                           "containers, null, quoted keys and UTF-8 read back the same"))
        tap_diag("emitted:\n%s", out ? out : "(none)");
    tap_ok(out && strstr(out, "e: [x, y]\n") != NULL, "a list of plain scalars is written in flow style");
    tap_ok(out && strstr(out, "j: plain, with a comma\n") != NULL, "a plain scalar is written as it was read");
    free(out);
    yt_free(a);
    yt_free(b);
}

static void set_paths(void)
{
    yt_node *root = parse("robot:\n  radius: 0.4\n  rods:\ntask: {type: roll}\nlist: [1]\n", "set");
    tldr_error err = {0};
    tap_ok(yt_set_path(&root, "robot.radius", yt_new_scalar("0.5", 1, 7, 3, 1), 7, 1, &err) == TLDR_OK &&
               strcmp(yt_mapping_get(yt_mapping_get(root, "robot"), "radius")->text, "0.5") == 0,
           "an existing value is replaced");
    tap_ok(yt_set_path(&root, "robot.rods.stroke", yt_new_scalar("0.1", 1, 8, 3, 1), 8, 1, &err) == TLDR_OK &&
               strcmp(yt_mapping_get(yt_mapping_get(yt_mapping_get(root, "robot"), "rods"), "stroke")->text, "0.1") ==
                   0,
           "a null section is filled");
    tap_ok(yt_set_path(&root, "world.friction.tip", yt_new_scalar("0", 1, 9, 3, 1), 9, 1, &err) == TLDR_OK,
           "missing sections are created");
    const yt_node *world = yt_mapping_get(root, "world");
    tap_ok(world && world->line == 9 && world->col == 1 && root->items[root->n - 2]->line == 9 &&
               root->items[root->n - 2]->origin == 1,
           "created keys carry the position and origin asked for");
    tap_ok(yt_set_path(&root, "list.x", yt_new_scalar("1", 1, 1, 1, 1), 1, 1, &err) == TLDR_ERR_INPUT &&
               strstr(err.msg, "list is a list, not a section") != NULL,
           "a list on the way is refused: %s", err.msg);
    tap_ok(yt_set_path(&root, "robot..radius", yt_new_scalar("1", 1, 1, 1, 1), 1, 1, &err) == TLDR_ERR_INPUT,
           "an empty key is refused: %s", err.msg);
    yt_node *empty = NULL;
    tap_ok(yt_set_path(&empty, "a.b", yt_new_scalar("1", 1, 1, 1, 1), 1, 1, &err) == TLDR_OK && empty &&
               empty->kind == YT_MAPPING,
           "an empty document becomes a mapping");
    yt_free(empty);

    char *out = NULL;
    size_t len = 0;
    yt_line_origin *lines = NULL;
    int nlines = 0;
    tldr_status st = yt_emit(root, "head", &out, &len, &lines, &nlines, &err);
    /* line 1 is the comment; "robot:" 2, "  radius: 0.5" 3 */
    const yt_node *v = st == TLDR_OK ? yt_origin_at(lines, nlines, 3, 11) : NULL;
    const yt_node *k = st == TLDR_OK ? yt_origin_at(lines, nlines, 3, 3) : NULL;
    tap_ok(v && strcmp(v->text, "0.5") == 0 && v->line == 7 && k && strcmp(k->text, "radius") == 0,
           "a position in the output names its value node (at or after the value) and its key (before)");
    tap_ok(st == TLDR_OK && yt_origin_at(lines, nlines, 1, 1) == NULL && yt_origin_at(lines, nlines, nlines + 1, 1) ==
                                                                            NULL,
           "comment lines and lines past the end have no origin");
    free(lines);
    free(out);
    yt_free(root);

    double x;
    long n;
    yt_node *num = yt_new_scalar("010", 1, 1, 1, 0), *q = yt_new_scalar("1.5", 0, 1, 1, 0);
    tap_ok(yt_read_integer(num, &n) != NULL && yt_read_number(q, &x) != NULL,
           "strict scalars: a leading zero and a quoted number are refused");
    yt_free(num);
    yt_free(q);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        tap_ok(0, "usage: test_yaml_emit PROBLEMS_DIR");
        return tap_done();
    }
    DIR *d = opendir(argv[1]);
    int files = 0;
    for (struct dirent *e; d && (e = readdir(d));) {
        const size_t n = strlen(e->d_name);
        if (n > 5 && strcmp(e->d_name + n - 5, ".yaml") == 0 && strncmp(e->d_name, "sweep", 5) != 0) {
            round_trip_file(argv[1], e->d_name);
            files++;
        }
    }
    if (d) closedir(d);
    tap_ok(files >= 5, "round-tripped %d shipped problems", files);
    awkward_strings();
    set_paths();
    return tap_done();
}
