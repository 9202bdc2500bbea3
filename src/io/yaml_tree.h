/* A small in-memory tree of one YAML document, built from libyaml's event parser.
 *
 * Why a tree and not a schema-driven event walk: duplicate keys, "missing required key" and cross-key checks all
 * need to see a whole mapping, and a tree keeps the 1-based source position of every node for the error message.
 * Read by src/io's loader; src/sweep reads sweep files through it and edits and writes trees with io/yaml_doc.h. */
#ifndef TLDR_IO_YAML_TREE_H
#define TLDR_IO_YAML_TREE_H

#include <stddef.h>

#include "core/status.h"

typedef enum yt_kind { YT_SCALAR, YT_MAPPING, YT_SEQUENCE } yt_kind;

typedef struct yt_node {
    yt_kind kind;
    int line, col; /* 1-based start of the node in the source */
    /* scalars */
    char *text;    /* NUL-terminated copy; may contain an embedded NUL from a "\0" escape, see len */
    size_t len;    /* bytes in text */
    int plain;     /* 1 for an unquoted (plain) scalar, 0 for quoted or block scalars */
    int origin;    /* which document the node was read from, for trees assembled from several (yt_parse: 0) */
    /* mappings (keys and values alternate: items[2i] is a key, items[2i+1] its value) and sequences */
    struct yt_node **items;
    size_t n, cap;
} yt_node;

/* Parses text[0..len) as exactly one YAML document. On success *root is the document's top node (NULL for an empty
 * stream) and doc_line/doc_col give the document's start (1-based). On a syntax error returns TLDR_ERR_INPUT with
 * "FILE:LINE:COL: YAML syntax error: ..." (FILE = display_name). The caller frees *root with yt_free. */
tldr_status yt_parse(const char *text, size_t len, const char *display_name, yt_node **root, int *doc_line,
                     int *doc_col, tldr_error *err);

void yt_free(yt_node *node);

/* 1 for a plain scalar YAML reads as null: empty, "~", "null", "Null", "NULL". */
int yt_is_null(const yt_node *node);

#endif
