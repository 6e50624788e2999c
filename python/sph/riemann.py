# sph.riemann: exact solution of the ideal-gas Riemann problem (Toro 2009, ch. 4) in numpy, independent of the C++ sph::ExactRiemannSolver, and the L1 errors of shock-tube runs against it.
"""Exact ideal-gas Riemann solution.

ExactRiemann is a pure-numpy exact solver of the 1D Euler Riemann problem for an ideal gas,
after E. F. Toro (2009), "Riemann Solvers and Numerical Methods for Fluid Dynamics", 3rd ed.,
ch. 4 (pressure function sec. 4.2, sampling sec. 4.5). It is written separately from the C++
sph::ExactRiemannSolver (it finds p* by bisection, not Newton iteration) so the two cross-check.
riemann_problem_from_header reads the problem a Sod snapshot's /Header carries; l1_errors gives the
volume-weighted L1 errors of particle fields against the solution.

python3 -m sph.riemann runs a self-check against Toro's Tables 4.1/4.3.
"""
import numpy as np

# The project's Sod problem: (rho, u, p) left | right, gamma, x0.
SOD_LEFT = (1.0, 0.0, 1.0)
SOD_RIGHT = (0.25, 0.0, 0.1795)
SOD_GAMMA = 1.4
SOD_X0 = 0.0


def riemann_problem_from_header(header):
    """(left, right, gamma, x0) from RiemannLeft/RiemannRight/Gamma/RiemannX0 header attributes,
    each defaulting to the project's Sod problem."""
    def triple(key, default):
        if key not in header:
            return default
        v = np.asarray(header[key], dtype=float).ravel()
        if v.size != 3:
            raise ValueError(f"header attribute {key} must hold [rho, u, p], got {v}")
        return tuple(float(c) for c in v)

    left = triple("RiemannLeft", SOD_LEFT)
    right = triple("RiemannRight", SOD_RIGHT)
    gamma = float(np.asarray(header.get("Gamma", SOD_GAMMA)).ravel()[0])
    x0 = float(np.asarray(header.get("RiemannX0", SOD_X0)).ravel()[0])
    return left, right, gamma, x0


class ExactRiemann:
    """Exact solution of the ideal-gas Riemann problem; left/right are (rho, u, p)."""

    def __init__(self, left, right, gamma=SOD_GAMMA, x0=SOD_X0):
        (rl, ul, pl), (rr, ur, pr) = [tuple(float(v) for v in s) for s in (left, right)]
        if min(rl, pl, rr, pr) <= 0.0 or not np.all(np.isfinite([rl, ul, pl, rr, ur, pr, x0])):
            raise ValueError("densities and pressures must be positive and finite")
        if not gamma > 1.0:
            raise ValueError("gamma must be > 1")
        self.left, self.right, self.gamma, self.x0 = (rl, ul, pl), (rr, ur, pr), float(gamma), float(x0)
        g = self.gamma
        self.cl, self.cr = np.sqrt(g * pl / rl), np.sqrt(g * pr / rr)
        if 2.0 * (self.cl + self.cr) / (g - 1.0) <= ur - ul:
            raise ValueError("the initial data generate vacuum (pressure positivity condition)")

        def f_side(p, rk, pk, ck):
            if p > pk:  # shock: Rankine-Hugoniot
                a, b = 2.0 / ((g + 1.0) * rk), (g - 1.0) / (g + 1.0) * pk
                return (p - pk) * np.sqrt(a / (p + b))
            return 2.0 * ck / (g - 1.0) * ((p / pk) ** ((g - 1.0) / (2.0 * g)) - 1.0)  # isentrope

        def f(p):
            return f_side(p, rl, pl, self.cl) + f_side(p, rr, pr, self.cr) + ur - ul

        # f increases monotonically from f(0+) < 0: bisection in log p to round-off.
        lo, hi = 1e-200 * min(pl, pr), max(pl, pr)
        while f(hi) < 0.0:
            lo, hi = hi, 2.0 * hi
        for _ in range(400):
            mid = np.sqrt(lo * hi) if hi / lo > 4.0 else 0.5 * (lo + hi)
            if mid <= lo or mid >= hi:
                break
            lo, hi = (mid, hi) if f(mid) < 0.0 else (lo, mid)
        self.p_star = 0.5 * (lo + hi)
        ps = self.p_star
        self.u_star = 0.5 * (ul + ur) + 0.5 * (f_side(ps, rr, pr, self.cr) - f_side(ps, rl, pl, self.cl))
        q = (g - 1.0) / (g + 1.0)

        def rho_star(rk, pk):
            r = ps / pk
            return rk * (r + q) / (q * r + 1.0) if r > 1.0 else rk * r ** (1.0 / g)

        self.rho_star_left, self.rho_star_right = rho_star(rl, pl), rho_star(rr, pr)
        # wave speeds: left head/tail, contact, right tail/head
        def shock_speed(uk, ck, pk, sign):
            return uk + sign * ck * np.sqrt((g + 1.0) / (2.0 * g) * ps / pk + (g - 1.0) / (2.0 * g))

        if ps > pl:
            self._sl = (shock_speed(ul, self.cl, pl, -1.0),) * 2
        else:
            self._sl = (ul - self.cl, self.u_star - self.cl * (ps / pl) ** ((g - 1.0) / (2.0 * g)))
        if ps > pr:
            self._sr = (shock_speed(ur, self.cr, pr, +1.0),) * 2
        else:
            self._sr = (self.u_star + self.cr * (ps / pr) ** ((g - 1.0) / (2.0 * g)), ur + self.cr)

    def waves(self, t):
        """Positions (left head, left tail, contact, right tail, right head) at time t."""
        s = (self._sl[0], self._sl[1], self.u_star, self._sr[0], self._sr[1])
        return tuple(self.x0 + v * t for v in s)

    def sample(self, x, t):
        """(rho, u, p, e) arrays at positions x and time t >= 0 (t = 0: the initial data)."""
        if not t >= 0.0:
            raise ValueError("t must be >= 0")
        g = self.gamma
        (rl, ul, pl), (rr, ur, pr) = self.left, self.right
        x = np.asarray(x, dtype=float)
        if t == 0.0:
            lft = x < self.x0
            rho, u, p = (np.where(lft, a, b) for a, b in zip(self.left, self.right))
            return rho, u, p, p / ((g - 1.0) * rho)
        s = (x - self.x0) / t
        rho, u, p = np.empty_like(s), np.empty_like(s), np.empty_like(s)

        def put(mask, r, v, pp):
            rho[mask], u[mask], p[mask] = r, v, pp

        left_side = s <= self.u_star
        put(left_side & (s < self._sl[0]), rl, ul, pl)
        put(left_side & (s >= self._sl[1]), self.rho_star_left, self.u_star, self.p_star)
        fan = left_side & (s >= self._sl[0]) & (s < self._sl[1])
        sf = s[fan]
        c = 2.0 / (g + 1.0) * (self.cl + 0.5 * (g - 1.0) * (ul - sf))
        rho[fan] = rl * (c / self.cl) ** (2.0 / (g - 1.0))
        u[fan] = 2.0 / (g + 1.0) * (self.cl + 0.5 * (g - 1.0) * ul + sf)
        p[fan] = pl * (c / self.cl) ** (2.0 * g / (g - 1.0))
        right_side = ~left_side
        put(right_side & (s > self._sr[1]), rr, ur, pr)
        put(right_side & (s <= self._sr[0]), self.rho_star_right, self.u_star, self.p_star)
        fan = right_side & (s > self._sr[0]) & (s <= self._sr[1])
        sf = s[fan]
        c = 2.0 / (g + 1.0) * (self.cr - 0.5 * (g - 1.0) * (ur - sf))
        rho[fan] = rr * (c / self.cr) ** (2.0 / (g - 1.0))
        u[fan] = 2.0 / (g + 1.0) * (-self.cr + 0.5 * (g - 1.0) * ur + sf)
        p[fan] = pr * (c / self.cr) ** (2.0 * g / (g - 1.0))
        return rho, u, p, p / ((g - 1.0) * rho)


def l1_errors(x, mass, rho, u, p, e, exact, t, xmin, xmax):
    """Volume-weighted L1 errors sum V_i |f_i - f_exact(x_i)| / sum V_i, V_i = m_i / rho_i, over
    particles with xmin < x < xmax. Returns dict density, velocity, pressure, internal_energy,
    particles."""
    x, mass, rho, u, p, e = (np.asarray(a, dtype=float) for a in (x, mass, rho, u, p, e))
    sel = (x > xmin) & (x < xmax)
    if not np.any(sel):
        raise ValueError(f"no particle in the window ({xmin}, {xmax})")
    vol = mass[sel] / rho[sel]
    ref = exact.sample(x[sel], t)
    names = ("density", "velocity", "pressure", "internal_energy")
    out = {n: float(np.sum(vol * np.abs(f[sel] - r)) / np.sum(vol)) for n, f, r in zip(names, (rho, u, p, e), ref)}
    out["particles"] = int(np.count_nonzero(sel))
    return out


def _selftest():
    """Check against Toro (2009) Tables 4.1/4.3 (gamma 1.4) and the project's Sod numbers, to half
    a unit in the last published digit."""
    def close(value, published):
        decimals = len(published.split(".")[1])
        assert abs(value - float(published)) <= 0.5 * 10.0 ** -decimals, (value, published)

    toro = [((1.0, 0.0, 1.0), (0.125, 0.0, 0.1), ("0.30313", "0.92745", "0.42632", "0.26557")),
            ((1.0, -2.0, 0.4), (1.0, 2.0, 0.4), ("0.00189", "0.00000", "0.02185", "0.02185")),
            ((1.0, 0.0, 1000.0), (1.0, 0.0, 0.01), ("460.894", "19.5975", "0.57506", "5.99924")),
            ((1.0, 0.0, 0.01), (1.0, 0.0, 100.0), ("46.0950", "-6.19633", "5.99242", "0.57511"))]
    for left, right, ref in toro:
        s = ExactRiemann(left, right, 1.4, 0.0)
        for value, published in zip((s.p_star, s.u_star, s.rho_star_left, s.rho_star_right), ref):
            close(value, published)
    s = ExactRiemann(SOD_LEFT, SOD_RIGHT, SOD_GAMMA, SOD_X0)
    for value, published in zip((s.p_star, s.u_star, s.rho_star_left, s.rho_star_right),
                                ("0.429346", "0.673103", "0.546663", "0.457328")):
        close(value, published)
    for value, published in zip(s.waves(0.2), ("-0.23664", "-0.07510", "0.13462", "0.29695", "0.29695")):
        close(value, published)
    print("sph.riemann self-test passed: p* = %.9g u* = %.9g" % (s.p_star, s.u_star))


if __name__ == "__main__":
    _selftest()
