# The printed answers of this exercise's seed, value by value (the report shows them beside
# summary.json's values). The format, the seeds and the errata the values cite: docs/seed-answers.yaml.
exercise: "For a rigid robot with dynamics M q'' + C q' + g = tau, define a torque that makes the kinetic energy decay as T' = -alpha T (the seed's answer: tau = g - (alpha/2) M q')."
values:
  T0:
    unit: "J"
    note: "the seed is symbolic; the 3R, its start and alpha are the scenario's defaults"
  T_final:
    unit: "J"
    note: "T(3 s); the seed's law gives T(0) exp(-alpha t), without numbers"
  max_rel_dev:
    unit: ""
    note: "largest relative deviation of MuJoCo's energy from T(0) exp(-alpha t); no seed counterpart"
