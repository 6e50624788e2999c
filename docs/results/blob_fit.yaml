# sinking-blob viscosity sweep: fits of the terminal speed v [m/s] against mu [Pa s] (blob_analysis.py)
# loglog fits: log10 v = intercept + exponent log10 mu; exponent_se = standard error of the slope
fit_all:
  description: "all runs"
  points: 6
  viscosities_Pa_s: [0.001, 0.01, 0.1, 1, 10, 5000]
  exponent: -1.03816
  exponent_se: 0.0298539
  intercept: -4.58912
  r_squared: 0.996703
fit_low_re:
  description: "Re < 0.1"
  points: 5
  viscosities_Pa_s: [0.01, 0.1, 1, 10, 5000]
  exponent: -0.996562
  exponent_se: 0.00200596
  intercept: -4.65085
  r_squared: 0.999988
fit_low_re_relaxed:
  description: "Re < 0.1 and t_end >= 10 mu/(rho c^2)"
  points: 5
  viscosities_Pa_s: [0.01, 0.1, 1, 10, 5000]
  exponent: -0.996562
  exponent_se: 0.00200596
  intercept: -4.65085
  r_squared: 0.999988
fit_centroid_all:
  description: "all runs, blob centroid speed instead of max speed"
  points: 6
  viscosities_Pa_s: [0.001, 0.01, 0.1, 1, 10, 5000]
  exponent: -0.975253
  exponent_se: 0.0158863
  intercept: -4.81987
  r_squared: 0.99894
seed_line:  # v = slope (1/mu)^0.5 + offset, least squares over all runs
  slope_m_s_Pa05_s05: 0.00183969
  slope_se: 0.000255527
  offset_m_s: -0.00406523
  r_squared: 0.928359
local_exponents:  # d log v / d log mu between neighbouring viscosities
  - {mu_from: 0.001, mu_to: 0.01, exponent: -1.417, exponent_centroid: -0.7647}
  - {mu_from: 0.01, mu_to: 0.1, exponent: -1.012, exponent_centroid: -1.021}
  - {mu_from: 0.1, mu_to: 1, exponent: -0.9799, exponent_centroid: -0.9783}
  - {mu_from: 1, mu_to: 10, exponent: -0.9948, exponent_centroid: -0.995}
  - {mu_from: 10, mu_to: 5000, exponent: -1, exponent_centroid: -1}
runs:
  - {mu_Pa_s: 0.001, v_m_s: 0.0579872, v_std_m_s: 0.0131, Re: 8.698, v_centroid_m_s: 0.009547, pressure_relaxed: true, noisy: true, rise_last20_pct: -3.97}
  - {mu_Pa_s: 0.01, v_m_s: 0.00221908, v_std_m_s: 5.13e-05, Re: 0.03329, v_centroid_m_s: 0.001641, pressure_relaxed: true, noisy: false, rise_last20_pct: -2.83}
  - {mu_Pa_s: 0.1, v_m_s: 0.000215612, v_std_m_s: 3.19e-06, Re: 0.0003234, v_centroid_m_s: 0.0001565, pressure_relaxed: true, noisy: false, rise_last20_pct: -0.0231}
  - {mu_Pa_s: 1, v_m_s: 2.2582e-05, v_std_m_s: 4.09e-07, Re: 3.387e-06, v_centroid_m_s: 1.645e-05, pressure_relaxed: true, noisy: false, rise_last20_pct: -0.49}
  - {mu_Pa_s: 10, v_m_s: 2.28552e-06, v_std_m_s: 5.64e-08, Re: 3.428e-08, v_centroid_m_s: 1.665e-06, pressure_relaxed: true, noisy: false, rise_last20_pct: -1.06}
  - {mu_Pa_s: 5000, v_m_s: 4.57106e-09, v_std_m_s: 1.13e-10, Re: 1.371e-13, v_centroid_m_s: 3.329e-09, pressure_relaxed: true, noisy: false, rise_last20_pct: -1.06}
verdict: "The seed's v ~ (1/mu)^0.5 is NOT consistent with the whole sweep (exponent -1.038 +- 0.030); at Re < 0.1 the exponent is -0.997 +- 0.002, and -0.997 +- 0.002 over the 5 of them whose pressure relaxed (Stokes: -1). A local exponent within 0.15 of -1/2 occurs between no neighbouring viscosities."
