#!/usr/bin/python3
"""Fits the continuum damage material of `fe2dem macro` (Material/Model = damage, fem/materials/
damage.h) to a homogenised uniaxial-stress curve in tension, writes the fitted parameters as a
.prm fragment to include in the job's `subsection Material`, and plots the fit.

usage: /usr/bin/python3 scripts/calibrate_damage.py TENSION.csv [--compression COMPRESSION.csv]
           [--healed HEALED.csv --healing-strain EH [--healed ... --healing-strain ...]
            [--healing-model residual|phase] [--skeleton held|damaging|strengthened]]
           [--prm FILE.prm] [--plot FILE.png]
TENSION.csv, COMPRESSION.csv: curves of `fe2dem curves` (curves_<path>.csv of a uniaxial-stress
path; several samples of one size give the mean, which is fitted, and the band, which is drawn),
with columns control_strain and control_stress (tension positive) and, where present, the strain
components eps_xx, eps_yy, eps_zz (for Poisson's ratio).

The law's uniaxial curve, in the stress above the confinement s0 (the stress at zero strain):
  s - s0 = E e (1 - w(e)),  1 - w = 1 (e <= k0), exp(-(e - k0)/kp) (k0 < e <= kp),
                                  (kp/e) exp(-(kp - k0)/kp - (e - kp)/ks) (e > kp)
E, k0, kp and ks are fitted by least squares; Poisson's ratio from the first increment's lateral
strains. With its default (energy) equivalent strain the law is symmetric in tension and
compression: given a compression curve, the script says by how much its peak differs from that
law's prediction (Mazars' equivalent strain, docs/fem.md, is stronger in compression).

HEALED.csv: the same loading healed at the control strain EH (a healing path of fe2dem curves);
given several times (--healed A --healing-strain EA --healed B --healing-strain EB ...), one
healed law is fitted through all (two healing states pin how much of it is the phase and how
much the strengthened skeleton), with --fit-decay also its Healing decay strain k_eta: a point
healed at EH heals eta exp(-EH / k_eta).
--skeleton (phase model; the law's Healed skeleton): held (default), the old skeleton's
(1 - d) E e below; damaging, E e (1 - w(e)) with the virgin law, so that a healed point can fail
again; strengthened, (1 - d) E e (1 - w_healed(e)) / (1 - w_healed(EH)), losing stiffness from
d as the healed law does since EH (its contacts strengthened by the healing, as the DEM's): the
healed point peaks and fails again.
eta (Healing fraction) and the healed k0, kp, ks are fitted to the curve past EH, with E and the
virgin parameters from TENSION.csv and d = d(EH), for the law's Healing model:
  residual (residual damage): the damage drops to d_r = (1 - eta) d and restarts its softening,
      s - s0 = (1 - d_r) E e (1 - w_healed(e))             (a stress jump at EH)
  phase (healed phase): a stress-free phase of stiffness eta d E forms at EH,
      s - s0 = (1 - d) E e + eta d E (e - EH) (1 - w_healed(e - EH))
The script says how the healed curve's first slope compares with the law's.
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from scipy.optimize import least_squares


def one_minus_w(e, k0, kp, ks):
    e = np.abs(e)
    out = np.ones_like(e)
    hardening = (e > k0) & (e <= kp)
    out[hardening] = np.exp(-(e[hardening] - k0) / kp)
    soft = e > kp
    out[soft] = kp / e[soft] * np.exp(-(kp - k0) / kp - (e[soft] - kp) / ks)
    return out


def law(e, E, k0, kp, ks):
    return E * e * one_minus_w(e, k0, kp, ks)


def read(path):
    data = np.genfromtxt(path, delimiter=",", names=True)
    for column in ("control_strain", "control_stress"):
        if column not in data.dtype.names:
            raise SystemExit(f"{path}: no column {column}: not a uniaxial curve of fe2dem curves")
    return data


def fit(strain, stress):
    """E, k0, kp, ks of the law through (strain, stress - s0), strain >= 0."""
    first = np.argmax(strain > 0)
    E0 = stress[first] / strain[first]
    peak = np.argmax(stress)
    kp0 = strain[peak] if peak > first else strain[-1]
    guess = [np.log(E0), np.log(0.3 * kp0), np.log(0.7 * kp0), np.log(max(strain[-1] - kp0, kp0))]

    def parameters(x):  # logs keep them positive; kp = k0 + a keeps k0 < kp
        E, k0, a, ks = np.exp(x)
        return E, k0, k0 + a, ks

    scale = max(np.max(np.abs(stress)), 1e-300)
    result = least_squares(lambda x: (law(strain, *parameters(x)) - stress) / scale, guess,
                           method="lm", xtol=1e-14, ftol=1e-14, max_nfev=20000)
    return parameters(result.x)


def healed_model(E, d, eh, phase, skeleton="held", virgin=None):
    """The healed curve s - s0 of a point healed at the strain eh and damage d, as a function of
    (e, eta, k0, kp, ks): phase, the healed-phase model, else the residual-damage one; skeleton
    (phase model): held, damaging (with the virgin (k0, kp, ks)) or strengthened."""
    def model(e, eta, k0, kp, ks):
        if phase:
            if skeleton == "damaging":
                old = law(e, E, *virgin)
            elif skeleton == "strengthened":  # the history of a monotonic path: its largest e
                intact = one_minus_w(np.maximum.accumulate(np.maximum(e, eh)), k0, kp, ks)
                old = (1 - d) * intact / one_minus_w(np.array([eh]), k0, kp, ks)[0] * E * e
            else:
                old = (1 - d) * E * e
            return old + eta * d * law(e - eh, E, k0, kp, ks)
        return (1 - (1 - eta) * d) * law(e, E, k0, kp, ks)
    return model


def healed_parameters(x):
    eta = 1 / (1 + np.exp(-x[0]))  # in (0, 1)
    k0, a, ks = np.exp(x[1:4])
    return eta, k0, k0 + a, ks


def fit_healed(strain, stress, E, d, eh, phase, skeleton="held", virgin=None):
    """eta, k0, kp, ks healed through the curve past the healing strain eh (s - s0), where the
    virgin damage is d (healed_model says the rest), and the model."""
    model = healed_model(E, d, eh, phase, skeleton, virgin)
    peak = np.argmax(stress)
    kp0 = strain[peak] if peak > 0 else strain[-1]
    if phase:  # the phase's parameters are strains since eh
        strain_scale = strain - eh
        kp0 = max(kp0 - eh, strain_scale[-1] / 2)
    else:
        strain_scale = strain
    scale = max(np.max(np.abs(stress)), 1e-300)
    best = None
    starts = [(eta0, f * strain_scale[0], kp0) for eta0 in (0.2, 0.5, 0.8) for f in (0.8, 1.5)]
    if skeleton == "strengthened":  # the law also acts on the total strain: its peak's scale
        starts += [(eta0, f * eh, g * strain[peak]) for eta0 in (0.2, 0.5, 0.8)
                   for f in (0.01, 0.2, 0.5) for g in (0.7, 1.0, 1.4)]
    for eta0, k00, kp_start in starts:  # the logistic's flat ends, the kinks: several starts
        guess = [np.log(eta0 / (1 - eta0)), np.log(k00),
                 np.log(max(kp_start - k00, 0.1 * strain_scale[0])), np.log(kp_start)]
        with np.errstate(over="ignore", invalid="ignore"):  # the search's far excursions
            r = least_squares(lambda x: (model(strain, *healed_parameters(x)) - stress) / scale,
                              guess, method="lm", xtol=1e-14, ftol=1e-14, max_nfev=20000)
        if best is None or r.cost < best.cost:
            best = r
    return healed_parameters(best.x), model


def fit_healed_jointly(curves, E, phase, skeleton, virgin, start, decay=False):
    """eta, k0, kp, ks (and, with @p decay, the Healing decay strain k_eta of eta exp(-eh /
    k_eta), else None) through several healed curves at once, each (strain, stress, d, eh) past
    its healing strain, from the single curve fit @p start (eta, k0, kp, ks)."""
    models = [healed_model(E, d, eh, phase, skeleton, virgin) for _, _, d, eh in curves]
    scale = max(np.max(np.abs(c[1])) for c in curves)

    def residuals(x):
        eta, k0, kp, ks = healed_parameters(x)
        k_eta = np.exp(x[4]) if decay else np.inf
        return np.concatenate([(m(e, eta * np.exp(-eh / k_eta), k0, kp, ks) - s) / scale
                               for m, (e, s, _, eh) in zip(models, curves)])

    best = None
    _, k0, kp, ks = start
    for eta0 in (min(start[0], 0.95), 0.2, 0.5):  # the first curve's eta, and two others
        for k_eta0 in ((0.5, 2.0, 8.0) if decay else (None,)):  # in units of the largest eh
            guess = [np.log(eta0 / (1 - eta0)), np.log(k0), np.log(kp - k0), np.log(ks)]
            if decay:
                guess.append(np.log(k_eta0 * max(c[3] for c in curves)))
            with np.errstate(over="ignore", invalid="ignore"):
                r = least_squares(residuals, guess, method="lm", xtol=1e-14, ftol=1e-14,
                                  max_nfev=20000)
            if best is None or r.cost < best.cost:
                best = r
    return healed_parameters(best.x), (float(np.exp(best.x[4])) if decay else None), models


def poisson(data):
    names = data.dtype.names
    components = [c for c in ("eps_xx", "eps_yy", "eps_zz") if c in names]
    if len(components) < 3:
        return None
    row = np.argmax(np.abs(data["control_strain"]) > 0)
    e = np.array([data[c][row] for c in components])
    axial = np.argmax(np.abs(e))
    lateral = np.delete(e, axial)
    return float(-np.mean(lateral) / e[axial])


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    parser.add_argument("tension")
    parser.add_argument("--compression")
    parser.add_argument("--healed", action="append",
                        help="the tension curve healed at --healing-strain (twice, with two "
                             "healing strains: one healed law fitted through both)")
    parser.add_argument("--healing-strain", type=float, action="append")
    parser.add_argument("--fit-decay", action="store_true",
                        help="with two or more healed curves: fit the Healing decay strain k_eta "
                             "too (a point healed at eh heals eta exp(-eh / k_eta))")
    parser.add_argument("--healing-model", choices=("residual", "phase"), default="residual",
                        help="the law's Healing model to fit (residual damage or healed phase)")
    parser.add_argument("--skeleton", choices=("held", "damaging", "strengthened"),
                        default="held",
                        help="healed phase: the old skeleton held at its damage, damaging on "
                             "with the virgin law, or losing stiffness from it as the healed "
                             "law does since healing (Healed skeleton)")
    parser.add_argument("--prm", default="damage_fit.prm")
    parser.add_argument("--plot", default="damage_fit.png")
    args = parser.parse_args()
    if len(args.healed or []) != len(args.healing_strain or []):
        parser.error("--healed and --healing-strain go together")
    if args.fit_decay and len(args.healed or []) < 2:
        parser.error("--fit-decay needs two healed curves at least")

    data = read(args.tension)
    strain, stress = data["control_strain"], data["control_stress"]
    s0 = stress[np.argmin(np.abs(strain))]
    keep = strain >= 0
    E, k0, kp, ks = fit(strain[keep], stress[keep] - s0)
    nu = poisson(data)
    fitted = law(strain[keep], E, k0, kp, ks)
    peak = np.max(stress[keep] - s0)
    rms = np.sqrt(np.mean((fitted - (stress[keep] - s0)) ** 2)) / peak
    lines = [f"E = {E:.6g} Pa, k0 = {k0:.6g}, kp = {kp:.6g}, ks = {ks:.6g}",
             f"nu = {nu:.4g}" if nu is not None else "nu: no strain components in the file",
             f"rms misfit {100 * rms:.2f} % of the peak {peak:.4g} Pa (above the confinement "
             f"s0 = {s0:.4g} Pa)"]

    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    ax.plot(strain, stress - s0, "o", markersize=3, label=f"{args.tension} (tension)")
    if "control_stress_min" in data.dtype.names:
        ax.fill_between(strain, data["control_stress_min"] - s0, data["control_stress_max"] - s0,
                        alpha=0.2, label="samples' band")
    e = np.linspace(0, strain.max(), 400)
    ax.plot(e, law(e, E, k0, kp, ks), "-", label="fitted damage law")
    if args.compression:
        c = read(args.compression)
        ce, cs = c["control_strain"], c["control_stress"]
        cs0 = cs[np.argmin(np.abs(ce))]
        measured = np.min(cs - cs0)
        predicted = np.min(law(ce[ce <= 0], E, k0, kp, ks))
        lines.append(f"compression peak {measured:.4g} Pa against the law's {predicted:.4g} Pa: "
                     f"x{measured / predicted:.3g} (the law is symmetric; the sample is not)")
        ax.plot(-ce, -(cs - cs0), "s", markersize=3, label=f"{args.compression} (compression, -)")
    healed = None
    k_eta = None
    phase = args.healing_model == "phase"
    skeleton = args.skeleton if phase else "held"
    curves = []
    for path, eh in zip(args.healed or [], args.healing_strain or []):
        h = read(path)
        he, hs = h["control_strain"], h["control_stress"] - s0
        past = he > eh * (1 + 1e-9)
        if np.count_nonzero(past) < 5:
            raise SystemExit(f"{path}: fewer than 5 rows past the healing strain {eh}")
        d = 1 - one_minus_w(np.array([eh]), k0, kp, ks)[0]
        curves.append((he[past], hs[past], d, eh, path, he, hs))
    if curves:
        he, hs, d, eh = curves[0][:4]
        (eta, hk0, hkp, hks), model = fit_healed(he, hs, E, d, eh, phase, skeleton, (k0, kp, ks))
        models = [model]
        if len(curves) > 1:
            (eta, hk0, hkp, hks), k_eta, models = fit_healed_jointly(
                [c[:4] for c in curves], E, phase, skeleton, (k0, kp, ks), (eta, hk0, hkp, hks),
                args.fit_decay)
        healed = (eta, hk0, hkp, hks)
        for (he, hs, d, eh, path, all_e, all_s), model in zip(curves, models):
            eta_h = eta * np.exp(-eh / k_eta) if k_eta else eta  # the fraction healed at eh
            law_slope = (1 - (1 - eta_h) * d) * E
            hfit = model(he, eta_h, hk0, hkp, hks)
            hpeak = np.max(hs)
            hrms = np.sqrt(np.mean((hfit - hs) ** 2)) / hpeak
            slope = (hs[1] - hs[0]) / (he[1] - he[0])  # the healed slope: the first two rows past
            lines += [f"healed at e = {eh:.4g} (virgin damage {d:.3g}), {args.healing_model} model"
                      f"{'' if skeleton == 'held' else f', {skeleton} skeleton'}: "
                      f"healing fraction eta = {eta:.4g}"
                      f"{f' exp(-eh / {k_eta:.4g}) = {eta_h:.4g}' if k_eta else ''}, "
                      f"healed k0 = {hk0:.6g}, kp = {hkp:.6g}, ks = {hks:.6g}",
                      f"healed rms misfit {100 * hrms:.2f} % of the healed peak {hpeak:.4g} Pa "
                      f"(virgin peak {peak:.4g} Pa: recovered x{hpeak / peak:.3g})",
                      f"first slope after healing {slope:.4g} Pa against the law's "
                      f"(1 - (1 - eta) d) E = {law_slope:.4g} Pa (virgin E {E:.4g} Pa)"]
            ax.plot(all_e, all_s, "^", markersize=3, label=f"{path} (healed at {eh:g})")
            eh_grid = np.linspace(eh, all_e.max(), 300)
            ax.plot(eh_grid, model(eh_grid, eta_h, hk0, hkp, hks), "-",
                    label=f"fitted healed law ({args.healing_model} model), healed at {eh:g}")
    ax.set_xlabel("axial strain")
    ax.set_ylabel("axial stress above the confinement [Pa]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.plot, dpi=150)

    with open(args.prm, "w") as out:
        out.write(f"# fitted by scripts/calibrate_damage.py to {args.tension}\n")
        for line in lines:
            out.write(f"#   {line}\n")
        out.write("# include it inside the job's subsection Material (Model = damage)\n")
        out.write(f"set Young's modulus = {E:.9g}\n")
        if nu is not None:
            out.write(f"set Poisson's ratio = {nu:.6g}\n")
        out.write("subsection Damage\n")
        out.write(f"  set Threshold strain = {k0:.9g}\n")
        out.write(f"  set Peak strain = {kp:.9g}\n")
        out.write(f"  set Softening strain = {ks:.9g}\n")
        if healed:
            out.write("  # healed branch (choose the Healing trigger: time or damage level)\n")
            out.write("  set Healing model = "
                      f"{'healed phase' if phase else 'residual damage'}\n")
            if phase:
                out.write(f"  set Healed skeleton = {args.skeleton}\n")
            out.write(f"  set Healing fraction = {healed[0]:.9g}\n")
            if k_eta:
                out.write(f"  set Healing decay strain = {k_eta:.9g}\n")
            out.write(f"  set Healed threshold strain = {healed[1]:.9g}\n")
            out.write(f"  set Healed peak strain = {healed[2]:.9g}\n")
            out.write(f"  set Healed softening strain = {healed[3]:.9g}\n")
        out.write("end\n")
    print("\n".join(lines))
    print(f"wrote {args.prm} and {args.plot}")


if __name__ == "__main__":
    main()
