#!/usr/bin/env python3
"""Independent reference for the plane-strain KGD fracture at any toughness.

A fluid-driven plane-strain crack under constant injection Q0 (total, both wings), no lag, no
leak-off, in an infinite elastic plane, grows self-similarly for every dimensionless toughness

    K = K' / (E'^3 mu' Q0)^(1/4),   K' = 4 sqrt(2/pi) K_Ic,  mu' = 12 mu,  E' = E / (1 - nu^2)

(K does not change with time; DESIGN §12, PHYSICS §6). This program computes that one-parameter
family between the viscosity vertex (K = 0) and the toughness vertex (K -> infinity). It shares
no code with the FEM solid, the LB fluid or the lubrication fluid: only numpy.

Scaling (viscosity scaling, Adachi & Detournay 2002): with E' = mu' = Q0 = t = 1 the crack is

    l = gamma(K) L,           L = (E' Q0^3 t^4 / mu')^(1/6)
    w(x) = Omega(x / l) eps L,  eps L = (mu' Q0^3 t^2 / E')^(1/6)
    p(x) = Pi(x / l) eps E',    eps E' = (mu' E'^2 / t)^(1/3)

Self-similar equations (t = 1, E' = mu' = Q0 = 1, l the unknown half-length, 0 <= x <= l):

  * elasticity (Crouch & Starfield's displacement discontinuity, infinite plane)
        p(x) = 1/(4 pi) PV int_{-l}^{l} w'(s) / (x - s) ds
  * lubrication with w = t^(1/3) W(x t^(-2/3)): dw/dt = W/3 - (2/3) x W', so continuity
    dw/dt + dq/dx = 0 integrated from x to the tip (q(l) = 0, no lag) gives the flux
        q(x) = -W^3 dp/dx = int_x^l W ds + (2/3) x W(x)
  * global volume (the source): 2 int_0^l W dx = Q0 t = 1
  * propagation (LEFM tip): W ~ K' sqrt(l - x) / E' as x -> l.

Discretisation (the pressure-to-opening form of Spence & Sharp 1985, which integrates and so
stays accurate on graded meshes, unlike collocated displacement discontinuities): piecewise-
constant pressure on elements of [0, l] graded towards the tip (x/l = 1 - (1 - i/N)^m), so that
the tip's near field — p ~ -(l - x)^(-1/3) as K -> 0 — is resolved; the opening from the exact
integral of the symmetric-crack kernel over each element; the flux balance at each element face
(openings at the faces exact, the tail volume by Simpson's rule per element); the propagation
condition K_I = K_Ic with K_I = 2 sqrt(l/pi) int_0^l p / sqrt(l^2 - s^2) ds. Elasticity in this
form is the elastic equation inverted, so the opening at the tip has the LEFM form
w ~ (K'/E') sqrt(l - x) by construction. Newton on (p_0 .. p_{N-1}, l) with the analytic Jacobian,
continued in K from the toughness vertex down. The discretisation error is measured by halving
the element size (--convergence) and removed by Richardson extrapolation (first order in 1/N,
measured); the self-test checks Sneddon's crack, both vertices and the extrapolation's spread.

Usage:
  kgd_reference.py --table                 factors at K = 0, 0.5, 1, 2, 4, 8, inf (markdown)
  kgd_reference.py --K 4.1                 factors at one K
  kgd_reference.py --dimensional E_PRIME_PA KIC_PA_SQRT_M MU_PA_S Q0_M2_PER_S T_S
                                           l, w0, p0 and mean p in SI at one time
  kgd_reference.py --convergence --K 1     the factors against N
  kgd_reference.py --self-test             the checks above; exit status 1 on a failure
  kgd_reference.py --json ...              the same numbers as JSON (for scripts and tests)
"""

import argparse
import json
import math
import sys

import numpy as np

# Toughness vertex (PHYSICS §4, Bunger et al. 2005), in terms of K' and E', Q0 total.
K_VERTEX_LENGTH = 0.932388
K_VERTEX_OPENING = 0.682784
K_VERTEX_PRESSURE = 0.183074
# Viscosity vertex (Adachi & Detournay 2002, as quoted by GEOS's validation): gamma_m0.
M_VERTEX_LENGTH = 0.6152


def mesh(n, grading):
    """Element end points on [0, 1] in x/l: uniform near the inlet, refined towards the tip."""
    eta = np.linspace(0.0, 1.0, n + 1)
    return 1.0 - (1.0 - eta) ** grading


def log_kernel_antiderivative(s, x):
    """F with dF/ds = ln|(A + B) / (A - B)|, A = sqrt(1 - x^2), B = sqrt(1 - s^2) (l = 1).

    The opening of a crack |x| < l under a symmetric pressure p(s) (Sneddon & Lowengrub 1969;
    Spence & Sharp 1985, eq. 2.7): w(x) = 4/(pi E') int_0^l p(s) ln|(A + B)/(A - B)| ds. By parts,
    with int ds / ((s^2 - x^2) B) = ln|(A s - x B)/(A s + x B)| / (2 A x):
        F(s) = s ln|(A + B)/(A - B)| + 2 A asin(s) + x ln|(A s - x B)/(A s + x B)|,
    and its limit F(x) = 2 A asin(x) - 2 x ln(x) at s = x (the two logarithms' poles cancel).
    """
    s, x = np.broadcast_arrays(np.asarray(s, float), np.asarray(x, float))
    A = np.sqrt(np.maximum(1.0 - x * x, 0.0))
    B = np.sqrt(np.maximum(1.0 - s * s, 0.0))
    out = np.empty(s.shape)
    at_pole = np.abs(s - x) < 1e-13
    g = ~at_pole
    with np.errstate(divide="ignore", invalid="ignore"):
        first = np.where(A[g] + B[g] > 0, s[g] * np.log(np.abs((A[g] + B[g]) / (A[g] - B[g]))), 0.0)
        third = np.where(x[g] > 0, x[g] * np.log(np.abs((A[g] * s[g] - x[g] * B[g]) / (A[g] * s[g] + x[g] * B[g]))), 0.0)
    out[g] = first + 2.0 * A[g] * np.arcsin(s[g]) + np.nan_to_num(third)
    xp = x[at_pole]
    out[at_pole] = 2.0 * A[at_pole] * np.arcsin(xp) - 2.0 * np.where(xp > 0, xp * np.log(np.where(xp > 0, xp, 1.0)), 0.0)
    return out


def opening_matrix(ends, points):
    """M[k, j]: opening at points[k] (times E' / l) from unit pressure on element j and its mirror."""
    a, b = ends[:-1][None, :], ends[1:][None, :]
    x = np.asarray(points)[:, None]
    M = 4.0 / math.pi * (log_kernel_antiderivative(b, x) - log_kernel_antiderivative(a, x))
    M[np.asarray(points) >= 1.0, :] = 0.0  # closed at the tip
    return M


class Discretisation:
    """Piecewise-constant pressure on graded elements of [0, 1] (x / l); openings from the exact
    kernel at element ends and midpoints; the flux balance at each interior face."""

    def __init__(self, n, grading):
        self.n = n
        self.ends = mesh(n, grading)
        self.size = np.diff(self.ends)
        self.mid = 0.5 * (self.ends[:-1] + self.ends[1:])
        self.at_ends = opening_matrix(self.ends, self.ends)   # (n + 1) x n
        self.at_mid = opening_matrix(self.ends, self.mid)     # n x n
        # Simpson's rule per element: int_elem W = size/6 (W_a + 4 W_mid + W_b), as rows over p.
        per_element = (self.size / 6.0)[:, None] * (self.at_ends[:-1] + 4.0 * self.at_mid + self.at_ends[1:])
        self.per_element = per_element                            # int_elem W dxi, rows over p
        self.volume_row = per_element.sum(axis=0)                 # int_0^1 W dxi
        self.tail = np.cumsum(per_element[::-1], axis=0)[::-1][1:]  # int_{face f}^1 W dxi, f = 0..n-2
        self.face = self.ends[1:-1]
        self.at_face = self.at_ends[1:-1]
        self.dmid = self.mid[1:] - self.mid[:-1]
        # LEFM: K_I = 2 sqrt(l/pi) int_0^l p / sqrt(l^2 - s^2) ds (symmetric loading), per element.
        self.k_row = np.arcsin(self.ends[1:]) - np.arcsin(self.ends[:-1])

    def residual(self, p, l, K):
        """Residuals of the face flux balances, the volume and the propagation condition, and the Jacobian.

        With W = l w(p), x = l xi and p = p(xi), the flux balance -W^3 dp/dx = int_x^l W + 2/3 x W
        loses l: w_f^3 (p_{f+1} - p_f)/dmid + tail_f + 2/3 xi_f w_f = 0.
        """
        n = self.n
        wf = self.at_face @ p
        dp = (p[1:] - p[:-1]) / self.dmid
        tail = self.tail @ p
        flux = wf ** 3 * dp + tail + (2.0 / 3.0) * self.face * wf
        vol = self.volume_row @ p
        volume = 2.0 * l * l * vol - 1.0
        kI = 2.0 * math.sqrt(l / math.pi) * (self.k_row @ p)
        k_ic = K / (4.0 * math.sqrt(2.0 / math.pi))  # K' = 4 sqrt(2/pi) K_Ic, E' = 1
        tip = kI - k_ic
        r = np.concatenate([flux, [volume, tip]])

        J = np.zeros((n + 1, n + 1))
        D = np.zeros((n - 1, n))
        idx = np.arange(n - 1)
        D[idx, idx] = -1.0 / self.dmid
        D[idx, idx + 1] = 1.0 / self.dmid
        J[: n - 1, :n] = (3.0 * wf ** 2 * dp)[:, None] * self.at_face + (wf ** 3)[:, None] * D \
            + self.tail + (2.0 / 3.0) * self.face[:, None] * self.at_face
        J[n - 1, :n] = 2.0 * l * l * self.volume_row
        J[n - 1, n] = 4.0 * l * vol
        J[n, :n] = 2.0 * math.sqrt(l / math.pi) * self.k_row
        J[n, n] = (self.k_row @ p) / math.sqrt(math.pi * l)
        return r, J

    def solve(self, K, guess=None, tol=1e-9, max_iterations=80):
        p, l = guess if guess is not None else self.toughness_guess(max(K, 1.0))
        r, J = self.residual(p, l, K)
        norm = np.linalg.norm(r)
        for _ in range(max_iterations):
            if norm < tol:
                return p, l
            step = np.linalg.solve(J, -r)
            # Damped Newton: keep the openings and the length positive, and the residual falling.
            alpha = 1.0
            while True:
                p_new = p + alpha * step[:-1]
                l_new = l + alpha * step[-1]
                if l_new > 0 and np.all(self.at_mid @ p_new > 0):
                    r_new, J_new = self.residual(p_new, l_new, K)
                    norm_new = np.linalg.norm(r_new)
                    if norm_new < norm or alpha < 1e-6:
                        break
                alpha *= 0.5
                if alpha < 1e-12:
                    raise RuntimeError(f"kgd_reference: Newton stalled at K = {K} (residual {norm:.3e})")
            p, l, r, J, norm = p_new, l_new, r_new, J_new, norm_new
            # Converged to round-off: the Newton step no longer changes the unknowns.
            if alpha == 1.0 and np.max(np.abs(step[:-1])) <= 1e-10 * np.max(np.abs(p)) and abs(step[-1]) <= 1e-10 * l:
                return p, l
        raise RuntimeError(f"kgd_reference: Newton did not converge at K = {K} (residual {norm:.3e})")

    def toughness_guess(self, K):
        l = K_VERTEX_LENGTH * K ** (-2.0 / 3.0)
        return np.full(self.n, K_VERTEX_PRESSURE * K ** (4.0 / 3.0)), l

    def factors(self, p, l):
        """gamma = l, Omega(0), Pi(0) and the mean Pi over the crack, in the viscosity scaling: the
        mean over the length (pi_mean, as the lubrication fluid averages) and over the fluid's
        volume (pi_mean_volume, int p W / int W: as the LB averages its cells)."""
        c0, c1 = self.mid[0], self.mid[1]
        # p is even in x: extrapolate the first two elements' values to x = 0 (p = a + b x^2).
        p0 = (p[0] * c1 ** 2 - p[1] * c0 ** 2) / (c1 ** 2 - c0 ** 2)
        volume = self.per_element @ p
        return {"gamma": l, "omega0": l * float(self.at_ends[0] @ p), "pi0": p0, "pi_mean": float(self.size @ p),
                "pi_mean_volume": float(volume @ p / volume.sum())}


def solve_family(Ks, n, grading):
    """Factors at each K (in any order), continued from the toughness vertex down."""
    d = Discretisation(n, grading)
    order = sorted(Ks, reverse=True)
    start = max(order[0], 8.0)
    guess = None
    path = [start] + [k for k in np.geomspace(start, 0.25, 24) if k > order[-1]]
    results = {}
    for K in sorted(set(path + order), reverse=True):
        guess = d.solve(K, guess)
        if K in order:
            results[K] = d.factors(*guess)
    return [results[K] for K in Ks]


DEFAULT_N = 320
DEFAULT_GRADING = 3.0


def extrapolated(Ks, n=DEFAULT_N, grading=DEFAULT_GRADING):
    """Richardson extrapolation of the N and N/2 solutions (the error falls as 1/N: --convergence).

    Returns the extrapolated factors and, per factor, the change the extrapolation made (an upper
    estimate of the error left in the N solution; the extrapolated value's own error is smaller).
    """
    fine = solve_family(Ks, n, grading)
    coarse = solve_family(Ks, n // 2, grading)
    out = []
    for f, c in zip(fine, coarse):
        e = {k: 2.0 * f[k] - c[k] for k in f}
        e["correction"] = {k: abs(f[k] - c[k]) / abs(e[k]) for k in f}
        out.append(e)
    return out


def toughness_vertex(K):
    """The K -> infinity solution written in the viscosity scaling."""
    return {"gamma": K_VERTEX_LENGTH * K ** (-2.0 / 3.0), "omega0": K_VERTEX_OPENING * K ** (2.0 / 3.0),
            "pi0": K_VERTEX_PRESSURE * K ** (4.0 / 3.0), "pi_mean": K_VERTEX_PRESSURE * K ** (4.0 / 3.0),
            "pi_mean_volume": K_VERTEX_PRESSURE * K ** (4.0 / 3.0)}


def dimensional(e_prime_pa, kic, mu_pa_s, q0, t_s, n=DEFAULT_N, grading=DEFAULT_GRADING):
    k_prime = 4.0 * math.sqrt(2.0 / math.pi) * kic
    mu_prime = 12.0 * mu_pa_s
    K = k_prime / (e_prime_pa ** 3 * mu_prime * q0) ** 0.25
    f = extrapolated([K], n, grading)[0]
    L = (e_prime_pa * q0 ** 3 * t_s ** 4 / mu_prime) ** (1.0 / 6.0)
    W = (mu_prime * q0 ** 3 * t_s ** 2 / e_prime_pa) ** (1.0 / 6.0)
    P = (mu_prime * e_prime_pa ** 2 / t_s) ** (1.0 / 3.0)
    return {"K": K, "half_length_m": f["gamma"] * L, "opening_at_inlet_m": f["omega0"] * W,
            "pressure_at_inlet_pa": f["pi0"] * P, "mean_pressure_pa": f["pi_mean"] * P,
            "discretisation_error_bound": max(f["correction"].values())}


def table(Ks, n, grading):
    finite = [K for K in Ks if math.isfinite(K)]
    values = dict(zip(finite, extrapolated(finite, n, grading)))
    rows = []
    for K in Ks:
        if math.isfinite(K):
            f = values[K]
            if K > 0:
                v = toughness_vertex(K)
                ratio = {k: f[k] / v[k] for k in ("gamma", "omega0", "pi0", "pi_mean")}
            else:
                ratio = {k: float("nan") for k in ("gamma", "omega0", "pi0", "pi_mean")}
            rows.append({"K": K, **{k: f[k] for k in ("gamma", "omega0", "pi0", "pi_mean")},
                         "ratio": ratio, "correction": max(f["correction"].values())})
        else:
            rows.append({"K": K, "gamma": 0.0, "omega0": float("inf"), "pi0": float("inf"), "pi_mean": float("inf"),
                         "ratio": {"gamma": 1.0, "omega0": 1.0, "pi0": 1.0, "pi_mean": 1.0}, "correction": 0.0})
    return rows


def print_table(rows):
    print("| K | gamma (l / L) | Omega(0) | Pi(0) | mean Pi | l / l_k | w0 / w_k | p0 / p_k | mean p / p_k | extrapolation change |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        K = "inf" if not math.isfinite(r["K"]) else f"{r['K']:g}"
        if not math.isfinite(r["K"]):
            print(f"| {K} | (K-vertex) | | | | 1 | 1 | 1 | 1 | exact |")
            continue
        q = r["ratio"]
        rat = lambda k: "—" if math.isnan(q[k]) else f"{q[k]:.4f}"
        print(f"| {K} | {r['gamma']:.4f} | {r['omega0']:.4f} | {r['pi0']:.4f} | {r['pi_mean']:.4f} | "
              f"{rat('gamma')} | {rat('omega0')} | {rat('pi0')} | {rat('pi_mean')} | {100 * r['correction']:.2f} % |")


class Checks:
    """A self-test's checks: each prints its value, the expected one, the relative error and the
    bound, and a failed one is remembered by name (also used by cohesive_crack_reference.py)."""

    def __init__(self):
        self.failures = []

    def __call__(self, name, value, expected, rel):
        err = abs(value - expected) / abs(expected)
        ok = err <= rel
        print(f"{'ok  ' if ok else 'FAIL'} {name}: {value:.7g} against {expected:.7g} (error {err:.2e}, bound {rel:.0e})")
        if not ok:
            self.failures.append(name)


def self_test():
    check = Checks()
    failures = check.failures

    # 1. Elasticity: a uniform pressure on the crack (l = 1, E' = 1) must give Sneddon's opening
    #    4 sqrt(1 - x^2) and K_I = sqrt(pi); the kernel is integrated exactly: 1e-9.
    d = Discretisation(DEFAULT_N, DEFAULT_GRADING)
    ones = np.ones(d.n)
    exact = 4.0 * np.sqrt(1.0 - d.mid ** 2)
    worst = np.argmax(np.abs(d.at_mid @ ones - exact) / exact)
    check("Sneddon opening, worst element", (d.at_mid @ ones)[worst], exact[worst], 1e-9)
    check("Sneddon K_I", 2.0 / math.sqrt(math.pi) * (d.k_row @ ones), math.sqrt(math.pi), 1e-9)
    check("Sneddon volume", d.volume_row @ ones, math.pi, 1e-5)

    # 2. Toughness vertex: the viscous correction falls as K^-4 at large K (Garagash 2006; here
    #    1.1 % in length at K = 4, so about 3e-6 at K = 40): the numbers must equal the vertex
    #    to 1e-4, the discretisation error at N = 320 (measured, --convergence).
    for name, value in extrapolated([40.0])[0].items():
        if name != "correction":
            check(f"K = 40 against the toughness vertex: {name}", value, toughness_vertex(40.0)[name], 1e-4)

    # 3. Viscosity vertex. (a) The tip: w -> beta_m (mu' V / E')^(1/3) (l - x)^(2/3) with
    #    beta_m = 2^(1/3) 3^(5/6) and V = dl/dt = 2 l / (3 t) (Desroches et al. 1994, exact): within
    #    0.5 % for l - x between 1e-5 l (above the elements that close the tip) and 2e-3 l (below
    #    the next term of the expansion). (b) The length against gamma_m0 = 0.6152 (Adachi &
    #    Detournay 2002), published to 4 digits from a truncated series: 0.1 %.
    d = Discretisation(DEFAULT_N, DEFAULT_GRADING)
    guess = None
    for K in list(np.geomspace(8.0, 0.25, 24)) + [0.0]:
        guess = d.solve(K, guess)
    p, l = guess
    s = l * (1.0 - d.mid)
    beta = 2.0 ** (1.0 / 3.0) * 3.0 ** (5.0 / 6.0)
    asymptote = beta * (2.0 * l / 3.0) ** (1.0 / 3.0) * s ** (2.0 / 3.0)
    band = (s > 1e-5 * l) & (s < 2e-3 * l)
    ratio = l * (d.at_mid @ p)[band] / asymptote[band]
    worst = np.argmax(np.abs(ratio - 1.0))
    check(f"K = 0 tip opening against the M-vertex asymptote, worst of {band.sum()} elements", ratio[worst], 1.0, 5e-3)
    m = extrapolated([0.0])[0]
    check("K = 0 against the viscosity vertex: gamma", m["gamma"], M_VERTEX_LENGTH, 1e-3)

    # 4. The extrapolation's change must be small against the 2 % the coupled runs are held to.
    for K, f in zip([0.0, 1.0, 4.0], extrapolated([0.0, 1.0, 4.0])):
        worst = max(f["correction"].values())
        ok = worst < 5e-3
        print(f"{'ok  ' if ok else 'FAIL'} K = {K}: largest change by the extrapolation {100 * worst:.3f} % (bound 0.5 %)")
        if not ok:
            failures.append(f"extrapolation at K = {K}")
    return not failures


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--K", type=float, help="dimensionless toughness K = K'/(E'^3 mu' Q0)^(1/4)")
    parser.add_argument("--table", action="store_true")
    parser.add_argument("--dimensional", nargs=5, type=float, metavar=("E_PRIME", "KIC", "MU", "Q0", "T"))
    parser.add_argument("--convergence", action="store_true")
    parser.add_argument("--self-test", action="store_true")
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--elements", type=int, default=DEFAULT_N)
    parser.add_argument("--grading", type=float, default=DEFAULT_GRADING)
    args = parser.parse_args()
    if args.elements < 8 or args.elements % 2:
        parser.error(f"--elements must be even and >= 8 (the extrapolation halves it), got {args.elements}")
    if not (args.grading >= 1 and math.isfinite(args.grading)):
        parser.error(f"--grading must be >= 1, got {args.grading}")
    if args.K is not None and not (args.K >= 0 and math.isfinite(args.K)):
        parser.error(f"--K must be a finite number >= 0, got {args.K}")

    if args.self_test:
        sys.exit(0 if self_test() else 1)
    if args.dimensional:
        e_prime, kic, mu, q0, t = args.dimensional
        for name, v in (("E'", e_prime), ("K_Ic", kic), ("mu", mu), ("Q0", q0), ("t", t)):
            if not (v > 0 and math.isfinite(v)):
                parser.error(f"--dimensional: {name} must be > 0, got {v}")
        out = dimensional(e_prime, kic, mu, q0, t, args.elements, args.grading)
        print(json.dumps(out, indent=1) if args.json else "\n".join(f"{k} = {v:.6g}" for k, v in out.items()))
        return
    if args.convergence:
        K = args.K if args.K is not None else 1.0
        rows = []
        for n in (80, 160, 320, 640, 1280):
            f = solve_family([K], n, args.grading)[0]
            rows.append({"N": n, **f})
        if args.json:
            print(json.dumps(rows, indent=1))
        else:
            print(f"K = {K:g}, grading {args.grading:g}")
            for r in rows:
                print(f"N = {r['N']:5d}  gamma {r['gamma']:.6f}  Omega0 {r['omega0']:.6f}  Pi0 {r['pi0']:.6f}  mean Pi {r['pi_mean']:.6f}")
        return
    if args.table or args.K is None:
        rows = table([0.0, 0.5, 1.0, 2.0, 4.0, 8.0, math.inf], args.elements, args.grading)
        if args.json:
            print(json.dumps(rows, indent=1, default=str))
        else:
            print_table(rows)
        return
    f = extrapolated([args.K], args.elements, args.grading)[0]
    print(json.dumps(f, indent=1) if args.json else "\n".join(f"{k} = {v}" for k, v in f.items()))


if __name__ == "__main__":
    main()
