"""sph.blob_analysis: fit the sinking-blob terminal speed against viscosity (log-log exponents with errors), draw figures S.7, write fit.yaml.

usage: python3 -m sph.blob_analysis OUT     (OUT holds sweep.csv from python3 -m sph.blob_sweep)

Fits log10 v = a + b log10 mu by least squares (v = mean max fluid speed over the sinking phase), with
the standard error of the slope b, over: all runs; the low-Re runs (Re < 0.1, to compare with Stokes'
exponent -1); and the low-Re runs whose end time covers 10 pressure-relaxation times mu/(rho c^2) (the slow
overdamped pressure mode of a weakly compressible fluid decays at rate rho c^2/mu; before that the flow
is not yet incompressible; the Stokes integrator's rows are incompressible by construction). Runs whose max speed exceeds 2.5 x the blob centroid speed are flagged noisy.
Both figures draw the finite-element Stokes solution v_max = FE_V_MU / mu (sph.blob_sweep.FE_V_MU) as the reference. Also the seed's straight line v = A (1/mu)^0.5 + B. Writes OUT/fit.yaml,
OUT/figure_S7.png (v against (1/mu)^0.5, error bars = std over the phase) and OUT/figure_S7_loglog.png.
"""
import csv
import math
import os
import sys

import numpy as np

from sph.blob_sweep import FE_V_MU

RHO, C = 1000.0, 5.0       # kg/m^2 (2D), m/s: fluid rest density and the scene's sound speed (runs may override c)
RE_LOW = 0.1
K_RELAX = 10.0         # pressure relaxed: t_end >= K_RELAX mu/(rho c^2) (the mu = 1 run settles to 1 % by ~9)
NOISE_RATIO = 2.5      # v_max > this x the blob centroid speed: v_max is not the blob's (velocity noise)


def load(out):
    rows = []
    with open(os.path.join(out, "sweep.csv")) as f:
        for r in csv.DictReader(f):
            try:
                v = float(r["v_mean_m_s"])
            except (KeyError, ValueError):
                v = float("nan")
            if r["status"] != "ok" or not v > 0:
                print(f"skipping mu = {r['mu_Pa_s']} Pa s: status {r['status']!r}")
                continue
            mu = float(r["mu_Pa_s"])
            stokes = r.get("integrator", "").startswith("stokes")
            c = C if stokes else float(r.get("sound_speed_m_s") or C)  # older sweep.csv files have no such column
            rows.append(dict(mu=mu, v=v, sd=float(r["v_std_m_s"]), Re=float(r["Re"]), t_end=float(r["t_end_s"]),
                             vc=float(r["v_centroid_m_s"]),
                             rise=float(r["rise_last20_pct"]),
                             noisy=float(r["v_centroid_m_s"]) > 0 and v > NOISE_RATIO * float(r["v_centroid_m_s"]),
                             c=c, implicit=r.get("viscosity_step", "explicit") == "implicit", stokes=stokes,
                             relaxed=stokes or float(r["t_end_s"]) >= K_RELAX * mu / (RHO * c * c)))
    rows.sort(key=lambda r: r["mu"])
    return rows


def linfit(x, y):
    """Least squares y = a + b x: a, b, standard error of b (and of a), n. SE is nan for n < 3."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    n = len(x)
    if n < 2:
        return dict(n=n, a=float("nan"), b=float("nan"), se_b=float("nan"), se_a=float("nan"), r2=float("nan"))
    xm, ym = x.mean(), y.mean()
    sxx = float(np.sum((x - xm) ** 2))
    b = float(np.sum((x - xm) * (y - ym)) / sxx)
    a = float(ym - b * xm)
    res = y - (a + b * x)
    ss_tot = float(np.sum((y - ym) ** 2))
    r2 = 1.0 - float(np.sum(res ** 2)) / ss_tot if ss_tot > 0 else float("nan")
    if n > 2:
        s2 = float(np.sum(res ** 2)) / (n - 2)
        se_b, se_a = math.sqrt(s2 / sxx), math.sqrt(s2 * (1.0 / n + xm * xm / sxx))
    else:
        se_b = se_a = float("nan")
    return dict(n=n, a=a, b=b, se_b=se_b, se_a=se_a, r2=r2)


def loglog(rows):
    return linfit([math.log10(r["mu"]) for r in rows], [math.log10(r["v"]) for r in rows])


def yaml_value(v):
    if isinstance(v, float):
        return "null" if math.isnan(v) else f"{v:.6g}"
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(yaml_value(x) for x in v) + "]"
    return str(v)


def write_fit_yaml(path, fits, seed, local, rows, verdict):
    lines = ["# sinking-blob viscosity sweep: fits of the terminal speed v [m/s] against mu [Pa s] (sph.blob_analysis)",
             "# loglog fits: log10 v = intercept + exponent log10 mu; exponent_se = standard error of the slope"]
    for key, (desc, f, sel) in fits.items():
        lines += [f"{key}:", f"  description: \"{desc}\"", f"  points: {f['n']}",
                  f"  viscosities_Pa_s: {yaml_value([r['mu'] for r in sel])}",
                  f"  exponent: {yaml_value(f['b'])}", f"  exponent_se: {yaml_value(f['se_b'])}",
                  f"  intercept: {yaml_value(f['a'])}", f"  r_squared: {yaml_value(f['r2'])}"]
    lines += ["seed_line:  # v = slope (1/mu)^0.5 + offset, least squares over all runs",
              f"  slope_m_s_Pa05_s05: {yaml_value(seed['b'])}", f"  slope_se: {yaml_value(seed['se_b'])}",
              f"  offset_m_s: {yaml_value(seed['a'])}", f"  r_squared: {yaml_value(seed['r2'])}",
              "local_exponents:  # d log v / d log mu between neighbouring viscosities"]
    for (m0, m1, s, sc) in local:
        lines.append(f"  - {{mu_from: {m0:g}, mu_to: {m1:g}, exponent: {s:.4g}, exponent_centroid: {sc:.4g}}}")
    lines.append("runs:")
    for r in rows:
        lines.append(f"  - {{mu_Pa_s: {r['mu']:g}, v_m_s: {r['v']:.6g}, v_std_m_s: {r['sd']:.3g}, Re: {r['Re']:.4g}, "
                     f"v_centroid_m_s: {r['vc']:.4g}, pressure_relaxed: {yaml_value(r['relaxed'])}, noisy: {yaml_value(r['noisy'])}, rise_last20_pct: {r['rise']:.3g}}}")
    lines.append(f"verdict: \"{verdict}\"")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def figures(out, rows, fits, seed):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    mu = np.array([r["mu"] for r in rows])
    v = np.array([r["v"] for r in rows])
    sd = np.array([r["sd"] for r in rows])
    x = (1.0 / mu) ** 0.5
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    ax.errorbar(x, v * 1e3, yerr=sd * 1e3, fmt="o", color="C0", ecolor="k", capsize=4, label="SPH (error bar: std over sinking phase)")
    xs = np.linspace(0.0, x.max() * 1.05, 200)
    # the fit in the axis' unit: v [mm/s] = A [mm/s (Pa s)^0.5] (1/mu)^0.5 + B [mm/s]
    ax.plot(xs, FE_V_MU * xs ** 2 * 1e3, "k:", lw=1.2, label=f"FE Stokes solution, v = {FE_V_MU:.4g} Pa m / mu")
    ax.plot(xs, (seed["a"] + seed["b"] * xs) * 1e3, "C3-",
            label=f"best fit v = {seed['b'] * 1e3:.3g} mm/s (Pa s)$^{{0.5}}$ $(1/\\mu)^{{0.5}}$ "
                  f"{seed['a'] * 1e3:+.2g} mm/s  (R² = {seed['r2']:.3f})")
    for xi, vi, m in zip(x, v, mu):
        if xi > 5.0:
            ax.annotate(f"mu = {m:g}", (xi, vi * 1e3), textcoords="offset points", xytext=(-8, 8), ha="right", fontsize=8)
    small = x <= 5.0
    if small.sum() >= 2:   # zoom on the viscous runs, invisible at the main scale
        ins = ax.inset_axes([0.42, 0.3, 0.33, 0.38])
        ins.errorbar(x[small], v[small] * 1e3, yerr=sd[small] * 1e3, fmt="o", color="C0", ecolor="k", capsize=3)
        xz = np.linspace(0.0, x[small].max() * 1.1, 50)
        ins.plot(xz, (seed["a"] + seed["b"] * xz) * 1e3, "C3-")
        ins.plot(xz, FE_V_MU * xz ** 2 * 1e3, "k:", lw=1.0)
        ins.set_xlim(-0.1 * x[small].max(), x[small].max() * 1.15)
        ins.set_ylim(-0.1 * v[small].max() * 1e3, 1.6 * v[small].max() * 1e3)
        top = 1.6 * v[small].max() * 1e3
        order = np.argsort(x[small])
        for k, i in enumerate(order):   # labels stacked down from the top, arrows to the points
            xi, vi, m = x[small][i], v[small][i] * 1e3, mu[small][i]
            ins.annotate(f"mu = {m:g}", (xi, vi), xytext=(xi + 0.04 * x[small].max(), top * (0.88 - 0.16 * k)),
                         fontsize=7, arrowprops=dict(arrowstyle="-", lw=0.5, color="0.4"))
        ins.set_title("zoom, mu >= %g Pa s" % mu[small].min(), fontsize=8)
        ins.set_xlabel(r"$(1/\mu)^{0.5}$ [(Pa s)$^{-0.5}$]", fontsize=7, labelpad=1)
        ins.set_ylabel("max velocity [mm/s]", fontsize=7, labelpad=1)
        ins.tick_params(labelsize=7)
        ins.grid(alpha=0.3)
    ax.set_xlabel(r"$(1/\mu)^{0.5}$  [(Pa s)$^{-0.5}$]")
    ax.set_ylabel("max velocity [mm/s]")
    ax.set_title("S.7: terminal (max) speed of the sinking blob")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "figure_S7.png"), dpi=150)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(6.8, 5.0))
    stokes = np.array([r["stokes"] for r in rows])
    relaxed = np.array([r["relaxed"] for r in rows]) & ~stokes
    if stokes.any():
        ax.plot(mu[stokes], v[stokes], "D", color="C4", ms=7, label="SPH, Stokes integrator (t = 0 solve)")
    if relaxed.any():
        ax.errorbar(mu[relaxed], v[relaxed], yerr=sd[relaxed], fmt="o", color="C0", capsize=3,
                    label="SPH, inertial integrator, pressure relaxed")
    relaxed = relaxed | stokes
    if (~relaxed).any():
        ax.errorbar(mu[~relaxed], v[~relaxed], yerr=sd[~relaxed], fmt="s", mfc="none", color="C1", capsize=3,
                    label=r"SPH, $t_{end} < %g\,\mu/(\rho c^2)$ (pressure not relaxed)" % K_RELAX)
    vc = np.array([r["vc"] for r in rows])
    ok = vc > 0
    ax.plot(mu[ok], vc[ok], "x", color="0.4", ms=7, label="blob centroid speed (from snapshots)")
    for m, vi, r in zip(mu, v, rows):
        note = f"Re = {r['Re']:.2g}" + (" (v_max = noise;\n blob: Re = %.2g)" % (RHO * r["vc"] * 1.5e-4 / m) if r["noisy"] else "")
        ax.annotate(note, (m, vi), textcoords="offset points", xytext=(7, 3), fontsize=8)
    ms = np.logspace(math.log10(mu.min()) - 0.3, math.log10(mu.max()) + 0.3, 50)
    f = fits["fit_all"][1]
    ax.plot(ms, 10 ** (f["a"] + f["b"] * np.log10(ms)), "k-", lw=1, label=f"fit, all: slope {f['b']:.3f} ± {f['se_b']:.3f}")
    low = fits["fit_low_re"][1]
    anchor = fits["fit_low_re_relaxed"][2] or fits["fit_low_re"][2] or rows
    rel = fits["fit_low_re_relaxed"][1]
    # The relaxed low-Re fit is drawn only when it is over other runs than the low-Re fit (when every
    # low-Re run relaxed its pressure the two are one fit, listed once).
    same = [r["mu"] for r in fits["fit_low_re_relaxed"][2]] == [r["mu"] for r in fits["fit_low_re"][2]]
    if rel["n"] >= 2 and not same:
        ax.plot(ms, 10 ** (rel["a"] + rel["b"] * np.log10(ms)), "C0-", lw=0.8, alpha=0.7,
                label=f"fit, Re < {RE_LOW:g}, relaxed: slope {rel['b']:.3f} ± {rel['se_b']:.3f}")
    m0 = 10 ** np.mean([math.log10(r["mu"]) for r in anchor])
    v0 = 10 ** np.mean([math.log10(r["v"]) for r in anchor])
    if low["n"] >= 2:
        ax.plot(ms, 10 ** (low["a"] + low["b"] * np.log10(ms)), "C2-", lw=1.2,
                label=f"fit, Re < {RE_LOW:g}" + (" (all pressure-relaxed)" if same else "")
                      + f": slope {low['b']:.3f} ± {low['se_b']:.3f}")
    ax.plot(ms, FE_V_MU / ms, "k--", lw=1.0, label=f"FE Stokes solution: v = {FE_V_MU:.4g} Pa m / mu")
    ax.plot(ms, v0 * (ms / m0) ** -0.5, "C3--", lw=1.2, label="seed slope -1/2")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_ylim(min(v.min(), vc[ok].min() if ok.any() else v.min()) / 30, v.max() * 30)
    ax.set_xlabel(r"viscosity $\mu$ [Pa s]")
    ax.set_ylabel("max velocity [m/s]")
    ax.set_title("S.7 (log-log): terminal speed against viscosity")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "figure_S7_loglog.png"), dpi=150)
    plt.close(fig)


def main(out):
    rows = load(out)
    if len(rows) < 2:
        sys.exit(f"{out}: fewer than two usable runs in sweep.csv")
    low = [r for r in rows if r["Re"] < RE_LOW]
    low_relaxed = [r for r in low if r["relaxed"]]
    fits = {"fit_all": ("all runs", loglog(rows), rows),
            "fit_low_re": (f"Re < {RE_LOW:g}", loglog(low), low),
            "fit_low_re_relaxed": (f"Re < {RE_LOW:g} and t_end >= {K_RELAX:g} mu/(rho c^2)", loglog(low_relaxed), low_relaxed)}
    with_vc = [r for r in rows if r["vc"] > 0]
    fits["fit_centroid_all"] = ("all runs, blob centroid speed instead of max speed",
                                linfit([math.log10(r["mu"]) for r in with_vc], [math.log10(r["vc"]) for r in with_vc]), with_vc)
    seed = linfit([(1.0 / r["mu"]) ** 0.5 for r in rows], [r["v"] for r in rows])
    local = [(a["mu"], b["mu"], math.log10(b["v"] / a["v"]) / math.log10(b["mu"] / a["mu"])) for a, b in zip(rows, rows[1:])]
    local_c = [math.log10(b["vc"] / a["vc"]) / math.log10(b["mu"] / a["mu"]) if a["vc"] > 0 and b["vc"] > 0 else float("nan")
               for a, b in zip(rows, rows[1:])]
    print("| mu [Pa s] | v [m/s] | std [m/s] | Re | v centroid [m/s] | pressure relaxed | noisy | rise last 20 % [%] |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['mu']:g} | {r['v']:.4g} | {r['sd']:.2g} | {r['Re']:.3g} | {r['vc']:.3g} | "
              f"{'yes' if r['relaxed'] else 'no'} | {'YES' if r['noisy'] else 'no'} | {r['rise']:.2f} |")
    for key, (desc, f, sel) in fits.items():
        print(f"{key} ({desc}, {f['n']} points): exponent {f['b']:.4f} +- {f['se_b']:.4f} (R^2 {f['r2']:.4f})")
    print(f"seed line v = A (1/mu)^0.5 + B: A = {seed['b']:.4g} +- {seed['se_b']:.2g}, B = {seed['a']:.3g} m/s, R^2 = {seed['r2']:.4f}")
    for (m0, m1, s), sc in zip(local, local_c):
        print(f"  local exponent {m0:g} -> {m1:g} Pa s: {s:.3f} (blob centroid speed: {sc:.3f})")
    by_mu = {r["mu"]: r for r in rows}
    half = [f"{m0:g}-{m1:g} Pa s" + ("" if by_mu[m0]["relaxed"] and by_mu[m1]["relaxed"] else
                                     " (a run there had not relaxed its pressure: a compressibility artifact)")
            for m0, m1, s in local if abs(s + 0.5) <= 0.15]
    f_rel = fits["fit_low_re_relaxed"][1]
    f_all, f_low = fits["fit_all"][1], fits["fit_low_re"][1]
    consistent = abs(f_all["b"] + 0.5) <= 2 * f_all["se_b"] if f_all["se_b"] == f_all["se_b"] else False
    verdict = (f"The seed's v ~ (1/mu)^0.5 {'is' if consistent else 'is NOT'} consistent with the whole sweep "
               f"(exponent {f_all['b']:.3f} +- {f_all['se_b']:.3f}); at Re < {RE_LOW:g} the exponent is "
               f"{f_low['b']:.3f} +- {f_low['se_b']:.3f}, and {f_rel['b']:.3f} +- {f_rel['se_b']:.3f} over the "
               f"{f_rel['n']} of them whose pressure relaxed (Stokes: -1). A local exponent within 0.15 of -1/2 occurs "
               + (f"only between {', '.join(half)}." if half else "between no neighbouring viscosities."))
    print(verdict)
    write_fit_yaml(os.path.join(out, "fit.yaml"), fits, seed, [l + (c,) for l, c in zip(local, local_c)], rows, verdict)
    figures(out, rows, fits, seed)
    print(f"wrote {out}/fit.yaml, {out}/figure_S7.png, {out}/figure_S7_loglog.png")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
