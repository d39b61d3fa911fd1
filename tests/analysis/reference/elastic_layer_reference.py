#!/usr/bin/env python3
"""Reference derivation and independent checks for lib/analysis/elastic_layer (docs/elastic-theory.md).

Not run by CTest (needs sympy + mpmath). Run: python3 elastic_layer_reference.py
 1. sympy: solves the 4x4 Airy boundary-value system, prints the bottom kernels and their
    small-t series, checks the closed forms quoted in the doc (exp and cosh/sinh forms).
 2. mpmath: solves the plane-strain Navier equations by a transfer matrix (no Airy function)
    and compares with the closed-form kernels; prints the table used in the unit test.
 3. mpmath: peak heights h S_zz(0)/F0 for W/h = 4.3, l/h = 0.4 (doc section 9).
"""
import sympy as sp
import mpmath as mp


def sympy_derivation():
    t, k, E = sp.symbols('t kappa E', positive=True)
    Fz, Fx = sp.symbols('F_z F_x')
    M = sp.Matrix([[1, 0, E, t*E], [-1, 1, E, (t-1)*E],
                   [2*E, (2*t-k-1)*E, 2, -(k+1)], [2*E, (2*t+k-1)*E, -2, 1-k]])
    print('det =', sp.factor(M.det()))
    A, B, C, D = [sp.simplify(s) for s in M.LUsolve(sp.Matrix([Fz, -sp.I*Fx, 0, 0]))]
    Phi_t = (A + B*t)*E + C            # S_zz-hat
    Phis_t = (B - A - B*t)*E + (C - D)  # S_xz-hat = i Phi_s(t)
    Delta = k + E**2*(k**2 + 1 + 4*t**2) + k*E**4
    G = {'zzV': (k+1)*E*((k+1)*(1+E**2) + 2*t*(1-E**2))/(2*Delta),
         'xzV': (k+1)*E*((1-k)*(1-E**2) + 2*t*(1+E**2))/(2*Delta),
         'zzH': (k+1)*E*((k-1)*(1-E**2) + 2*t*(1+E**2))/(2*Delta),
         'xzH': (k+1)*E*((k+1)*(1+E**2) - 2*t*(1-E**2))/(2*Delta)}
    checks = [Phi_t.subs({Fz: 1, Fx: 0}) - G['zzV'],
              sp.I*Phis_t.subs({Fz: 1, Fx: 0}) + sp.I*G['xzV'],
              Phi_t.subs({Fz: 0, Fx: 1}) + sp.I*G['zzH'],
              sp.I*Phis_t.subs({Fz: 0, Fx: 1}) - G['xzH']]
    print('closed forms match the 4x4 solution:', [sp.simplify(c) == 0 for c in checks])
    den = 2*k*sp.cosh(2*t) + k**2 + 1 + 4*t**2
    H = {'zzV': (k+1)*((k+1)*sp.cosh(t) + 2*t*sp.sinh(t))/den,
         'xzV': (k+1)*((1-k)*sp.sinh(t) + 2*t*sp.cosh(t))/den,
         'zzH': (k+1)*((k-1)*sp.sinh(t) + 2*t*sp.cosh(t))/den,
         'xzH': (k+1)*((k+1)*sp.cosh(t) - 2*t*sp.sinh(t))/den}
    for n in G:
        d = sp.simplify((G[n].subs(E, sp.exp(-t)) - H[n]).rewrite(sp.exp))
        print(n, 'cosh/sinh form equal:', d == 0, ' series:',
              sp.simplify(sp.series(H[n], t, 0, 4).removeO()))


def kernels_airy(t, nu):
    k = 3 - 4*mp.mpf(nu)
    E = mp.exp(-t)
    D = k + E**2*(k**2 + 1 + 4*t**2) + k*E**4
    m, p = 1 - E**2, 1 + E**2
    f = E*(k+1)/(2*D)
    return {'zzV': f*((k+1)*p + 2*t*m), 'xzV': f*((1-k)*m + 2*t*p),
            'zzH': f*((k-1)*m + 2*t*p), 'xzH': f*((k+1)*p - 2*t*m)}


def kernels_navier(t, nu):
    """Plane-strain Navier equations, mode exp(iqx) with q = 1, h = t, mu = 1."""
    q, h, mu = mp.mpf(1), mp.mpf(t), mp.mpf(1)
    lam = 2*mu*nu/(1 - 2*nu)
    I = mp.mpc(0, 1)
    M = mp.matrix([[0, 0, 1, 0], [0, 0, 0, 1],
                   [(lam+2*mu)*q**2/mu, 0, 0, -I*q*(lam+mu)/mu],
                   [0, mu*q**2/(lam+2*mu), -I*q*(lam+mu)/(lam+2*mu), 0]])
    T = mp.expm(M*h)
    out = {}
    for name, (tzz, txz) in {'V': (-1, 0), 'H': (0, -1)}.items():
        def Y0(U0, W0):
            return mp.matrix([U0, W0, txz/mu - I*q*W0, (tzz - lam*I*q*U0)/(lam+2*mu)])
        y00 = T*Y0(0, 0)
        y10 = T*Y0(1, 0) - y00
        y01 = T*Y0(0, 1) - y00
        A = mp.matrix([[y10[0], y01[0]], [y10[1], y01[1]]])
        s = mp.lu_solve(A, -mp.matrix([y00[0], y00[1]]))
        Yh = T*Y0(s[0], s[1])
        sxz = mu*(Yh[2] + I*q*Yh[1])
        szz = lam*I*q*Yh[0] + (lam+2*mu)*Yh[3]
        out[name] = (-szz, -sxz)  # force per length on the bottom
    # real kernels: S_zz^V = G, S_xz^V = -i G, S_zz^H = -i G, S_xz^H = G
    return {'zzV': mp.re(out['V'][0]), 'xzV': -mp.im(out['V'][1]),
            'zzH': -mp.im(out['H'][0]), 'xzH': mp.re(out['H'][1])}


def peak(nu, Wh, lh):
    W, l = mp.mpf(Wh), mp.mpf(lh)
    s = 1/W
    for n in range(1, 200):
        q = 2*mp.pi*n/W
        w = mp.sin(q*l/2)/(q*l/2) if l > 0 else 1
        s += 2/W*w*kernels_airy(q, nu)['zzV']
    return s


if __name__ == '__main__':
    mp.mp.dps = 40
    sympy_derivation()
    worst = 0
    for t in ('0.01', '0.3', '1.46', '1.7', '4.0', '10'):
        for nu in ('0', '0.1', '0.28', '0.33', '0.49'):
            a = kernels_airy(mp.mpf(t), mp.mpf(nu))
            n = kernels_navier(mp.mpf(t), mp.mpf(nu))
            worst = max(worst, max(abs(a[c] - n[c]) for c in a))
    print('max |Airy - Navier| =', mp.nstr(worst, 3))
    for t in ('0.3', '1.7', '4.0'):
        for nu in ('0.1', '0.33', '0.49'):
            n = kernels_navier(mp.mpf(t), mp.mpf(nu))
            print('  {%s, %s, %s},' % (nu, t, ', '.join(mp.nstr(n[c], 20) for c in ('zzV', 'xzV', 'zzH', 'xzH'))))
    for nu in ('0.25', '0.28'):
        print('peak nu=%s W/h=4.3 l/h=0.4: %s  (l=0: %s)' % (nu, mp.nstr(peak(mp.mpf(nu), '4.3', '0.4'), 15),
                                                           mp.nstr(peak(mp.mpf(nu), '4.3', '0'), 15)))
