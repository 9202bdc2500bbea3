/* Private helpers shared by svg.c (canvas) and svg_chart.c (chart). Not part of the public interface. */
#ifndef TLDR_PLOT_SVG_INTERNAL_H
#define TLDR_PLOT_SVG_INTERNAL_H

#include "plot/svg.h"

/* Appends printf-formatted raw SVG text to the canvas (grows the buffer). */
tldr_status tldr_svg_appendf(tldr_svg_canvas *c, tldr_error *err, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Appends s with XML special characters escaped. */
tldr_status tldr_svg_append_escaped(tldr_svg_canvas *c, const char *s, tldr_error *err);

/* A fresh integer id, unique within this canvas (for clip paths). */
int tldr_svg_canvas_new_id(tldr_svg_canvas *c);

#endif
