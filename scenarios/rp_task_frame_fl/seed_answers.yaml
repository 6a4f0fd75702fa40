# The printed answers of this exercise's seed, value by value (the report shows them beside
# summary.json's values). The format, the seeds and the errata the values cite: docs/seed-answers.yaml.
exercise: "An RP robot moving in a horizontal plane must carry its end effector rest-to-rest along the segment from (2, 3) m to (-2, 0) m in T = 2 s (bang-coast-bang timing, cruise speed 3 m/s) by feedback linearization that gives decoupled second-order error dynamics along and across the path; compute the initial command u(0) = (tau, F) and the end-effector position at t = T/2."
values:
  u0:
    unit: "N m, N"
    printed: [629.8, -244.8]
    where: "after eq. (9)"
    note: "the text prints tau(0) = 629.8 for 629.85 (one decimal, cut rather than rounded); seed-errata.md counts it as agreement (Confirmed, 000 ex. 2)"
  p_half:
    unit: "m"
    printed: [-0.4528, 0.8857]
    where: "p(1) = p_d(1) - e(1), after eq. (10)"
  e_task_half:
    unit: "m"
    printed: [-0.7308, -0.2198]
    where: "^Re(1) in the e(1) line after eq. (10)"
    note: "(e_t, e_n) at t = T/2; the initial values stated just before eq. (10) carry the wrong sign (erratum 1), eq. (10) itself uses -1.8, -2.4"
  A:
    unit: "m/s^2"
    printed: 9
    where: "timing law: A = V^2 / (T V - L)"
  Ts:
    unit: "s"
    printed: 0.333
    where: "timing law: T_s = V/A"
  t_half:
    unit: "s"
    printed: 1
    where: "problem statement: t = T/2 = 1 [s]"
    note: "time of the logged row where p_half and e_task_half are taken"
  e_task_max_dev:
    unit: "m"
    note: "simulation check: max deviation of the task errors from the closed form of eq. (6); the seed prints no such figure"
  zeta:
    unit: ""
    note: "damping ratio kd / (2 sqrt(kp)) of the tangential and normal error dynamics of eq. (6), from the gains; the seed prints none"
