# sinking-blob viscosity sweep: fits of the terminal speed v [m/s] against mu [Pa s] (sph.blob_analysis)
# loglog fits: log10 v = intercept + exponent log10 mu; exponent_se = standard error of the slope
fit_all:
  description: "all runs"
  points: 6
  viscosities_Pa_s: [0.001, 0.01, 0.1, 1, 10, 5000]
  exponent: -1.04826
  exponent_se: 0.0307229
  intercept: -4.62537
  r_squared: 0.996576
fit_low_re:
  description: "Re < 0.1"
  points: 5
  viscosities_Pa_s: [0.01, 0.1, 1, 10, 5000]
  exponent: -1.00562
  exponent_se: 0.00434413
  intercept: -4.68865
  r_squared: 0.999944
fit_low_re_relaxed:
  description: "Re < 0.1 and t_end >= 10 mu/(rho c^2)"
  points: 5
  viscosities_Pa_s: [0.01, 0.1, 1, 10, 5000]
  exponent: -1.00562
  exponent_se: 0.00434413
  intercept: -4.68865
  r_squared: 0.999944
fit_centroid_all:
  description: "all runs, blob centroid speed instead of max speed"
  points: 6
  viscosities_Pa_s: [0.001, 0.01, 0.1, 1, 10, 5000]
  exponent: -0.986851
  exponent_se: 0.0153755
  intercept: -4.86235
  r_squared: 0.99903
seed_line:  # v = slope (1/mu)^0.5 + offset, least squares over all runs
  slope_m_s_Pa05_s05: 0.0018399
  slope_se: 0.000255565
  offset_m_s: -0.00406954
  r_squared: 0.928355
local_exponents:  # d log v / d log mu between neighbouring viscosities
  - {mu_from: 0.001, mu_to: 0.01, exponent: -1.417, exponent_centroid: -0.7652}
  - {mu_from: 0.01, mu_to: 0.1, exponent: -1.046, exponent_centroid: -1.061}
  - {mu_from: 0.1, mu_to: 1, exponent: -1, exponent_centroid: -1}
  - {mu_from: 1, mu_to: 10, exponent: -1, exponent_centroid: -1}
  - {mu_from: 10, mu_to: 5000, exponent: -1, exponent_centroid: -1}
runs:
  - {mu_Pa_s: 0.001, v_m_s: 0.05799, v_std_m_s: 0.013, Re: 8.7, v_centroid_m_s: 0.00955, pressure_relaxed: true, noisy: true, rise_last20_pct: -3.97}
  - {mu_Pa_s: 0.01, v_m_s: 0.002219, v_std_m_s: 5.1e-05, Re: 0.0333, v_centroid_m_s: 0.00164, pressure_relaxed: true, noisy: false, rise_last20_pct: -2.83}
  - {mu_Pa_s: 0.1, v_m_s: 0.000199645, v_std_m_s: 0, Re: 0.0002995, v_centroid_m_s: 0.0001424, pressure_relaxed: true, noisy: false, rise_last20_pct: nan}
  - {mu_Pa_s: 1, v_m_s: 1.99646e-05, v_std_m_s: 0, Re: 2.995e-06, v_centroid_m_s: 1.424e-05, pressure_relaxed: true, noisy: false, rise_last20_pct: nan}
  - {mu_Pa_s: 10, v_m_s: 1.99646e-06, v_std_m_s: 0, Re: 2.995e-08, v_centroid_m_s: 1.424e-06, pressure_relaxed: true, noisy: false, rise_last20_pct: nan}
  - {mu_Pa_s: 5000, v_m_s: 3.9929e-09, v_std_m_s: 0, Re: 1.198e-13, v_centroid_m_s: 2.848e-09, pressure_relaxed: true, noisy: false, rise_last20_pct: nan}
verdict: "The seed's v ~ (1/mu)^0.5 is NOT consistent with the whole sweep (exponent -1.048 +- 0.031); at Re < 0.1 the exponent is -1.006 +- 0.004, and -1.006 +- 0.004 over the 5 of them whose pressure relaxed (Stokes: -1). A local exponent within 0.15 of -1/2 occurs between no neighbouring viscosities."
