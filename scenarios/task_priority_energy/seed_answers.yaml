# The printed answers of this exercise's seed, value by value (the report shows them beside
# summary.json's values). The format, the seeds and the errata the values cite: docs/seed-answers.yaml.
exercise: "The robot must now realize a desired task acceleration exactly while staying as close as possible to the energy-decay torque; give the torques that are closest in three weighted norms (eqs. (23), (26), (28)) and add PD feedback for task errors."
values:
  task_acc_err_max:
    unit: "m/s^2"
    note: "realized vs commanded task acceleration; the seed says y'' = y''_d exactly, without numbers"
  cost_H1:
    unit: "N^2 m^2"
    note: "H1 at t = 0 of the variants (23), (26), (28) in that order; the seed gives only the norms' definitions"
  cost_H2:
    unit: "rad^2/s^4"
    note: "H2 at t = 0, variants (23), (26), (28)"
  cost_H3:
    unit: "J/s^2"
    note: "H3 at t = 0, variants (23), (26), (28)"
  e_final:
    unit: "m"
    note: "final task-error norm per variant; the seed says e(t) -> 0 exponentially"
  variants:
    unit: "-"
    note: "the equations of the trials"
  task_err_max_dev:
    unit: "m"
    note: "deviation of the task error from the solution of e'' + KD e' + KP e = 0; no seed counterpart"
