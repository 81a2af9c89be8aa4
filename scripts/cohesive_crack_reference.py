#!/usr/bin/env python3
"""Independent reference for a pressurised plane-strain crack with a cohesive zone.

A crack |x| < a in an infinite elastic plane (E'), its faces loaded by a uniform pressure p (the
fluid fills the whole opening, process zone included) and closed by a cohesive traction
sigma(delta) that softens from sigma_max at delta = 0 to zero at delta_n (the extrinsic PPR law in
mode I, PHYSICS §1: sigma = sigma_max (1 - delta/delta_n)^(alpha - 1), delta_n = alpha phi /
sigma_max; alpha = 2 is linear softening, alpha = 1 Dugdale's constant traction). The crack is
held at a volume V (both wings). Unknowns: the zone front a (where the opening starts: a
cohesive crack's span), the pressure p and the net load q(x) = p - sigma(delta(x)). Conditions:

  * elasticity, opening from the net load (the exact symmetric-crack kernel of
    scripts/kgd_reference.py, Spence & Sharp 1985): delta = (a / E') M q;
  * a smooth closure at the front: K_I = 2 sqrt(a/pi) int_0^a q / sqrt(a^2 - s^2) ds = 0
    (Barenblatt's condition: the stress ahead stays finite and equals sigma_max at the front);
  * the volume: 2 int_0^a delta dx = V.

What it gives that LEFM does not: the span 2a, the traction-free length (delta >= delta_n: the
failed part behind the zone) and the pressure of a cohesive crack of the given volume, for any
l_cz / a. As l_ch / a -> 0 the crack tends to the LEFM crack of the same volume,
a_K = (E' V / (2 sqrt(pi) K_Ic))^(2/3), p_K = K_Ic / sqrt(pi a_K), K_Ic = sqrt(E' phi), with both
ends of the zone converging on a_K.

It shares no code with the FEM solid or the fluids; it uses numpy and kgd_reference.py's elastic
kernel (tested there). Discretisation: piecewise-constant q on elements of [0, a] graded towards
the front; each element's cohesive traction is the mean of sigma over the element with the
opening linear between the element's ends, (Phi(delta_b) - Phi(delta_a)) / (delta_b - delta_a)
with Phi(delta) = int_0^delta sigma — continuous in the unknowns even for Dugdale's step, so
Newton converges; Richardson extrapolation from N and N/2 (first order, measured).

Usage:
  cohesive_crack_reference.py --self-test
  cohesive_crack_reference.py E_PRIME_PA PHI_J_PER_M2 SIGMA_MAX_PA V_M2 [V_M2 ...] [--alpha A] [--json]
      per volume: the span's half-length a, the traction-free half-length, p, the opening at
      x = 0 and the LEFM crack of the same volume
"""

import argparse
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from kgd_reference import Checks, mesh, opening_matrix  # noqa: E402


class CohesiveLaw:
    """Mode-I extrinsic PPR: sigma(delta) = sigma_max (1 - delta/delta_n)^(alpha - 1) on [0, delta_n)."""

    def __init__(self, sigma_max_pa, phi_j_per_m2, alpha=2.0):
        if not (sigma_max_pa > 0 and phi_j_per_m2 > 0 and alpha >= 1):
            raise ValueError(f"cohesive law: sigma_max {sigma_max_pa}, phi {phi_j_per_m2} must be > 0, alpha {alpha} >= 1")
        self.sigma, self.phi, self.alpha = sigma_max_pa, phi_j_per_m2, alpha
        self.delta_n = alpha * phi_j_per_m2 / sigma_max_pa

    def traction(self, d):
        r = np.clip(1.0 - np.maximum(d, 0.0) / self.delta_n, 0.0, 1.0)
        with np.errstate(divide="ignore", invalid="ignore"):
            t = self.sigma * r ** (self.alpha - 1.0)
        return np.where(d < self.delta_n, t, 0.0)

    def work(self, d):
        """Phi(delta) = int_0^delta sigma = phi (1 - (1 - delta/delta_n)^alpha); sigma_max delta below 0."""
        r = np.clip(1.0 - d / self.delta_n, 0.0, 1.0)
        return np.where(d < 0, self.sigma * d, self.phi * (1.0 - r ** self.alpha))

    def mean_traction(self, da, db):
        """Mean of sigma over an element whose opening runs linearly from da to db, and its
        derivatives with respect to da and db."""
        diff = db - da
        small = np.abs(diff) < 1e-9 * self.delta_n
        safe = np.where(small, 1.0, diff)
        mean = np.where(small, self.traction(0.5 * (da + db)), (self.work(db) - self.work(da)) / safe)
        d_db = np.where(small, 0.0, (self.traction(db) - mean) / safe)
        d_da = np.where(small, 0.0, (mean - self.traction(da)) / safe)
        if np.any(small):  # equal ends: half the local slope each (finite difference of sigma)
            h = 1e-7 * self.delta_n
            m = 0.5 * (da + db)
            slope = (self.traction(m + h) - self.traction(m - h)) / (2 * h)
            d_db = np.where(small, 0.5 * slope, d_db)
            d_da = np.where(small, 0.5 * slope, d_da)
        return mean, d_da, d_db


class RoundedDugdaleLaw(CohesiveLaw):
    """Dugdale's constant traction sigma_c up to delta_1 = (1 - eps) delta_c, then linear to zero
    at delta_c: continuous, so that each element's mean traction is smooth in the unknowns (a
    step makes it only continuous, and Newton sticks where an element end sits on the step). Its
    energy is sigma_c delta_c (1 - eps/2): Dugdale's crack with delta_c (1 - eps/2) as its
    critical opening, to O(eps^2) (the self-test halves eps to show it)."""

    def __init__(self, sigma_c_pa, delta_c_m, eps):
        self.sigma, self.alpha = sigma_c_pa, 1.0
        self.delta_n, self.delta_1 = delta_c_m, (1.0 - eps) * delta_c_m
        self.phi = sigma_c_pa * delta_c_m * (1.0 - 0.5 * eps)

    def traction(self, d):
        ramp = self.sigma * (self.delta_n - d) / (self.delta_n - self.delta_1)
        return np.where(d < self.delta_1, self.sigma, np.where(d < self.delta_n, ramp, 0.0))

    def work(self, d):
        s, d1, dc = self.sigma, self.delta_1, self.delta_n
        x = np.clip(d, d1, dc) - d1
        return np.where(d < d1, s * d, s * d1 + s * x - s * x * x / (2.0 * (dc - d1)))


def lefm_crack(e_prime_pa, phi_j_per_m2, volume_m2):
    """Half-length and pressure of the LEFM crack of a volume: K_Ic = sqrt(E' phi) (PHYSICS §4)."""
    k_ic = math.sqrt(e_prime_pa * phi_j_per_m2)
    a = (e_prime_pa * volume_m2 / (2.0 * math.sqrt(math.pi) * k_ic)) ** (2.0 / 3.0)
    return a, k_ic / math.sqrt(math.pi * a)


class CohesiveCrack:
    def __init__(self, e_prime_pa, law, n=400, grading=3.0, notch_half_length_m=0.0, pressure_shape=None):
        """pressure_shape: None for a uniform pressure, or (x_m, shape) — the pressure along the
        crack as a multiple of its unknown level p (for instance a fluid's measured profile over
        its mean), linear between the points and constant beyond them."""
        self.E, self.law, self.n, self.a0 = e_prime_pa, law, n, notch_half_length_m
        self.shape = pressure_shape
        self.ends = mesh(n, grading)
        self.size = np.diff(self.ends)
        self.at_ends = opening_matrix(self.ends, self.ends)          # (n + 1) x n, x E'/a
        self.at_mid = opening_matrix(self.ends, 0.5 * (self.ends[:-1] + self.ends[1:]))
        per_element = (self.size / 6.0)[:, None] * (self.at_ends[:-1] + 4.0 * self.at_mid + self.at_ends[1:])
        self.volume_row = per_element.sum(axis=0)                     # int_0^1 (E'/a) delta dxi
        self.k_row = np.arcsin(self.ends[1:]) - np.arcsin(self.ends[:-1])


    def cohesive_share(self, a):
        """Per element, the share of it outside the notch (|x| < a0 carries no cohesion), and
        that share's derivative with respect to a: continuous in a, so Newton sees no step."""
        size = self.size
        share = np.clip((self.ends[1:] - self.a0 / a) / size, 0.0, 1.0)
        inside = (share > 0) & (share < 1)
        return share, np.where(inside, self.a0 / (a * a) / size, 0.0)

    def load_shape(self, a):
        """The pressure's shape at the element midpoints x = a xi and its derivative in a."""
        n = self.n
        if self.shape is None:
            return np.ones(n), np.zeros(n)
        xs, gs = self.shape
        mid = 0.5 * (self.ends[:-1] + self.ends[1:])
        g = np.interp(a * mid, xs, gs)
        slope = np.gradient(gs, xs) if len(xs) > 1 else np.zeros(1)
        return g, np.interp(a * mid, xs, slope) * mid

    def residual(self, q, p, a, volume_m2):
        s = self.law.sigma
        d_ends = (a / self.E) * (self.at_ends @ q)
        mean, d_da, d_db = self.law.mean_traction(d_ends[:-1], d_ends[1:])
        share, d_share = self.cohesive_share(a)
        g, dg = self.load_shape(a)
        r = np.concatenate([(q - p * g + share * mean) / s, [(self.k_row @ q) / s],
                            [(2.0 * a * a / self.E * (self.volume_row @ q) - volume_m2) / volume_m2]])
        n = self.n
        J = np.zeros((n + 2, n + 2))
        J[:n, :n] = np.eye(n) + (a / self.E) * share[:, None] * (d_da[:, None] * self.at_ends[:-1] +
                                                                 d_db[:, None] * self.at_ends[1:])
        J[:n, n] = -g
        J[:n, n + 1] = share * (d_da * d_ends[:-1] + d_db * d_ends[1:]) / a + d_share * mean - p * dg
        J[:n] /= s
        J[n, :n] = self.k_row / s
        J[n + 1, :n] = 2.0 * a * a / self.E * self.volume_row / volume_m2
        J[n + 1, n + 1] = 4.0 * a / self.E * (self.volume_row @ q) / volume_m2
        return r, J

    def guess(self, volume_m2):
        """The LEFM crack of the same volume, lengthened by half Rice's zone, with the law's
        traction at its opening."""
        a_k, p_k = lefm_crack(self.E, self.law.phi, volume_m2)
        a = max(a_k, self.a0) + 0.5 * math.pi / 8.0 * self.E * self.law.phi / self.law.sigma ** 2
        d = 4.0 * p_k / self.E * np.sqrt(np.maximum(a * a - (a * self.ends) ** 2, 0.0))
        mean, _, _ = self.law.mean_traction(d[:-1], d[1:])
        return p_k - mean, p_k, a

    def solve(self, volume_m2, start=None, tol=1e-8, floor=1e-6, max_iterations=200):
        """Damped Newton to a residual below tol (tractions over sigma_max, the volume relative),
        or to below floor where no step reduces it further (the round-off of a measured load
        shape, whose slope is a finite difference: 1e-6 sigma_max is far below what the
        measures resolve)."""
        q, p, a = start if start is not None else self.guess(volume_m2)
        r, J = self.residual(q, p, a, volume_m2)
        norm = np.linalg.norm(r)
        for _ in range(max_iterations):
            if norm < tol:
                return q, p, a
            step = np.linalg.solve(J, -r)
            alpha = 1.0
            while True:
                qn, pn, an = q + alpha * step[:-2], p + alpha * step[-2], a + alpha * step[-1]
                if an > 0:
                    rn, Jn = self.residual(qn, pn, an, volume_m2)
                    nn = np.linalg.norm(rn)
                    if nn < norm or alpha < 1e-8:
                        break
                alpha *= 0.5
            if nn >= norm:
                if norm < floor:
                    return q, p, a
                break  # no step along Newton's direction lowers the residual: stalled
            q, p, a, r, J, norm = qn, pn, an, rn, Jn, nn
            # Converged to round-off: a full step that no longer changes the unknowns.
            if alpha == 1.0 and abs(step[-1]) <= 1e-12 * a and abs(step[-2]) <= 1e-12 * abs(p):
                return q, p, a
        raise RuntimeError(f"cohesive_crack_reference: Newton did not converge at V = {volume_m2:.4g} m^2 "
                           f"(residual {norm:.2e}; the zone may be longer than the crack: l_cz / a too large)")

    def measures(self, q, p, a, level_m=None):
        """The half span a, the traction-free half-length (delta = delta_n, interpolated between
        element ends; 0 while no point has failed), p, the opening at x = 0 and, with level_m,
        where the opening falls through that level."""
        d = (a / self.E) * (self.at_ends @ q)

        def where(level):
            above = np.nonzero(d >= level)[0]
            if len(above) == 0:
                return 0.0
            i = above[-1]
            t = (d[i] - level) / (d[i] - d[i + 1])
            return a * (self.ends[i] + t * (self.ends[i + 1] - self.ends[i]))

        out = {"half_span_m": a, "traction_free_half_length_m": where(self.law.delta_n), "pressure_pa": p,
               "opening_at_x0_m": d[0]}
        if level_m is not None:
            out["half_length_at_level_m"] = where(level_m)
        return out


def solve_volumes(e_prime_pa, law, volumes, n=400, grading=3.0, level_m=None, notch_half_length_m=0.0, pressure_shapes=None):
    """Extrapolated measures at each volume (continued along the sorted volumes), with the
    LEFM crack of the same volume and the extrapolation's change (an error bound for N)."""
    out = {}
    for m in (n, n // 2):
        crack = CohesiveCrack(e_prime_pa, law, m, grading, notch_half_length_m)
        state = None
        for k in sorted(range(len(volumes)), key=lambda k: volumes[k]):
            V = volumes[k]
            # Under one load shape the sorted volumes are a path, continued from the last
            # solution. Measured shapes differ from one volume to the next: there each volume
            # is its own problem, started from the LEFM guess, so that the answer does not
            # depend on which snapshots came before (continued across shapes, Newton stalled
            # even in 1/20 steps of the volume after a snapshot whose shape had a bad bin, and
            # every later start then came from the stall; 2026-12-22). The other start is the
            # fallback; a second failure is raised.
            crack.shape = pressure_shapes[k] if pressure_shapes is not None else None
            first, second = (None, state) if pressure_shapes is not None else (state, None)
            try:
                state = crack.solve(V, first)
            except RuntimeError:
                if first is None and second is None:
                    raise
                state = crack.solve(V, second)
            out.setdefault(k, []).append(crack.measures(*state, level_m))
    rows = []
    for k, V in enumerate(volumes):
        fine, coarse = out[k]
        row = {"volume_m2": V}
        change = 0.0
        for name in fine:
            row[name] = 2.0 * fine[name] - coarse[name]
            if row[name] != 0:
                change = max(change, abs(fine[name] - coarse[name]) / abs(row[name]))
        a_k, p_k = lefm_crack(e_prime_pa, law.phi, V)
        row.update({"lefm_half_length_m": a_k, "lefm_pressure_pa": p_k, "extrapolation_change": change})
        rows.append(row)
    return rows


def self_test():
    check = Checks()
    failures = check.failures

    E = 1.0e5
    # 1. Dugdale (constant sigma_c up to delta_c): exact for a crack under p on its whole face
    #    (by superposition, as under remote tension p; Dugdale 1960, Burdekin & Stone 1966): the
    #    zone's inner end b = a cos(pi p / (2 sigma_c)) and the opening there
    #    delta(b) = (8 sigma_c b / (pi E')) ln(a / b) = delta_c (b the traction-free half-length). The law is rounded over the last
    #    eps of delta_c (RoundedDugdaleLaw), b read where delta = (1 - eps/2) delta_c; bound 2e-3
    #    at eps = 0.02, the rounding's and the discretisation's error together (measured below,
    #    and smaller at eps = 0.01).
    for eps in (0.02, 0.01):
        law = RoundedDugdaleLaw(1.0e4, 1.0e-3, eps)
        level = (1.0 - 0.5 * eps) * law.delta_n
        for V in (1e-3, 4e-3):
            r = solve_volumes(E, law, [V], level_m=level)[0]
            a, b, p = r["half_span_m"], r["half_length_at_level_m"], r["pressure_pa"]
            check(f"Dugdale eps = {eps}, V = {V:g}: b / a against cos(pi p / 2 sigma_c)", b / a,
                  math.cos(math.pi * p / (2 * law.sigma)), 2e-3)
            check(f"Dugdale eps = {eps}, V = {V:g}: 8 sigma_c b ln(a/b) / (pi E') against delta_c (1 - eps/2)",
                  8 * law.sigma * b * math.log(a / b) / (math.pi * E), level, 2e-3)
    # 1b. The notch and the load shape, by Dugdale's condition too: with a traction-free notch
    #    |x| < a0 not yet failed at its end (delta(a0) < delta_c), sigma_c acts on a0 < |x| < a only,
    #    and K_I = 0 gives acos(a0 / a) = (pi p / (2 sigma_c)) (1 + c a^2 / (2 L^2)) for the load
    #    p (1 + c x^2 / L^2) (its K_I is p sqrt(pi a) (1 + c a^2 / (2 L^2))); c = 0 and c = -0.2.
    law = RoundedDugdaleLaw(1.0e4, 1.0e-2, 0.02)
    a0 = 0.1
    for c in (0.0, -0.2):
        xs = np.linspace(0.0, 0.3, 3001)
        shape = (xs, 1.0 + c * (xs / 0.1) ** 2)
        r = solve_volumes(E, law, [3e-3], notch_half_length_m=a0, pressure_shapes=[shape])[0]
        a, p = r["half_span_m"], r["pressure_pa"]
        check(f"Dugdale with a notch, load 1 + {c} x^2/L^2: acos(a0 / a)", math.acos(a0 / a),
              math.pi * p / (2 * law.sigma) * (1.0 + c * a * a / (2 * 0.1 ** 2)), 2e-3)
        if r["traction_free_half_length_m"] > a0:
            failures.append("the notch check must stay below the notch's failure")
    # 2. Small-scale limit: with l_ch / a_K -> 0 both ends of the zone and the pressure tend to
    #    the LEFM crack of the same volume, the differences falling with l_ch / a_K (linear
    #    softening, l_ch = E' phi / sigma^2 = 10 mm; a_K from 0.1 m to 1.6 m).
    law = CohesiveLaw(1.0e4, 10.0, alpha=2.0)
    l_ch = E * law.phi / law.sigma ** 2
    volumes = [2 * math.sqrt(math.pi) * math.sqrt(E * law.phi) * a ** 1.5 / E for a in (0.1, 0.4, 1.6)]
    rows = solve_volumes(E, law, volumes)
    previous = None
    for row in rows:
        a_k = row["lefm_half_length_m"]
        gaps = (row["half_span_m"] / a_k - 1, 1 - row["traction_free_half_length_m"] / a_k,
                row["pressure_pa"] / row["lefm_pressure_pa"] - 1)
        print(f"     l_ch / a_K = {l_ch / a_k:.4f}: half span +{100 * gaps[0]:.3f} %, traction-free -{100 * gaps[1]:.3f} %, "
              f"p {100 * gaps[2]:+.3f} % against LEFM (extrapolation change {100 * row['extrapolation_change']:.3f} %)")
        if not (gaps[0] > 0 and gaps[1] > 0):
            failures.append(f"zone does not bracket a_K at l_ch / a_K = {l_ch / a_k}")
        if previous is not None and not (abs(gaps[0]) < 0.5 * abs(previous[0]) and abs(gaps[1]) < 0.5 * abs(previous[1])
                                         and abs(gaps[2]) < 0.5 * abs(previous[2])):
            failures.append(f"the gap to LEFM does not fall with l_ch / a_K at {l_ch / a_k}")
        previous = gaps
    check("l_ch / a_K = 0.0063: half span against a_K", rows[-1]["half_span_m"], rows[-1]["lefm_half_length_m"], 0.01)
    check("l_ch / a_K = 0.0063: pressure against p_K", rows[-1]["pressure_pa"], rows[-1]["lefm_pressure_pa"], 0.005)
    # 3. The extrapolation's change small against the 2 % the coupled runs are held to.
    worst = max(r["extrapolation_change"] for r in rows)
    ok = worst < 2e-3
    print(f"{'ok  ' if ok else 'FAIL'} largest change by the extrapolation {100 * worst:.3f} % (bound 0.2 %)")
    if not ok:
        failures.append("extrapolation")
    return not failures


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("numbers", nargs="*", type=float, metavar="E_PRIME PHI SIGMA_MAX V...")
    ap.add_argument("--alpha", type=float, default=2.0)
    ap.add_argument("--elements", type=int, default=400)
    ap.add_argument("--self-test", action="store_true")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    if args.self_test:
        sys.exit(0 if self_test() else 1)
    if len(args.numbers) < 4:
        ap.error("give E_PRIME_PA PHI_J_PER_M2 SIGMA_MAX_PA and at least one volume V_M2")
    e_prime, phi, sigma, *volumes = args.numbers
    for name, v in (("E'", e_prime), ("phi", phi), ("sigma_max", sigma), *(("V", v) for v in volumes)):
        if not (v > 0 and math.isfinite(v)):
            ap.error(f"{name} must be a finite number > 0, got {v}")
    if args.elements < 16 or args.elements % 2:
        ap.error(f"--elements must be even and >= 16 (the extrapolation halves it), got {args.elements}")
    rows = solve_volumes(e_prime, CohesiveLaw(sigma, phi, args.alpha), volumes, args.elements)
    if args.json:
        print(json.dumps(rows, indent=1))
        return
    for r in rows:
        print(" ".join(f"{k}={v:.7g}" for k, v in r.items()))


if __name__ == "__main__":
    main()
