/* The generated headers as firmware sees them: each compiles as a translation unit on its own (host C compiler,
 * C99, -pedantic, -Werror); two schedules link into one program whose players give exactly the in-memory table's
 * setpoints; and, with Debian's gcc-arm-none-eabi, player + table compile for a Cortex-M4 (freestanding, no
 * library calls but libgcc's) and the object's text + rodata is reported. Without the cross compiler those checks
 * are skipped visibly.
 * Usage: test_export_compile HOST_CC FIRMWARE_INCLUDE_DIR OBSTACLE_SCHEDULE_CSV [ARM_CC] */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "export/export.h"
#include "sources.h"
#include "tap.h"

static void tap_skip(const char *why)
{
    tap_g_state.count++;
    printf("ok %d # SKIP %s\n", tap_g_state.count, why);
    fflush(stdout);
}

static char dir[] = "/tmp/tldr_export_compile_XXXXXX";

/* Runs a shell command with its output in dir/log; on failure the log goes to the TAP diagnostics. */
static int run(const char *cmd)
{
    char full[8192], log[512];
    snprintf(log, sizeof log, "%s/log", dir);
    snprintf(full, sizeof full, "( %s ) > %s 2>&1", cmd, log);
    int rc = system(full);
    if (rc != 0) {
        tap_diag("command failed (%d): %s", rc, cmd);
        FILE *f = fopen(log, "r");
        char line[512];
        for (int i = 0; f && i < 30 && fgets(line, sizeof line, f); i++) {
            line[strcspn(line, "\n")] = '\0';
            tap_diag("  %s", line);
        }
        if (f) fclose(f);
    }
    return rc == 0;
}

static int write_text(const char *name, const char *text)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "w");
    if (!f) return 0;
    fputs(text, f);
    return fclose(f) == 0;
}

static int write_header(const tldr_export_table *t)
{
    char path[512];
    snprintf(path, sizeof path, "%s/schedule_%s.h", dir, tldr_export_table_identifier(t));
    FILE *f = fopen(path, "w");
    if (!f) return 0;
    tldr_status st = tldr_export_write_header(t, f, NULL);
    return (fclose(f) == 0) & (st == TLDR_OK);
}

#define NTIMES 64

/* The two schedules played at the same times by a host program built from the headers, against the tables in
 * memory. */
static void test_host_program(const char *cc, const char *inc, const tldr_export_table *a, const tldr_export_table *b)
{
    const tldr_export_table *tab[2] = {a, b};
    uint32_t times[NTIMES];
    const uint32_t span = tldr_export_table_player(b)->duration_us + 10000;
    for (int i = 0; i < NTIMES; i++) times[i] = (uint32_t)(((uint64_t)i * 7919u * 104729u) % span);
    char src[16384];
    int k = snprintf(src, sizeof src,
                     "#include <stdio.h>\n#include \"schedule_%s.h\"\n#include \"schedule_%s.h\"\n"
                     "static const uint32_t times[%d] = {",
                     tldr_export_table_identifier(a), tldr_export_table_identifier(b), NTIMES);
    for (int i = 0; i < NTIMES; i++) k += snprintf(src + k, sizeof src - (size_t)k, "%s%u", i ? ", " : "", times[i]);
    snprintf(src + k, sizeof src - (size_t)k,
             "};\n"
             "static int play(const tldr_player_table *t) {\n"
             "    tldr_player p; tldr_player_output o; unsigned i, r;\n"
             "    if (tldr_player_init(&p, t) != TLDR_PLAYER_OK) return 1;\n"
             "    for (i = 0; i < %d; i++) {\n"
             "        tldr_player_step(&p, times[i], &o);\n"
             "        printf(\"%%u %%u %%ld %%u %%u\", (unsigned)times[i], (unsigned)o.phase, (long)o.theta_urad,\n"
             "               (unsigned)o.contact, (unsigned)o.end);\n"
             "        for (r = 0; r < t->rods; r++)\n"
             "            printf(\" %%ld %%ld %%ld\", (long)o.l_um[r], (long)o.v_umps[r], (long)o.f_mN[r]);\n"
             "        printf(\"\\n\");\n"
             "    }\n"
             "    return 0;\n"
             "}\n"
             "int main(void) { return play(&%s_table) || play(&%s_table); }\n",
             NTIMES, tldr_export_table_identifier(a), tldr_export_table_identifier(b));
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "cd %s && %s -std=c99 -Wall -Wextra -Werror -pedantic -I%s -o replay replay.c", dir, cc,
             inc);
    if (!tap_ok(write_text("replay.c", src) && run(cmd),
                "host: both schedules link into one program (prefixed names do not collide)"))
        return;
    snprintf(cmd, sizeof cmd, "%s/replay > %s/replay.out", dir, dir);
    int ran = system(cmd) == 0;
    snprintf(cmd, sizeof cmd, "%s/replay.out", dir);
    FILE *f = fopen(cmd, "r");
    int lines = 0, same = ran && f;
    for (int s = 0; s < 2 && same; s++) {
        tldr_player p;
        same &= tldr_player_init(&p, tldr_export_table_player(tab[s])) == TLDR_PLAYER_OK;
        for (int i = 0; i < NTIMES && same; i++) {
            tldr_player_output o;
            if (tldr_player_step(&p, times[i], &o) != TLDR_PLAYER_OK) {
                same = 0;
                break;
            }
            unsigned u, ph, c, e;
            long th, l, v, fo;
            same &= fscanf(f, "%u %u %ld %u %u", &u, &ph, &th, &c, &e) == 5 && u == times[i] && ph == o.phase &&
                    th == o.theta_urad && c == o.contact && e == o.end;
            for (uint32_t r = 0; r < tldr_export_table_player(tab[s])->rods && same; r++)
                same &= fscanf(f, "%ld %ld %ld", &l, &v, &fo) == 3 && l == o.l_um[r] && v == o.v_umps[r] &&
                        fo == o.f_mN[r];
            lines += same;
        }
    }
    if (f) fclose(f);
    tap_ok(same && lines == 2 * NTIMES,
           "host: the compiled headers play exactly the in-memory tables' setpoints (%d of %d times)", lines,
           2 * NTIMES);
}

/* Sum of the .text* and .rodata* sections of an object, from `size -A`. */
static int sections(const char *size_tool, const char *obj, long *text, long *rodata)
{
    char cmd[1024], path[512], line[256];
    snprintf(cmd, sizeof cmd, "%s -A %s > %s/size.out", size_tool, obj, dir);
    if (!run(cmd)) return 0;
    snprintf(path, sizeof path, "%s/size.out", dir);
    FILE *f = fopen(path, "r");
    *text = *rodata = 0;
    while (f && fgets(line, sizeof line, f)) {
        char name[128];
        long sz;
        if (sscanf(line, "%127s %ld", name, &sz) != 2) continue;
        if (strncmp(name, ".text", 5) == 0) *text += sz;
        if (strncmp(name, ".rodata", 7) == 0) *rodata += sz;
    }
    if (f) fclose(f);
    return 1;
}

static void test_cortex_m4(const char *arm_cc, const char *inc, const tldr_export_table *t)
{
    char cmd[4096], found[512] = "";
    snprintf(cmd, sizeof cmd, "command -v %s > %s/which.out 2>/dev/null", arm_cc, dir);
    if (system(cmd) == 0) {
        snprintf(cmd, sizeof cmd, "%s/which.out", dir);
        FILE *f = fopen(cmd, "r");
        if (f && fgets(found, sizeof found, f)) found[strcspn(found, "\n")] = '\0';
        if (f) fclose(f);
    }
    if (!found[0]) {
        tap_diag("%s not found: install gcc-arm-none-eabi (.ci/run does) to build the firmware objects", arm_cc);
        tap_skip("Cortex-M4: schedule header compiles (no cross compiler)");
        tap_skip("Cortex-M4: no library calls but libgcc's (no cross compiler)");
        tap_skip("Cortex-M4: object size reported (no cross compiler)");
        return;
    }
    /* the tools next to the compiler: arm-none-eabi-gcc -> arm-none-eabi-size, -nm */
    char size_tool[600], nm_tool[600];
    snprintf(size_tool, sizeof size_tool, "%s", found);
    char *dash = strrchr(size_tool, '-');
    if (dash) strcpy(dash + 1, "size");
    snprintf(nm_tool, sizeof nm_tool, "%s", found);
    dash = strrchr(nm_tool, '-');
    if (dash) strcpy(dash + 1, "nm");

    char fw[1024];
    snprintf(fw, sizeof fw,
             "/* A rod controller's use of the table: init once, step in the control interrupt. */\n"
             "#include \"schedule_%s.h\"\n"
             "static tldr_player player;\n"
             "int fw_start(void) { return (int)tldr_player_init(&player, &%s_table); }\n"
             "int fw_tick(uint32_t t_us, tldr_player_output *out)\n"
             "{ return (int)tldr_player_step(&player, t_us, out); }\n",
             tldr_export_table_identifier(t), tldr_export_table_identifier(t));
    const char *player_only =
        "/* The player alone, for its code size. */\n"
        "#include \"tldr_player.h\"\n"
        "static tldr_player player;\n"
        "int fw_start(const tldr_player_table *t) { return (int)tldr_player_init(&player, t); }\n"
        "int fw_tick(uint32_t t_us, tldr_player_output *out) { return (int)tldr_player_step(&player, t_us, out); }\n";
    const char *flags = "-mcpu=cortex-m4 -mthumb -Os -ffreestanding -nostdlib -std=c99 -Wall -Wextra -Werror -pedantic";
    snprintf(cmd, sizeof cmd, "cd %s && %s %s -I%s -c fw.c -o fw.o && %s %s -I%s -c player.c -o player.o", dir,
             found, flags, inc, found, flags, inc);
    if (!tap_ok(write_text("fw.c", fw) && write_text("player.c", player_only) && run(cmd),
                "Cortex-M4: player + schedule_%s.h compile (%s)", tldr_export_table_identifier(t), flags))
        return;
    snprintf(cmd, sizeof cmd, "%s -u %s/fw.o > %s/undef.out", nm_tool, dir, dir);
    int libgcc_only = run(cmd);
    snprintf(cmd, sizeof cmd, "%s/undef.out", dir);
    FILE *f = fopen(cmd, "r");
    char line[256], undef[512] = "";
    while (f && fgets(line, sizeof line, f)) {
        char kind[8], name[128];
        if (sscanf(line, "%7s %127s", kind, name) != 2) continue;
        strncat(undef, name, sizeof undef - strlen(undef) - 2);
        strcat(undef, " ");
        libgcc_only &= strncmp(name, "__aeabi_", 8) == 0; /* integer division helpers of libgcc */
    }
    if (f) fclose(f);
    tap_ok(libgcc_only, "Cortex-M4: no libc or libm calls, only libgcc's: %s", undef[0] ? undef : "none");
    long text, rodata, ptext, prodata;
    char obj[600], pobj[600];
    snprintf(obj, sizeof obj, "%s/fw.o", dir);
    snprintf(pobj, sizeof pobj, "%s/player.o", dir);
    const tldr_export_budget *b = tldr_export_table_budget(t);
    if (sections(size_tool, obj, &text, &rodata) && sections(size_tool, pobj, &ptext, &prodata)) {
        tap_diag("Cortex-M4 object (player + %s table, %d samples x %d rods, %d events): text %ld + rodata %ld = "
                 "%ld bytes; the player alone: text %ld + rodata %ld bytes",
                 tldr_export_table_identifier(t), b->samples, b->rods, b->events, text, rodata, text + rodata, ptext,
                 prodata);
        tap_ok(rodata >= (long)b->payload_bytes && text > 0,
               "Cortex-M4: object size text %ld + rodata %ld bytes (the table's payload is %zu bytes)", text, rodata,
               b->payload_bytes);
    } else {
        tap_ok(0, "Cortex-M4: object size from %s", size_tool);
    }
}

int main(int argc, char **argv)
{
    if (argc < 4) {
        tap_ok(0, "usage: test_export_compile HOST_CC FIRMWARE_INCLUDE_DIR OBSTACLE_SCHEDULE_CSV [ARM_CC]");
        return tap_done();
    }
    const char *cc = argv[1], *inc = argv[2], *csv = argv[3], *arm_cc = argc > 4 ? argv[4] : "arm-none-eabi-gcc";
    if (!tap_ok(mkdtemp(dir) != NULL, "a temporary folder")) return tap_done();
    tldr_export_source s10, obs;
    tldr_export_settings set;
    tldr_export_table *a = NULL, *b = NULL;
    plan_csv *plan = NULL;
    tldr_error err = {0};
    smooth10_source(&s10);
    tldr_export_settings_default(&set);
    int built = tldr_export_build(&a, &s10, &set, &err) == TLDR_OK &&
                plan_csv_load(csv, &plan, &obs, &err) == TLDR_OK && tldr_export_build(&b, &obs, &set, &err) == TLDR_OK;
    if (tap_ok(built && write_header(a) && write_header(b), "smooth10 and obstacle exported at the defaults %s",
               built ? "" : err.msg)) {
        char cmd[4096];
        const char *names[2] = {tldr_export_table_identifier(a), tldr_export_table_identifier(b)};
        for (int i = 0; i < 2; i++) {
            char tu[256];
            snprintf(tu, sizeof tu, "#include \"schedule_%s.h\"\n", names[i]);
            snprintf(cmd, sizeof cmd,
                     "cd %s && %s -std=c99 -Wall -Wextra -Werror -pedantic -I%s -c only_%s.c -o only_%s.o", dir, cc,
                     inc, names[i], names[i]);
            char file[128];
            snprintf(file, sizeof file, "only_%s.c", names[i]);
            tap_ok(write_text(file, tu) && run(cmd),
                   "host: schedule_%s.h compiles as a translation unit on its own (C99, -pedantic, -Werror)", names[i]);
        }
        test_host_program(cc, inc, a, b);
        test_cortex_m4(arm_cc, inc, b);
    }
    tldr_export_table_free(a);
    tldr_export_table_free(b);
    plan_csv_free(plan);
    char cmd[512];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    if (system(cmd) != 0) tap_diag("could not remove %s", dir);
    return tap_done();
}
