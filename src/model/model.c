#include "model/model.h"

#include <string.h>

void tldr_model_destroy(tldr_model *m)
{
    if (!m) return;
    if (m->ops && m->ops->free_data) m->ops->free_data(m);
    memset(m, 0, sizeof *m);
}

int tldr_model_find(const tldr_model *m, tldr_var_kind kind, const char *name)
{
    int n = kind == TLDR_VAR_STATE ? m->nx : kind == TLDR_VAR_CONTROL ? m->nu : m->nc;
    for (int i = 0; i < n; i++)
        if (strcmp(m->ops->var_info(m, kind, i).name, name) == 0) return i;
    return -1;
}

void tldr_model_dense_jac_mask(const tldr_model *m, unsigned char *mask)
{
    memset(mask, 1, (size_t)tldr_model_ny(m) * (size_t)tldr_model_nz(m));
}

void tldr_model_dense_hess_mask(const tldr_model *m, unsigned char *mask)
{
    memset(mask, 1, (size_t)tldr_model_nz(m) * (size_t)tldr_model_nz(m));
}
