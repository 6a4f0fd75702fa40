# The printed answers of this exercise's seed, value by value (the report shows them beside
# summary.json's values). The format, the seeds and the errata the values cite: docs/seed-answers.yaml.
exercise: "A mass B driven by a force F on a frictionless table pulls, over a pulley and a rigid cable, a hanging mass M; derive the dynamic model and show that a PID on the position theta stabilizes theta = theta_d for suitable gains (Routh conditions), and say whether the stabilization is exponential."
values:
  theta_final:
    unit: "m"
    note: "the seed states theta_ss = theta_d symbolically (theta_d = 0.5 m is the scenario's default, not the seed's); theta(20 s) still carries 1.8e-6 m of the closed-form transient"
  F_final:
    unit: "N"
    note: "the seed states F_inf = -M g0 symbolically (-9.81 N with the scenario's B, M, g0)"
  routh_margin:
    unit: "N/m"
    note: "K_P - (B + M) K_I / K_D, the Routh table's row 1; the seed gives it symbolically (its row 3 reads K_F for K_P: erratum 7)"
  stable:
    unit: "-"
    note: "the seed's conclusion is conditional (stable iff K_I > 0, K_D > 0, K_P > (B + M) K_I / K_D, then exponentially); it prints no verdict for particular gains"
  poles:
    unit: "1/s"
    note: "(re, im) pairs of the roots of (B + M) s^3 + K_D s^2 + K_P s + K_I; not printed in the seed (masses and gains are symbolic there)"
  poles_identified:
    unit: "1/s"
    note: "(re, im) pairs identified from the logged error (Prony); no seed counterpart"
  envelope_rate:
    unit: "1/s"
    note: "growth rate of the error envelope, the evidence for 'stable'; no seed counterpart"
  F_integral_final:
    unit: "N"
    note: "K_I z at the end; the seed's F_inf = K_I int e = -M g0 is symbolic"
  theta_max_dev:
    unit: "m"
    note: "simulation check against the closed-form response; no seed counterpart"
  min_cable_tension:
    unit: "N"
    note: "smallest cable tension over the run (negative: a real cable would go slack); no seed counterpart"
  theta_steady:
    unit: "m"
    note: "the set point theta_d the steady state is compared with (scenario default)"
