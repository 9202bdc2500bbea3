/* YAML trees (io/yaml_tree.h) for the layers above io: reading a file, the problem files' strict scalars, building
 * and editing trees, and writing a tree back as YAML that yt_parse reads to the same tree.
 *
 * Why: a design sweep (src/sweep) makes each point's problem file by setting key paths in the base problem's tree
 * and writing it out, so that every point is an ordinary problem file that `tldropt solve` loads. The writer
 * records where every line of its output came from, so a loader message about a point can be traced back to the
 * file and line that set the value. */
#ifndef TLDR_IO_YAML_DOC_H
#define TLDR_IO_YAML_DOC_H

#include <stddef.h>

#include "core/status.h"
#include "io/yaml_tree.h"

/* The largest file read (a problem file's limit): anything bigger is the wrong file. */
#define TLDR_TEXT_FILE_MAX_BYTES (16u << 20)

/* Reads a whole regular file into a NUL-terminated buffer (*text, freed by the caller; *len bytes without the NUL).
 * A fifo, device or socket is refused with TLDR_ERR_INPUT, as is a file over TLDR_TEXT_FILE_MAX_BYTES; a file that
 * cannot be opened or read is TLDR_ERR_IO. `what` names the file in messages ("sweep file"). */
tldr_status tldr_text_file_read(const char *path, const char *what, char **text, size_t *len, tldr_error *err);

/* The problem files' strict scalar readers (decimal numbers only: no hex, no nan/inf, no leading zeros) for a plain
 * scalar node. Return NULL on success, else why the node is not one ("not a decimal number", "a list", "quoted:
 * remove the quotes", ...). */
const char *yt_read_number(const yt_node *n, double *out);
const char *yt_read_integer(const yt_node *n, long *out);

/* New nodes at a source position, tagged with `origin`; NULL when out of memory. text is copied. */
yt_node *yt_new_scalar(const char *text, int plain, int line, int col, int origin);
yt_node *yt_new_mapping(int line, int col, int origin);

/* A deep copy of n; origin >= 0 retags every copied node, origin < 0 keeps the tags. NULL when out of memory. */
yt_node *yt_copy(const yt_node *n, int origin);

/* The value of the plain key `key` in mapping map; NULL when map is not a mapping or lacks it. */
yt_node *yt_mapping_get(const yt_node *map, const char *key);

/* Sets the dot-separated key path (`robot.rods.stroke`) in the tree *root to value, taking ownership of value (freed
 * on failure). Keys and sections on the way that are missing are created (at line:col, with value's origin: the
 * place that asked for them), an existing value is replaced, and an absent or null *root becomes a mapping.
 * TLDR_ERR_INPUT, message without a position ("robot.rods is a value, not a section"), when a key on the way holds a
 * scalar or a list, or the path has an empty component; TLDR_ERR_NOMEM. */
tldr_status yt_set_path(yt_node **root, const char *path, yt_node *value, int line, int col, tldr_error *err);

/* Where one output line of yt_emit came from: the key node of its "key: value" pair (NULL for a list item), the
 * value node, and the 1-based column at which the value starts in the output. */
typedef struct yt_line_origin {
    const yt_node *key, *value;
    int value_col;
} yt_line_origin;

/* Writes root as block-style YAML (two-space indents; lists of plain scalars in flow style, [a, b]) that yt_parse
 * reads back to the same tree: the same kinds, texts and plain flags (non-plain scalars come back double-quoted).
 * `comment` (may be NULL) becomes leading "# " lines. *text is NUL-terminated, freed by the caller; with lines
 * non-NULL, *lines (freed by the caller) gets *nlines entries, one per output line, line i at index i - 1. */
tldr_status yt_emit(const yt_node *root, const char *comment, char **text, size_t *len, yt_line_origin **lines,
                    int *nlines, tldr_error *err);

/* The node behind position line:col (1-based) of yt_emit's output: the value when col is at or after the value's
 * column, else the key; NULL for a line without one (comments) or out of range. */
const yt_node *yt_origin_at(const yt_line_origin *lines, int nlines, int line, int col);

#endif
