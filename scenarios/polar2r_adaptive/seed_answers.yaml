# The printed answers of this exercise's seed, value by value (the report shows them beside
# summary.json's values). The format, the seeds and the errata the values cite: docs/seed-answers.yaml.
exercise: "A polar 2R robot whose own dynamics is known carries an unknown payload; design an adaptive tracking controller (Slotine-Li) with the minimum number of estimated coefficients (four, linear in the payload's mass and inertias) and prove global asymptotic tracking with a Lyapunov function."
values:
  e_final:
    unit: "rad"
    note: "the seed proves e -> 0 (Barbalat); it prints no number"
  rho_true:
    unit: "kg m^2, kg m^2, kg m^2, kg"
    note: "eq. (45) gives rho = (Ipx, Ipy + m_p a2^2 - Ipx, Ipz + m_p a2^2, m_p) symbolically; the payload data are the scenario's defaults"
  rho_hat_final:
    unit: "kg m^2, kg m^2, kg m^2, kg"
    note: "estimates after 30 s; the seed only remarks they may converge under persistent excitation"
  pi_hat_final:
    unit: "kg m^2, kg m^2, kg m^2, kg"
    note: "(Ipx, Ipy, Ipz, m_p) recovered by T^-1 of eq. (46); symbolic in the seed"
  lyapunov_max_increase:
    unit: "J"
    note: "largest step increase of V of eq. (51) over the run; the seed proves V' <= 0 (its eq. (52) has the wrong sign of the last term: erratum 12)"
  pi_true:
    unit: "kg m^2, kg m^2, kg m^2, kg"
    note: "the payload's true parameters (scenario defaults)"
  lyapunov_identity_dev:
    unit: "J"
    note: "simulation check of V(t) - V(0) = -int (e'^T K_D e' + e^T K_P K_D^-1 K_P e); no seed counterpart"
  tracking_error_reduction:
    unit: ""
    note: "late over early peak tracking error; no seed counterpart"
  estimate_error_final:
    unit: ""
    note: "max over the four coefficients of |rho_hat_i / rho_i - 1| after the run; the seed prints none"
