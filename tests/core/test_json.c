/* core/json: escaping and shortest round-trip numbers. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/json.h"
#include "tap.h"

static int round_trips(double v)
{
    char buf[40];
    tldr_json_format_number(v, buf, sizeof buf);
    return strtod(buf, NULL) == v;
}

int main(void)
{
    char buf[40];
    tap_ok(strcmp(tldr_json_format_number(0.1, buf, sizeof buf), "0.1") == 0, "0.1 prints as 0.1 (got %s)", buf);
    tap_ok(strcmp(tldr_json_format_number(1.0 / 3.0, buf, sizeof buf), "0.3333333333333333") == 0,
           "1/3 needs 16 digits (got %s)", buf);
    tap_ok(strcmp(tldr_json_format_number(NAN, buf, sizeof buf), "null") == 0, "NaN is null");
    tap_ok(strcmp(tldr_json_format_number(-INFINITY, buf, sizeof buf), "null") == 0, "-inf is null");
    int all = 1;
    unsigned long long s = 0x9E3779B97F4A7C15ull;
    for (int i = 0; i < 10000; i++) {
        s ^= s << 13, s ^= s >> 7, s ^= s << 17;
        double v;
        memcpy(&v, &s, sizeof v);
        if (isfinite(v)) all &= round_trips(v);
    }
    tap_ok(all, "10000 random doubles read back exactly");
    FILE *f = tmpfile();
    tldr_json_string(f, "a\"b\\c\n\x01");
    rewind(f);
    char out[64] = {0};
    size_t n = fread(out, 1, sizeof out - 1, f);
    fclose(f);
    tap_ok(n > 0 && strcmp(out, "\"a\\\"b\\\\c\\u000a\\u0001\"") == 0, "string escaping (got %s)", out);
    return tap_done();
}
