#!/usr/bin/env python3
"""Generates the kernels of the R -> E impact map of the consistent model (docs/model-consistent.md, "Impact on
the edge"; docs/model.md §4.4).

    python3 tools/gen_impact.py            # writes src/model/consistent_impact_gen.{h,c}
    python3 tools/gen_impact.py --check    # also prints the symbolic checks (sphere-alone limit, ...)

Inelastic no-slip impact of the sphere on the step edge E = (x_e, h): the edge impulse has no moment about E, rod
actuators are internal and keep l_dot, there is no tip or ground impulse. So the clockwise angular momentum about E
(the -z component; theta > 0 is a clockwise roll) is conserved:

    L_E^E(theta, l, theta_dot+, l_dot) = L_E^R(theta, l, theta_dot-, l_dot),
    L_E = I0 theta_dot + M (C - E) x C_dot + sum_i m_r (p_i - E) x p_i_dot     (x = clockwise cross product)

with C(theta) of mode R before and of mode E after. L_E^E is linear in theta_dot+ with coefficient
a = I0 + M r^2 + sum_i a_i(l_i) (> 0), and theta_dot+ = N / a with N = n0 + sum_i n_i, where
n_i = L_E,i^R - L_E,i^E|_{theta_dot = 0} (rod i) and n0 = the body's L_E^R.
Everything is additive over rods, so the kernels do not depend on K:

  rod(P, alpha, v, y[2] (, dy, d2y))   v = (theta, theta_dot, l, l_dot), y = (n_i, a_i)
  body(P, v, y[2] (, dy, d2y))         v = (theta, theta_dot),           y = (n0, a0)

The parameter array P[] is the one of the consistent model (tools/gen_consistent.py, TLDR_CGEN_P_*), so the C side
fills it with tldr_consistent_pack(). This script only imports gen_consistent.py; it writes none of its files.
"""
import argparse
import os
import sys

import sympy as sp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gen_consistent import PNAMES, PS, alpha, emit_function, c_array  # noqa: E402

r, Mb, I0, grav, mr, rho0, mus, mut, muE, xe, hstep, cr, weps, x0, phiE, mtot = PS
th, thd, l, ld = sp.symbols('theta theta_d l l_d', real=True)


def cw_cross(q, v):
    """Clockwise (-z) component of q x v for planar vectors."""
    return q[1] * v[0] - q[0] * v[1]


def ddt(expr, coords):
    return sum(sp.diff(expr, q) * qd for q, qd in coords)


def mode_centre(name):
    if name == 'R':
        return sp.Matrix([x0 + r * th, r])
    phi = phiE - th                      # phi = phi0 - (theta - theta_e), phiE = phi0 + theta_e
    return sp.Matrix([xe - r * sp.sin(phi), hstep + r * sp.cos(phi)])


E = sp.Matrix([xe, hstep])
coords = [(th, thd), (l, ld)]
u = sp.Matrix([-sp.sin(th + alpha), -sp.cos(th + alpha)])


def momenta(name):
    """(body, rod) clockwise angular momentum about E in mode `name`, and the body / rod kinetic energy."""
    C = mode_centre(name)
    Cd = sp.Matrix([ddt(e, coords) for e in C])
    p = C + (rho0 + l) * u
    pd = sp.Matrix([ddt(e, coords) for e in p])
    Lb = I0 * thd + Mb * cw_cross(C - E, Cd)
    Lr = mr * cw_cross(p - E, pd)
    Tb = sp.Rational(1, 2) * (I0 * thd**2 + Mb * (Cd.T * Cd)[0])
    Tr = sp.Rational(1, 2) * mr * (pd.T * pd)[0]
    return Lb, Lr, Tb, Tr


def derive():
    LbR, LrR, _, _ = momenta('R')
    LbE, LrE, TbE, TrE = momenta('E')
    checks = {}
    # L^E is linear in theta_dot; a = its coefficient, b = the rest (the rods' l_dot part)
    aE_b, aE_r = sp.diff(LbE, thd), sp.diff(LrE, thd)
    bE_b, bE_r = LbE.subs(thd, 0), LrE.subs(thd, 0)
    checks['L^E linear in theta_dot'] = sp.simplify(sp.diff(LbE + LrE, thd, 2))
    # in mode E with the rods locked everything turns rigidly about E, so the rod's coefficient is m_r |p_i - E|^2
    # and its l_dot part is m_r (C - E) x u_i; both are theta-free. Use the closed forms (tight sparsity patterns)
    # after proving them equal to the definitions.
    a_rod = mr * (r**2 + (rho0 + l)**2 - 2 * r * (rho0 + l) * sp.cos(phiE + alpha))
    b_rod = -mr * r * sp.sin(phiE + alpha) * ld
    a_body = I0 + Mb * r**2
    checks['a_i = m_r |p_i - E|^2 (closed form)'] = sp.simplify(sp.expand_trig(aE_r - a_rod))
    checks['b_i = m_r (C - E) x u_i l_dot (closed form)'] = sp.simplify(sp.expand_trig(bE_r - b_rod))
    checks['a_0 = I0 + M r^2'] = sp.simplify(aE_b - a_body)
    checks['body l_dot part in mode E'] = sp.simplify(bE_b)
    # in mode E, L_E is the generalized momentum dT/dtheta_dot (pivot fixed): a second, independent check
    checks['L^E = dT^E/dtheta_dot (body)'] = sp.simplify(LbE - sp.diff(TbE, thd))
    checks['L^E = dT^E/dtheta_dot (rod)'] = sp.simplify(sp.expand_trig(LrE - sp.diff(TrE, thd)))
    # positions are continuous: C^R(theta_e) = C^E(theta_e) (phiE - theta_e = phi0 = acos((r - h)/r))
    the = sp.Symbol('theta_e', real=True)
    phi0 = sp.acos((r - hstep) / r)
    d = sp.sqrt(2 * r * hstep - hstep**2)
    sub_e = {x0: xe - d - r * the, phiE: phi0 + the, th: the}
    CR, CE = mode_centre('R').subs(sub_e), mode_centre('E').subs(sub_e)
    rpos = sp.Symbol('r', positive=True)   # acos((r - h)/r) needs r > 0 to simplify
    for k in range(2):
        checks['C^R(theta_e) = C^E(theta_e), component %d' % k] = sp.simplify((CR[k] - CE[k]).subs(r, rpos))
    # sphere alone (m_r = 0): theta_dot+ = theta_dot- (1 - M r h / (I0 + M r^2))   (docs/model.md §4.4)
    n_body = sp.simplify(LbR)
    checks['body L^R = (I0 + M r (r - h)) theta_dot'] = sp.simplify(n_body - (I0 + Mb * r * (r - hstep)) * thd)
    checks['sphere alone: 1 - M r h/(I0 + M r^2)'] = sp.simplify(
        n_body / a_body - thd * (1 - Mb * r * hstep / (I0 + Mb * r**2)))
    n_rod = sp.expand(LrR - b_rod)
    return (n_body, a_body), (n_rod, a_rod), checks


def generate(out_dir, body, rod):
    pin = [(s, 'P[%d]' % k) for k, s in enumerate(PS)]
    src = []
    for kind, sig, wrt, outs in (
            ('rod', 'static void impact_rod%s(const double *P, double alpha, const double *v, double *y%s)',
             [th, thd, l, ld], rod),
            ('body', 'static void impact_body%s(const double *P, const double *v, double *y%s)', [th, thd], body)):
        vin = pin + [(s, 'v[%d]' % k) for k, s in enumerate(wrt)]
        txt, _, _ = emit_function('impact_%s_val' % kind, 'impact %s kernel: values (n, a)' % kind,
                                  sig % ('_val', ''), vin, list(outs), False, wrt)
        src.append(txt)
        txt, pd, ph = emit_function('impact_%s' % kind, 'impact %s kernel: values, gradient, Hessian' % kind,
                                    sig % ('', ', double *dy, double *d2y'), vin, list(outs), True, wrt)
        src.append(txt)
        src.append(c_array('impact_%s_dpat' % kind, pd))
        src.append(c_array('impact_%s_hpat' % kind, ph))
        print('  impact %s: %d grad nz, %d hess nz' % (kind, sum(pd), sum(ph)), file=sys.stderr)
    banner = '/* Generated by tools/gen_impact.py; do not edit. Re-run the script to change the physics. */\n'
    h = [banner,
         '#ifndef TLDR_MODEL_CONSISTENT_IMPACT_GEN_H\n#define TLDR_MODEL_CONSISTENT_IMPACT_GEN_H\n\n',
         '/* Kernels of the R -> E impact map (see tools/gen_impact.py). P[] is the consistent model\'s parameter\n',
         ' * array (TLDR_CGEN_NP = %d entries, filled by tldr_consistent_pack). Outputs y = (n, a): theta_dot+ =\n'
         % len(PNAMES),
         ' * (n0 + sum_i n_i) / (a0 + sum_i a_i). dy is 2 x nin, d2y 2 x nin x nin (both triangles). */\n',
         'enum { TLDR_IMPGEN_NP = %d, TLDR_IMPGEN_NV_ROD = 4, TLDR_IMPGEN_NV_BODY = 2 };\n\n' % len(PNAMES),
         'typedef struct tldr_impgen {\n',
         '    void (*rod_val)(const double *P, double alpha, const double *v, double *y);          /* v = (theta, theta_dot, l, l_dot) */\n',
         '    void (*rod)(const double *P, double alpha, const double *v, double *y, double *dy, double *d2y);\n',
         '    void (*body_val)(const double *P, const double *v, double *y);                       /* v = (theta, theta_dot) */\n',
         '    void (*body)(const double *P, const double *v, double *y, double *dy, double *d2y);\n',
         '    const unsigned char *rod_dpat, *rod_hpat, *body_dpat, *body_hpat; /* structural 0/1 patterns */\n',
         '} tldr_impgen;\n\n',
         'extern const tldr_impgen tldr_impgen_kernels;\n\n#endif\n']
    desc = ('const tldr_impgen tldr_impgen_kernels = {\n'
            '    .rod_val = impact_rod_val, .rod = impact_rod, .body_val = impact_body_val, .body = impact_body,\n'
            '    .rod_dpat = impact_rod_dpat, .rod_hpat = impact_rod_hpat,\n'
            '    .body_dpat = impact_body_dpat, .body_hpat = impact_body_hpat,\n};\n')
    c = [banner, '#include "model/consistent_impact_gen.h"\n\n#include <math.h>\n#include <string.h>\n\n'] + src + [desc]
    with open(os.path.join(out_dir, 'consistent_impact_gen.h'), 'w') as fh:
        fh.write(''.join(h))
    with open(os.path.join(out_dir, 'consistent_impact_gen.c'), 'w') as fh:
        fh.write(''.join(c))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--check', action='store_true', help='print the symbolic checks')
    ap.add_argument('--out', default=os.path.join(os.path.dirname(__file__), '..', 'src', 'model'))
    args = ap.parse_args()
    body, rod, checks = derive()
    bad = [k for k, v in checks.items() if v != 0]
    if args.check or bad:
        for k, v in checks.items():
            print('  %-48s residual: %s' % (k, v))
    if bad:
        sys.exit('gen_impact.py: symbolic checks failed: %s' % ', '.join(bad))
    print('impact checks: all %d residuals zero' % len(checks))
    generate(args.out, body, rod)


if __name__ == '__main__':
    main()
