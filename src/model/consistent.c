/* consistent.c — placeholder: to be written (owned by consistent-model-work). */
