/* plot/svg.c — placeholder: to be written (owned by paper-work). */
