# The printed answers of this exercise's seed, value by value (the report shows them beside
# summary.json's values). The format, the seeds and the errata the values cite: docs/seed-answers.yaml.
exercise: "For a robot with elastic joints (links q, motors theta, springs K), define a motor torque that makes the total kinetic energy of links and motors decay as T_tot' = -beta T_tot, as long as the motors move."
values:
  Ttot0:
    unit: "J"
    note: "the seed is symbolic; the 2R, its start and beta are the scenario's defaults"
  max_rel_dev:
    unit: ""
    note: "relative deviation from T_tot(0) exp(-beta t) where the exact law of eq. (33) is active; no seed counterpart"
  dls_active_fraction:
    unit: ""
    note: "fraction of the run on the damped least-squares factor the seed suggests near theta' = 0"
  dls_first_t:
    unit: "s"
    note: "first time the damped factor engages"
  Ttot_max:
    unit: "J"
    note: "largest T_tot over the run (above T_tot(0): the damped branch gives up the decay)"
  tau0:
    unit: "N m"
    note: "the command at t = 0 by eq. (33); not printed in the seed"
