# The printed answers of this exercise's seed, value by value (the report shows them beside
# summary.json's values). The format, the seeds and the errata the values cite: docs/seed-answers.yaml.
exercise: "For the same mass-pulley system, show that a PD law plus a feedforward updated from one trial's steady state to the next (v_i = v_(i-1) + K_P (theta_d - theta_i)) makes theta converge exactly to theta_d in a finite number of iterations, and derive the model with an elastic cable."
values:
  theta_iter:
    unit: "m"
    note: "the seed argues theta_1 = theta_d + (v_0 + M g0)/K_P and theta_2 = theta_d symbolically; with finite 5 s trials theta_2 is 3.2e-9 m short (erratum 11)"
  v_iter:
    unit: "N"
    note: "the seed's v_1 = -M g0 is symbolic (-9.81 N here); the simulated v_i tend to the feedforward that makes a trial end at theta_d (erratum 11)"
  iterations_to_converge:
    unit: ""
    printed: 2
    where: "end of the ILC argument: \"convergence occurs in just two iterations\""
    note: "counted with converge_tol = 1e-5 m; the exact claim theta_2 = theta_d holds only for trials that reach their steady state (erratum 11)"
  theta_iter_ideal:
    unit: "m"
    note: "closed form with every trial at its steady state, the seed's assumption; its theta_1 = theta_d + M g0 / K_P is symbolic in the seed"
  iterations_ideal:
    unit: ""
    printed: 2
    where: "end of the ILC argument: \"convergence occurs in just two iterations\""
    note: "the seed's idealization: every trial ends at its steady state"
  seed_claim_two_iterations:
    unit: "-"
    note: "whether the simulated trials confirm the seed's claim (within converge_tol); a verdict, not a printed figure"
  min_cable_tension:
    unit: "N"
    note: "smallest cable tension over the run (negative: a real cable would go slack); no seed counterpart"
