#!/usr/bin/env python3
"""Generates the derivative kernels of the consistent planar rigid-body model (docs/model-consistent.md).

    python3 tools/gen_consistent.py            # writes src/model/consistent_gen.{h,c}, consistent_implicit_gen.{h,c}
    python3 tools/gen_consistent.py --check    # also re-derives docs/model.md §4 rows and prints the residuals

The equations of motion come from the Lagrangian (sympy), never from a hand-typed formula. Everything is additive
over rods, so each mode is split into three kernels whose sizes do not depend on K (K is a run-time parameter):

  sums(P, alpha, v)  per-rod contributions s_k to the aggregate sums S_k = sum_i s_k(rod i); v = (g, zl)
  rodout(P, alpha, w) per-rod outputs (f rows l_dot, l_ddot and the rod's path outputs);     w = (g, zl, S)
  globout(P, w)       global outputs (theta_dot, theta_ddot, [x_dot, x_ddot], N_s, energy ...); w = (g, zl, S)

g = global variables of the kernel (theta, theta_dot [, x, x_dot, T_s]), zl = the rod's (l, l_dot, l_ddot,
lambda, T). Each kernel returns values, the gradient and the full Hessian w.r.t. its own inputs; the C engine
(src/model/consistent.c) composes them with the chain rule. Structural sparsity patterns are emitted too.

The implicit form (src/model/consistent_implicit.c) makes theta_ddot (and x_ddot) controls and the theta-row
(x-row) residual an output. Then every output is b(g) + sum_i t(g, zl_i) and there are no aggregate sums: per mode
two kernels, rod(P, alpha, v) with v = (g, zl) (the rod's own outputs, then its terms t of every global output) and
glob(P, g) (the body terms b), each as values, values + gradient, and weighted Hessian sum_o W_o d2y_o. They go to
src/model/consistent_implicit_gen.{h,c}; g = (theta, theta_dot, theta_ddot [, x, x_dot, x_ddot, T_s]).

The generated C needs no Python at build time; after changing the physics run scripts/regen (both generators,
fixed hash seed) and commit its output; CI runs `scripts/regen --check`.
"""
import argparse
import os
import sys

import sympy as sp
from sympy.printing.c import C99CodePrinter

# ---------------------------------------------------------------- parameters (order = the C array P[])
PNAMES = ['r', 'M', 'I0', 'g', 'm_r', 'rho0', 'mu_s', 'mu_t', 'mu_E', 'x_e', 'h', 'c_r', 'omega_eps', 'x0',
          'phiE', 'm_tot']
PS = sp.symbols(PNAMES, real=True)
r, Mb, I0, grav, mr, rho0, mus, mut, muE, xe, hstep, cr, weps, x0, phiE, mtot = PS
alpha = sp.Symbol('alpha', real=True)

# ---------------------------------------------------------------- variables
th, thd, thdd = sp.symbols('theta theta_d theta_dd', real=True)
X, Xd, Xdd = sp.symbols('X X_d X_dd', real=True)
l, ld, a = sp.symbols('l l_d a', real=True)            # a = l_ddot (a control)
lam, Tt, Ts = sp.symbols('lam T T_s', real=True)        # tip normal, tip tangential, sphere tangential


def ddt(expr, coords):
    """Total time derivative; coords = list of (q, qdot, qddot)."""
    out = 0
    for q, qd, qdd in coords:
        out += sp.diff(expr, q) * qd + sp.diff(expr, qd) * qdd
    return out


def lagrange_row(L, q, qd, coords):
    return ddt(sp.diff(L, qd), coords) - sp.diff(L, q)


class Mode:
    """Symbolic model of one support mode."""

    def __init__(self, name):
        self.name = name
        slip = name == 'S'
        self.slip = slip
        # centre C of the sphere as a function of the coordinates
        if name == 'R':
            C = sp.Matrix([x0 + r * th, r])
        elif name == 'S':
            C = sp.Matrix([X, r])
        else:  # E: pivot on the edge (x_e, h); phi = phiE - theta
            phi = phiE - th
            C = sp.Matrix([xe - r * sp.sin(phi), hstep + r * sp.cos(phi)])
            self.phi = phi
        self.C = C
        self.gcoords = [(th, thd, thdd)] + ([(X, Xd, Xdd)] if slip else [])
        self.acc = [thdd] + ([Xdd] if slip else [])
        self.coords = self.gcoords + [(l, ld, a)]
        self.gvars = [th, thd] + ([X, Xd, Ts] if slip else [])
        self.lvars = [l, ld, a, lam, Tt]

        zeta = th + alpha
        self.zeta = zeta
        u = sp.Matrix([-sp.sin(zeta), -sp.cos(zeta)])
        rho = rho0 + l
        p = C + rho * u                        # rod point mass
        Ptip = C + (r + l) * u                 # rod tip
        self.p, self.Ptip = p, Ptip
        pd = sp.Matrix([ddt(e, self.coords) for e in p])
        Cd = sp.Matrix([ddt(e, self.gcoords) for e in C])
        pdd = sp.Matrix([ddt(e, self.coords) for e in pd])
        Cdd = sp.Matrix([ddt(e, self.gcoords) for e in Cd])
        self.pd, self.pdd, self.Cd, self.Cdd = pd, pdd, Cd, Cdd
        f = sp.Matrix([Tt, lam])               # tip force on the robot (tangential = x, normal = y)

        # rod Lagrangian and body Lagrangian
        KEi = sp.Rational(1, 2) * mr * (pd.T * pd)[0]
        PEi = mr * grav * p[1]
        Li = KEi - PEi
        KE0 = sp.Rational(1, 2) * I0 * thd**2 + sp.Rational(1, 2) * Mb * (Cd.T * Cd)[0]
        PE0 = Mb * grav * C[1]
        L0 = KE0 - PE0
        self.KEi, self.PEi, self.KE0, self.PE0 = KEi, PEi, KE0, PE0

        # EOM residuals "row = 0" per coordinate: d/dt dL/dqd - dL/dq - Q
        def Q(q):
            return (f.T * Ptip.diff(q))[0]
        self.rod_rows = [sp.expand(lagrange_row(Li, q, qd, self.coords) - Q(q)) for q, qd, _ in self.gcoords]
        self.body_rows = [sp.expand(lagrange_row(L0, q, qd, self.gcoords)) for q, qd, _ in self.gcoords]
        if slip:   # sphere contact point (x - r theta, 0): Q_theta = -r T_s, Q_x = T_s
            self.body_rows[0] += r * Ts
            self.body_rows[1] -= Ts
        # actuator force from the l-row: d/dt dL/dld - dL/dl - Q_l = F
        self.F = sp.expand(lagrange_row(Li, l, ld, self.coords) - Q(l))
        # Newton on the whole robot: support reaction = sum m a - m g_vec - sum f
        self.rod_newton = [mr * pdd[0] - Tt, mr * (pdd[1] + grav) - lam]
        self.body_newton = [Mb * Cdd[0], Mb * (Cdd[1] + grav)]
        self.tip_vx = ddt(Ptip[0], self.coords)
        self.tip_vy = ddt(Ptip[1], self.coords)
        self.build()

    # split a per-rod expression that is linear in the accelerations into sum symbols
    def add_linear(self, expr, label):
        expr = sp.expand(expr)
        parts = [sp.diff(expr, A) for A in self.acc]
        rest = sp.expand(expr.subs({A: 0 for A in self.acc}))
        total = 0
        for A, c in zip(self.acc + [1], parts + [rest]):
            c = sp.simplify(c) if c != 0 else c
            if c == 0:
                continue
            # identical per-rod terms share one sum (e.g. the x-row of mode S is the Newton x residual)
            for k, old in enumerate(self.sum_exprs):
                if sp.expand(old - c) == 0:
                    sym = sp.Symbol('S%d' % k, real=True)
                    break
            else:
                sym = sp.Symbol('S%d' % len(self.sum_exprs), real=True)
                self.sum_exprs.append(c)
                self.sum_labels.append('%s[%s]' % (label, A))
            total += sym * A
        return total

    def build(self):
        self.sum_exprs, self.sum_labels = [], []
        rows = [self.add_linear(e, 'row_' + str(q)) for e, (q, _, _) in zip(self.rod_rows, self.gcoords)]
        rows = [rw + b for rw, b in zip(rows, self.body_rows)]
        newton = [self.add_linear(e, 'newton_' + c) + b for e, c, b in zip(self.rod_newton, 'xy', self.body_newton)]
        if self.name == 'R':
            # rolling resistance torque -c_r r N_s tanh(theta_dot/omega_eps) on the theta row (moved to the lhs)
            rows[0] += cr * r * newton[1] * sp.tanh(thd / weps)
        # solve the linear system rows(acc) = 0
        n = len(self.acc)
        Amat = sp.Matrix(n, n, lambda i, j: sp.diff(rows[i], self.acc[j]))
        bvec = sp.Matrix(n, 1, lambda i, j: -rows[i].subs({A: 0 for A in self.acc}))
        if n == 1:
            sol = [bvec[0] / Amat[0, 0]]
        else:
            det = Amat[0, 0] * Amat[1, 1] - Amat[0, 1] * Amat[1, 0]
            sol = [(bvec[0] * Amat[1, 1] - Amat[0, 1] * bvec[1]) / det,
                   (Amat[0, 0] * bvec[1] - Amat[1, 0] * bvec[0]) / det]
        self.sol = dict(zip(self.acc, sol))
        sub = self.sol
        ke = self.add_linear(self.KEi, 'kinetic') + self.KE0
        pe = self.add_linear(self.PEi, 'potential') + self.PE0
        xm = self.add_linear(mr * self.p[0], 'mx') + Mb * self.C[0]
        ym = self.add_linear(mr * self.p[1], 'my') + Mb * self.C[1]
        power = self.add_linear(self.F * ld, 'power').subs(sub)
        react = [e.subs(sub) for e in newton]
        glob = [('theta_dot', 'rad/s', thd), ('theta_ddot', 'rad/s^2', sub[thdd])]
        if self.slip:
            glob += [('x_dot', 'm/s', Xd), ('x_ddot', 'm/s^2', sub[Xdd])]
        self.n_f_glob = len(glob)
        if self.name in ('R', 'S'):
            Tsv = react[0] if self.name == 'R' else Ts
            Nsv = react[1]
            glob += [('N_s', 'N', Nsv), ('T_s', 'N', Tsv),
                     ('sphere_cone_m', 'N', mus * Nsv - Tsv), ('sphere_cone_p', 'N', mus * Nsv + Tsv)]
            if self.slip:
                vs = Xd - r * thd
                glob += [('v_slip', 'm/s', vs), ('slip_power', 'W', Ts * vs)]
        else:
            nvec = sp.Matrix([-sp.sin(self.phi), sp.cos(self.phi)])
            tvec = sp.Matrix([sp.cos(self.phi), sp.sin(self.phi)])
            # the reaction equals the Newton residual (also with no sphere contact, since the edge is the support)
            Rn = react[0] * nvec[0] + react[1] * nvec[1]
            Rt = react[0] * tvec[0] + react[1] * tvec[1]
            glob += [('R_n', 'N', Rn), ('R_t', 'N', Rt),
                     ('edge_cone_m', 'N', muE * Rn - Rt), ('edge_cone_p', 'N', muE * Rn + Rt),
                     ('sphere_clear', 'm', self.C[1] - r)]
        glob += [('x_cm', 'm', xm / mtot), ('y_cm', 'm', ym / mtot), ('energy', 'J', ke + pe),
                 ('kinetic', 'J', ke), ('power', 'W', power)]
        self.glob = glob
        gap = self.Ptip[1]
        Fv = self.F.subs(sub)
        self.rod = [('ldot', 'm/s', ld), ('ldd', 'm/s^2', a),
                    ('gap', 'm', gap), ('vt', 'm/s', self.tip_vx), ('F', 'N', Fv), ('lamgap', 'N m', lam * gap),
                    ('tip_cone_m', 'N', mut * lam - Tt), ('tip_cone_p', 'N', mut * lam + Tt)]
        self.n_f_rod = 2
        self.Ssyms = [sp.Symbol('S%d' % k, real=True) for k in range(len(self.sum_exprs))]


# ---------------------------------------------------------------- C emission
class Printer(C99CodePrinter):
    def _print_Pow(self, e):
        b, x = '(%s)' % self._print(e.base), e.exp   # always parenthesise the base
        if x == 2:
            return '(%s*%s)' % (b, b)
        if x == 3:
            return '(%s*%s*%s)' % (b, b, b)
        if x == -1:
            return '(1.0/%s)' % b
        if x == -2:
            return '(1.0/(%s*%s))' % (b, b)
        if x == -3:
            return '(1.0/(%s*%s*%s))' % (b, b, b)
        if x == sp.Rational(1, 2):
            return 'sqrt%s' % b
        return super()._print_Pow(e)


PR = Printer()


def emit_function(name, args_doc, signature, inputs, outputs, with_deriv, wrt):
    """inputs: list of (symbol, C expression); outputs: list of expressions; derivatives w.r.t. the symbols `wrt`
    (nin of them) are written into dy (nout*nin) and d2y (nout*nin*nin, both triangles) when with_deriv."""
    nin = len(wrt)
    exprs, targets = [], []
    pat_d, pat_h = [], []
    for k, e in enumerate(outputs):
        exprs.append(e)
        targets.append('y[%d]' % k)
    if with_deriv:
        for k, e in enumerate(outputs):
            grads = [sp.diff(e, s) for s in wrt]
            for j, gj in enumerate(grads):
                pat_d.append(1 if gj != 0 else 0)
                if gj != 0:
                    exprs.append(gj)
                    targets.append('dy[%d]' % (k * nin + j))
            for i in range(nin):
                for j in range(nin):
                    pat_h.append(0)
            for i in range(nin):
                if grads[i] == 0:
                    continue
                for j in range(i, nin):
                    hij = sp.diff(grads[i], wrt[j])
                    if hij != 0:
                        pat_h[k * nin * nin + i * nin + j] = 1
                        pat_h[k * nin * nin + j * nin + i] = 1
                        exprs.append(hij)
                        tg = 'd2y[%d]' % (k * nin * nin + i * nin + j)
                        if i != j:
                            tg += ' = d2y[%d]' % (k * nin * nin + j * nin + i)
                        targets.append(tg)
    repl, red = sp.cse(exprs, symbols=sp.numbered_symbols('t'), optimizations='basic')
    used = set()
    for _, e in repl:
        used |= e.free_symbols
    for e in red:
        used |= e.free_symbols
    lines = ['/* %s */' % args_doc, signature, '{']
    for s, cexpr in inputs:
        if s is not None and s in used:
            lines.append('    const double %s = %s;' % (PR._print(s), cexpr))
    lines.append('    (void)P;')
    if 'alpha' in signature and alpha not in used:
        lines.append('    (void)alpha;')
    if with_deriv:
        lines.append('    memset(dy, 0, sizeof(double) * %d);' % max(1, len(outputs) * nin))
        lines.append('    memset(d2y, 0, sizeof(double) * %d);' % max(1, len(outputs) * nin * nin))
    for s, e in repl:
        lines.append('    const double %s = %s;' % (s, PR.doprint(e)))
    for tg, e in zip(targets, red):
        lines.append('    %s = %s;' % (tg, PR.doprint(e)))
    lines.append('}')
    return '\n'.join(lines) + '\n', pat_d, pat_h


def c_array(name, vals):
    body = ', '.join(str(v) for v in vals) if vals else '0'
    return 'static const unsigned char %s[%d] = {%s};\n' % (name, max(1, len(vals)), body)


def generate(modes, out_dir):
    src = []
    hdr_consts = []
    descs = []
    maxes = {'ns': 0, 'nw': 0, 'nrod': 0, 'nglob': 0, 'ng': 0}
    for md in modes:
        m = md.name
        ng, nl, nS = len(md.gvars), len(md.lvars), len(md.sum_exprs)
        nv, nw = ng + nl, ng + nl + nS
        pin = [(s, 'P[%d]' % k) for k, s in enumerate(PS)]
        vin = [(s, 'v[%d]' % k) for k, s in enumerate(md.gvars + md.lvars)]
        win = [(s, 'w[%d]' % k) for k, s in enumerate(md.gvars + md.lvars + md.Ssyms)]
        sig_s = 'static void %s(const double *P, double alpha, const double *v, double *y%s)'
        sig_o = 'static void %s(const double *P, double alpha, const double *w, double *y%s)'
        sig_g = 'static void %s(const double *P, const double *w, double *y%s)'
        d = ', double *dy, double *d2y'
        funcs = {}
        pats = {}
        for kind, sig, inputs, outs in (('sums', sig_s, vin, md.sum_exprs),
                                        ('rodout', sig_o, win, [e for _, _, e in md.rod]),
                                        ('globout', sig_g, win, [e for _, _, e in md.glob])):
            wrt = [sv for sv, _ in inputs]
            nin = len(wrt)
            fname = 'mode%s_%s' % (m, kind)
            txt, _, _ = emit_function(fname + '_val', 'mode %s %s: values' % (m, kind),
                                      sig % (fname + '_val', ''), vin_or(inputs, pin), outs, False, wrt)
            src.append(txt)
            txt, pd, ph = emit_function(fname, 'mode %s %s: values, gradient, Hessian' % (m, kind),
                                        sig % (fname, d), vin_or(inputs, pin), outs, True, wrt)
            src.append(txt)
            src.append(c_array(fname + '_dpat', pd))
            src.append(c_array(fname + '_hpat', ph))
            funcs[kind] = fname
            pats[kind] = (pd, ph)
            print('  mode %s %s: %d outputs, %d inputs, %d grad nz, %d hess nz' %
                  (m, kind, len(outs), nin, sum(pd), sum(ph)), file=sys.stderr)
        names = lambda lst: '{' + ', '.join('{"%s", "%s"}' % (n, u) for n, u, _ in lst) + '}'
        src.append('static const tldr_cgen_name mode%s_rod_names[%d] = %s;\n' % (m, len(md.rod), names(md.rod)))
        src.append('static const tldr_cgen_name mode%s_glob_names[%d] = %s;\n' % (m, len(md.glob), names(md.glob)))
        src.append('static const char *const mode%s_sum_labels[%d] = {%s};\n' %
                   (m, nS, ', '.join('"%s"' % s for s in md.sum_labels)))
        descs.append(
            'const tldr_cgen_mode tldr_cgen_mode_%s = {\n'
            '    .ng = %d, .nl = %d, .ns = %d, .n_rod = %d, .n_glob = %d, .n_f_rod = %d, .n_f_glob = %d,\n'
            '    .sums_val = mode%s_sums_val, .sums = mode%s_sums,\n'
            '    .rodout_val = mode%s_rodout_val, .rodout = mode%s_rodout,\n'
            '    .globout_val = mode%s_globout_val, .globout = mode%s_globout,\n'
            '    .sums_dpat = mode%s_sums_dpat, .sums_hpat = mode%s_sums_hpat,\n'
            '    .rodout_dpat = mode%s_rodout_dpat, .rodout_hpat = mode%s_rodout_hpat,\n'
            '    .globout_dpat = mode%s_globout_dpat, .globout_hpat = mode%s_globout_hpat,\n'
            '    .rod_names = mode%s_rod_names, .glob_names = mode%s_glob_names, .sum_labels = mode%s_sum_labels,\n'
            '};\n' % ((m, ng, nl, nS, len(md.rod), len(md.glob), md.n_f_rod, md.n_f_glob) + (m,) * 15))
        maxes['ns'] = max(maxes['ns'], nS)
        maxes['nw'] = max(maxes['nw'], nw)
        maxes['nrod'] = max(maxes['nrod'], len(md.rod))
        maxes['nglob'] = max(maxes['nglob'], len(md.glob))
        maxes['ng'] = max(maxes['ng'], ng)
    banner = '/* Generated by tools/gen_consistent.py; do not edit. Re-run the script to change the physics. */\n'
    h = [banner,
         '#ifndef TLDR_MODEL_CONSISTENT_GEN_H\n#define TLDR_MODEL_CONSISTENT_GEN_H\n\n',
         '/* Parameter array P[] layout of every kernel. */\n',
         'enum { ' + ', '.join('TLDR_CGEN_P_%s = %d' % (n.upper(), k) for k, n in enumerate(PNAMES)) +
         ', TLDR_CGEN_NP = %d };\n' % len(PNAMES),
         'enum { TLDR_CGEN_NL = 5, TLDR_CGEN_MAX_NG = %d, TLDR_CGEN_MAX_NS = %d, TLDR_CGEN_MAX_NW = %d,\n'
         '       TLDR_CGEN_MAX_NROD = %d, TLDR_CGEN_MAX_NGLOB = %d };\n\n'
         % (maxes['ng'], maxes['ns'], maxes['nw'], maxes['nrod'], maxes['nglob']),
         'typedef struct tldr_cgen_name { const char *name, *unit; } tldr_cgen_name;\n\n',
         '/* One support mode: kernel pointers, sizes and structural patterns (see tools/gen_consistent.py). */\n',
         'typedef struct tldr_cgen_mode {\n',
         '    int ng, nl, ns, n_rod, n_glob, n_f_rod, n_f_glob;\n',
         '    void (*sums_val)(const double *P, double alpha, const double *v, double *y);\n',
         '    void (*sums)(const double *P, double alpha, const double *v, double *y, double *dy, double *d2y);\n',
         '    void (*rodout_val)(const double *P, double alpha, const double *w, double *y);\n',
         '    void (*rodout)(const double *P, double alpha, const double *w, double *y, double *dy, double *d2y);\n',
         '    void (*globout_val)(const double *P, const double *w, double *y);\n',
         '    void (*globout)(const double *P, const double *w, double *y, double *dy, double *d2y);\n',
         '    const unsigned char *sums_dpat, *sums_hpat, *rodout_dpat, *rodout_hpat, *globout_dpat, *globout_hpat;\n',
         '    const tldr_cgen_name *rod_names, *glob_names;\n',
         '    const char *const *sum_labels;\n',
         '} tldr_cgen_mode;\n\n',
         'extern const tldr_cgen_mode tldr_cgen_mode_R, tldr_cgen_mode_S, tldr_cgen_mode_E;\n\n#endif\n']
    c = [banner, '#include "model/consistent_gen.h"\n\n#include <math.h>\n#include <string.h>\n\n'] + src + descs
    with open(os.path.join(out_dir, 'consistent_gen.h'), 'w') as fh:
        fh.write(''.join(h))
    with open(os.path.join(out_dir, 'consistent_gen.c'), 'w') as fh:
        fh.write(''.join(c))


def vin_or(inputs, pin):
    return pin + inputs


# ---------------------------------------------------------------- implicit form
class ImplicitTerms:
    """Outputs of the implicit form of one mode, each split into a body term b(g) and a per-rod term t(g, zl)."""
    pass


def implicit_terms(md):
    # In mode E the rod terms hide identities such as C_theta . u_i' = -r cos(phiE + alpha) (no theta): simplify
    # them there, so the symbolic patterns (= the masks) carry no entry that is zero at every point.
    simp = sp.simplify if md.name == 'E' else (lambda e: e)
    it = ImplicitTerms()
    it.name = md.name
    it.gvars = [th, thd, thdd] + ([X, Xd, Xdd, Ts] if md.slip else [])
    it.lvars = md.lvars
    rodN, bodyN = md.rod_newton, md.body_newton      # support reaction = sum rodN + bodyN (Newton on the robot)
    # f rows (theta_dot, theta_ddot [, x_dot, x_ddot]): the accelerations are now plain variables
    glob = [('theta_dot', 'rad/s', thd, 0), ('theta_ddot', 'rad/s^2', thdd, 0)]
    if md.slip:
        glob += [('x_dot', 'm/s', Xd, 0), ('x_ddot', 'm/s^2', Xdd, 0)]
    it.n_f_glob = len(glob)
    # equation-of-motion residuals (d/dt dL/dqd - dL/dq - Q), the rows the explicit form solves
    eth_b, eth_t = md.body_rows[0], md.rod_rows[0]
    if md.name == 'R':   # rolling resistance c_r r N_s tanh(theta_dot/omega_eps), N_s = sum of per-rod terms
        sgn = cr * r * sp.tanh(thd / weps)
        eth_b, eth_t = eth_b + sgn * bodyN[1], eth_t + sgn * rodN[1]
    glob += [('eom_theta', 'N m', eth_b, simp(eth_t))]
    if md.slip:
        glob += [('eom_x', 'N', md.body_rows[1], md.rod_rows[1])]
    it.n_eom = len(glob) - it.n_f_glob
    Fr = simp(md.F)
    if md.name in ('R', 'S'):
        Nb, Nt = bodyN[1], rodN[1]
        Tb, Tt_ = (bodyN[0], rodN[0]) if md.name == 'R' else (Ts, 0)
        glob += [('N_s', 'N', Nb, Nt), ('T_s', 'N', Tb, Tt_),
                 ('sphere_cone_m', 'N', mus * Nb - Tb, mus * Nt - Tt_),
                 ('sphere_cone_p', 'N', mus * Nb + Tb, mus * Nt + Tt_)]
        if md.slip:
            vs = Xd - r * thd
            glob += [('v_slip', 'm/s', vs, 0), ('slip_power', 'W', Ts * vs, 0)]
    else:
        nv_ = [-sp.sin(md.phi), sp.cos(md.phi)]
        tv_ = [sp.cos(md.phi), sp.sin(md.phi)]
        Rnb, Rnt = bodyN[0] * nv_[0] + bodyN[1] * nv_[1], simp(rodN[0] * nv_[0] + rodN[1] * nv_[1])
        Rtb, Rtt = bodyN[0] * tv_[0] + bodyN[1] * tv_[1], simp(rodN[0] * tv_[0] + rodN[1] * tv_[1])
        glob += [('R_n', 'N', Rnb, Rnt), ('R_t', 'N', Rtb, Rtt),
                 ('edge_cone_m', 'N', muE * Rnb - Rtb, muE * Rnt - Rtt),
                 ('edge_cone_p', 'N', muE * Rnb + Rtb, muE * Rnt + Rtt),
                 ('sphere_clear', 'm', md.C[1] - r, 0)]
    glob += [('x_cm', 'm', Mb * md.C[0] / mtot, mr * md.p[0] / mtot),
             ('y_cm', 'm', Mb * md.C[1] / mtot, mr * md.p[1] / mtot),
             ('energy', 'J', md.KE0 + md.PE0, simp(md.KEi + md.PEi)), ('kinetic', 'J', md.KE0, simp(md.KEi)),
             ('power', 'W', 0, Fr * ld)]
    # body terms depend on g only; simplify so that e.g. |C_dot|^2 = r^2 theta_dot^2 in mode E carries no
    # structural theta dependence (the masks are the symbolic patterns and must be tight)
    it.glob = [(n, u_, sp.simplify(b) if b != 0 else b, t) for n, u_, b, t in glob]
    gap = md.Ptip[1]
    it.rod = [('ldot', 'm/s', ld), ('ldd', 'm/s^2', a),
              ('gap', 'm', gap), ('vt', 'm/s', md.tip_vx), ('F', 'N', Fr), ('lamgap', 'N m', lam * gap),
              ('tip_cone_m', 'N', mut * lam - Tt), ('tip_cone_p', 'N', mut * lam + Tt)]
    it.n_f_rod = 2
    return it


def emit_kernel(kind, signature, doc, inputs, outputs, wrt):
    """kind 'val': y; 'jac': y and dy (nout x nin); 'hess': H = sum_o W[o] d2y_o (nin x nin, both triangles
    assigned from one expression, so H is bitwise symmetric). Returns (text, gradient pattern, Hessian pattern)."""
    nin = len(wrt)
    outputs = [sp.sympify(e) for e in outputs]
    exprs, targets, pat_d, pat_h = [], [], [], [0] * (nin * nin)
    if kind in ('val', 'jac'):
        for k, e in enumerate(outputs):
            exprs.append(e)
            targets.append('y[%d]' % k)
    grads = [[sp.diff(e, s) for s in wrt] for e in outputs]
    for k in range(len(outputs)):
        for j in range(nin):
            pat_d.append(1 if grads[k][j] != 0 else 0)
            if kind == 'jac' and grads[k][j] != 0:
                exprs.append(grads[k][j])
                targets.append('dy[%d]' % (k * nin + j))
    W = sp.symbols('W0:%d' % max(1, len(outputs)), real=True)
    for i in range(nin):
        for j in range(i, nin):
            hij = 0
            for k in range(len(outputs)):
                if grads[k][i] != 0:
                    hk = sp.diff(grads[k][i], wrt[j])
                    if hk != 0:
                        hij += W[k] * hk
            if hij != 0:
                pat_h[i * nin + j] = pat_h[j * nin + i] = 1
                if kind == 'hess':
                    exprs.append(hij)
                    tg = 'H[%d]' % (i * nin + j)
                    if i != j:
                        tg += ' = H[%d]' % (j * nin + i)
                    targets.append(tg)
    repl, red = sp.cse(exprs, symbols=sp.numbered_symbols('t'), optimizations='basic')
    used = set()
    for _, e in repl:
        used |= e.free_symbols
    for e in red:
        used |= e.free_symbols
    lines = ['/* %s */' % doc, signature, '{']
    for s, cexpr in inputs:
        if s in used:
            lines.append('    const double %s = %s;' % (PR._print(s), cexpr))
    for k, Wk in enumerate(W):
        if Wk in used:
            lines.append('    const double %s = W[%d];' % (PR._print(Wk), k))
    lines.append('    (void)P;')
    if 'alpha' in signature and alpha not in used:
        lines.append('    (void)alpha;')
    if 'gv' in signature:
        lines.append('    (void)gv;')
    if kind == 'hess':
        lines.append('    (void)W;')
    out = {'val': 'y', 'jac': 'dy', 'hess': 'H'}[kind]
    size = {'val': len(outputs), 'jac': len(outputs) * nin, 'hess': nin * nin}[kind]
    lines.append('    memset(%s, 0, sizeof(double) * %d);' % (out, max(1, size)))
    for s, e in repl:
        lines.append('    const double %s = %s;' % (s, PR.doprint(e)))
    for tg, e in zip(targets, red):
        lines.append('    %s = %s;' % (tg, PR.doprint(e)))
    lines.append('}')
    return '\n'.join(lines) + '\n', pat_d, pat_h


def generate_implicit(its, out_dir):
    src, descs = [], []
    mx = {'ng': 0, 'nrod': 0, 'nglob': 0}
    pin = [(s, 'P[%d]' % k) for k, s in enumerate(PS)]
    for it in its:
        m = it.name
        ng = len(it.gvars)
        vin = [(s, 'v[%d]' % k) for k, s in enumerate(it.gvars + it.lvars)]
        gin = [(s, 'gv[%d]' % k) for k, s in enumerate(it.gvars)]   # (g is the gravity parameter)
        rod_outs = [e for _, _, e in it.rod] + [t for _, _, _, t in it.glob]
        glob_outs = [b for _, _, b, _ in it.glob]
        for part, head, inputs, outs in (
                ('rod', 'static void %s(const double *P, double alpha, const double *v, %s)', vin, rod_outs),
                ('glob', 'static void %s(const double *P, const double *gv, %s)', gin, glob_outs)):
            wrt = [s for s, _ in inputs]
            for kind, args in (('val', 'double *y'), ('jac', 'double *y, double *dy'),
                               ('hess', 'const double *W, double *H')):
                fname = 'imp%s_%s_%s' % (m, part, kind)
                txt, pd, ph = emit_kernel(kind, head % (fname, args), 'implicit mode %s %s kernel: %s' %
                                          (m, part, {'val': 'values', 'jac': 'values and gradient',
                                                     'hess': 'weighted Hessian'}[kind]),
                                          pin + inputs, outs, wrt)
                src.append(txt)
            src.append(c_array('imp%s_%s_dpat' % (m, part), pd))
            src.append(c_array('imp%s_%s_hpat' % (m, part), ph))
            print('  implicit mode %s %s: %d outputs, %d inputs, %d grad nz, %d hess nz' %
                  (m, part, len(outs), len(wrt), sum(pd), sum(ph)), file=sys.stderr)
        names = lambda lst: '{' + ', '.join('{"%s", "%s"}' % (e[0], e[1]) for e in lst) + '}'
        src.append('static const tldr_cgen_name imp%s_rod_names[%d] = %s;\n' % (m, len(it.rod), names(it.rod)))
        src.append('static const tldr_cgen_name imp%s_glob_names[%d] = %s;\n' % (m, len(it.glob), names(it.glob)))
        descs.append(
            'const tldr_cigen_mode tldr_cigen_mode_%s = {\n'
            '    .ng = %d, .n_rod = %d, .n_glob = %d, .n_f_rod = %d, .n_f_glob = %d, .n_eom = %d,\n'
            '    .rod_val = imp%s_rod_val, .rod_jac = imp%s_rod_jac, .rod_hess = imp%s_rod_hess,\n'
            '    .glob_val = imp%s_glob_val, .glob_jac = imp%s_glob_jac, .glob_hess = imp%s_glob_hess,\n'
            '    .rod_dpat = imp%s_rod_dpat, .rod_hpat = imp%s_rod_hpat,\n'
            '    .glob_dpat = imp%s_glob_dpat, .glob_hpat = imp%s_glob_hpat,\n'
            '    .rod_names = imp%s_rod_names, .glob_names = imp%s_glob_names,\n'
            '};\n' % ((m, ng, len(it.rod), len(it.glob), it.n_f_rod, it.n_f_glob, it.n_eom) + (m,) * 12))
        mx['ng'] = max(mx['ng'], ng)
        mx['nrod'] = max(mx['nrod'], len(it.rod))
        mx['nglob'] = max(mx['nglob'], len(it.glob))
    banner = '/* Generated by tools/gen_consistent.py; do not edit. Re-run the script to change the physics. */\n'
    h = [banner,
         '#ifndef TLDR_MODEL_CONSISTENT_IMPLICIT_GEN_H\n#define TLDR_MODEL_CONSISTENT_IMPLICIT_GEN_H\n\n',
         '#include "model/consistent_gen.h" /* P[] layout (TLDR_CGEN_P_*), TLDR_CGEN_NL, tldr_cgen_name */\n\n',
         'enum { TLDR_CIGEN_MAX_NG = %d, TLDR_CIGEN_MAX_NV = %d, TLDR_CIGEN_MAX_NROD = %d, '
         'TLDR_CIGEN_MAX_NGLOB = %d };\n\n' % (mx['ng'], mx['ng'] + 5, mx['nrod'], mx['nglob']),
         '/* Implicit form of one support mode. Kernel inputs: g = (theta, theta_dot, theta_ddot\n',
         ' * [, x, x_dot, x_ddot, T_s]) (ng; array gv), v = (g, l, l_dot, l_ddot, lambda, T) (nv = ng + 5).\n',
         ' * rod_* outputs: the rod\'s n_rod outputs, then its terms of the n_glob global outputs;\n',
         ' * glob_* outputs: the body terms of the global outputs.\n',
         ' * Global outputs: n_f_glob f rows, n_eom equation-of-motion residuals, then the path outputs.\n',
         ' * dy is nout x nin row-major; H = sum_o W[o] d2y_o (nin x nin); hpat is the union over outputs. */\n',
         'typedef struct tldr_cigen_mode {\n',
         '    int ng, n_rod, n_glob, n_f_rod, n_f_glob, n_eom;\n',
         '    void (*rod_val)(const double *P, double alpha, const double *v, double *y);\n',
         '    void (*rod_jac)(const double *P, double alpha, const double *v, double *y, double *dy);\n',
         '    void (*rod_hess)(const double *P, double alpha, const double *v, const double *W, double *H);\n',
         '    void (*glob_val)(const double *P, const double *gv, double *y);\n',
         '    void (*glob_jac)(const double *P, const double *gv, double *y, double *dy);\n',
         '    void (*glob_hess)(const double *P, const double *gv, const double *W, double *H);\n',
         '    const unsigned char *rod_dpat, *rod_hpat, *glob_dpat, *glob_hpat;\n',
         '    const tldr_cgen_name *rod_names, *glob_names;\n',
         '} tldr_cigen_mode;\n\n',
         'extern const tldr_cigen_mode tldr_cigen_mode_R, tldr_cigen_mode_S, tldr_cigen_mode_E;\n\n#endif\n']
    c = [banner, '#include "model/consistent_implicit_gen.h"\n\n#include <math.h>\n#include <string.h>\n\n'] + \
        src + descs
    with open(os.path.join(out_dir, 'consistent_implicit_gen.h'), 'w') as fh:
        fh.write(''.join(h))
    with open(os.path.join(out_dir, 'consistent_implicit_gen.c'), 'w') as fh:
        fh.write(''.join(c))


# ---------------------------------------------------------------- checks against docs/model.md §4
def check_model_md(modes):
    R, S, E = modes['R'], modes['S'], modes['E']
    z = R.zeta
    rho = rho0 + l
    s, c = sp.sin(z), sp.cos(z)
    res = {}
    # §4.2 theta row per rod (lhs - rhs), mass-matrix entry, l-row
    doc_theta = (mr * (r**2 + rho**2 - 2 * r * rho * c) * thdd - mr * r * s * a
                 + mr * (2 * (rho - r * c) * ld * thd + r * rho * s * thd**2) + grav * mr * rho * s
                 - (lam * (r + l) * s + Tt * (r - (r + l) * c)))
    res['4.2 theta-row (per rod)'] = sp.simplify(R.rod_rows[0] - doc_theta)
    res['4.2 body theta-row'] = sp.simplify(R.body_rows[0] - (I0 + Mb * r**2) * thdd)
    doc_F = mr * (a - r * s * thdd - rho * thd**2) - mr * grav * c + lam * c + Tt * s
    res['4.2 l-row'] = sp.simplify(R.F - doc_F)
    doc_Ts = mr * r * thdd - mr * (a * s + 2 * ld * thd * c + rho * thdd * c - rho * thd**2 * s) - Tt
    res['4.2 T_s (per rod, m_tot r thdd split)'] = sp.simplify(R.rod_newton[0] - doc_Ts)
    doc_Ns = mr * grav - mr * (a * c - 2 * ld * thd * s - rho * thdd * s - rho * thd**2 * c) - lam
    res['4.2 N_s (per rod)'] = sp.simplify(R.rod_newton[1] - doc_Ns)
    # §4.3
    zs = S.zeta
    s2, c2 = sp.sin(zs), sp.cos(zs)
    doc_x = mr * Xdd - mr * (a * s2 + 2 * ld * thd * c2 + rho * thdd * c2 - rho * thd**2 * s2) - Tt
    res['4.3 x-row (per rod)'] = sp.simplify(S.rod_rows[1] - doc_x)
    doc_th = (mr * rho**2 * thdd + 2 * mr * rho * ld * thd - mr * rho * c2 * Xdd + grav * mr * rho * s2
              - (lam * (r + l) * s2 - Tt * (r + l) * c2))
    res['4.3 theta-row (per rod)'] = sp.simplify(S.rod_rows[0] - doc_th)
    res['4.3 body rows'] = sp.simplify(S.body_rows[0] - (I0 * thdd + r * Ts)) + \
        sp.simplify(S.body_rows[1] - (Mb * Xdd - Ts))
    doc_Fs = mr * (a - Xdd * s2 - rho * thd**2) - mr * grav * c2 + lam * c2 + Tt * s2
    res['4.3 l-row'] = sp.simplify(S.F - doc_Fs)
    # §4.4 generic support, edge pivot
    phi = E.phi
    Cth = sp.Matrix([r * sp.cos(phi), r * sp.sin(phi)])
    res['4.4 C_theta'] = sp.simplify(E.C.diff(th) - Cth)
    res['4.4 C_thth'] = sp.simplify(E.C.diff(th, 2) - sp.Matrix([r * sp.sin(phi), -r * sp.cos(phi)]))
    res['4.4 body row edge'] = sp.simplify(E.body_rows[0] - ((I0 + Mb * r**2) * thdd + Mb * grav * r * sp.sin(phi)))
    ue = sp.Matrix([-sp.sin(E.zeta), -sp.cos(E.zeta)])
    upe = sp.Matrix([-sp.cos(E.zeta), sp.sin(E.zeta)])
    ai = (Cth * thdd + E.C.diff(th, 2) * thd**2 + a * ue + 2 * ld * thd * upe + (rho0 + l) * thdd * upe
          - (rho0 + l) * thd**2 * ue)
    gvec = sp.Matrix([0, -grav])
    fvec = sp.Matrix([Tt, lam])
    doc_row = (mr * (Cth + (rho0 + l) * upe).T * (ai - gvec))[0] - (fvec.T * (Cth + (r + l) * upe))[0]
    res['4.4 generic theta-row (per rod, edge)'] = sp.simplify(E.rod_rows[0] - doc_row)
    doc_l = (mr * ue.T * (ai - gvec))[0] - (fvec.T * ue)[0]
    res['4.4 generic l-row (edge)'] = sp.simplify(E.F - doc_l)
    res['4.1 tip velocity R'] = sp.simplify(R.tip_vx - ((r - (r + l) * c) * thd - s * ld))
    res['4.1 tip velocity S'] = sp.simplify(S.tip_vx - (Xd - (r + l) * c2 * thd - s2 * ld))
    for k, v in res.items():
        print('  %-45s residual: %s' % (k, v))
    return all(sp.Matrix([v]).is_zero_matrix for v in res.values())


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--check', action='store_true', help='re-derive docs/model.md §4 rows and print residuals')
    ap.add_argument('--out', default=os.path.join(os.path.dirname(__file__), '..', 'src', 'model'))
    args = ap.parse_args()
    modes = {m: Mode(m) for m in 'RSE'}
    for m in modes.values():
        print('mode %s: %d sums: %s' % (m.name, len(m.sum_exprs), ', '.join(m.sum_labels)), file=sys.stderr)
    if args.check:
        ok = check_model_md(modes)
        print('model.md §4 rows:', 'all agree' if ok else 'DISAGREEMENT (see residuals above)')
    generate([modes['R'], modes['S'], modes['E']], args.out)
    generate_implicit([implicit_terms(modes[m]) for m in 'RSE'], args.out)


if __name__ == '__main__':
    main()
