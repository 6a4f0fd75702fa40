# The printed answers of this exercise's seed, value by value (the report shows them beside
# summary.json's values). The format, the seeds and the errata the values cite: docs/seed-answers.yaml.
exercise: "A planar 2R robot with 0.5 m links, commanded by joint velocities, must trace clockwise at 3 m/s a circle of radius 0.15 m centred at (0.2, 0.3) m, with errors decaying in a frame that rotates with the path; give the matched starts and their q'(0), and q'(0) from q_off = (0, pi/6) with time constants 0.1 s and 0.05 s."
values:
  q0_up:
    unit: "rad"
    printed: [1.8003, -2.1834]
    where: "eq. (21)"
  q0_down:
    unit: "rad"
    printed: [-0.3831, 2.1834]
    where: "eq. (21)"
  qd0_up:
    unit: "rad/s"
    printed: [7.6055, -12.2087]
    where: "eq. (22)"
    erratum: 24
  qd0_down:
    unit: "rad/s"
    printed: [-10.7179, -6.6039]
    where: "eq. (22)"
    erratum: 24
  e0:
    unit: "m"
    printed: [-0.583, 0.05]
    where: "e_0 for q_off, before eq. (23)"
  qd0:
    unit: "rad/s"
    printed: [20.2224, -22.4186]
    where: "eq. (23)"
    erratum: 26
    note: "the printed law (20) is wrong as well (erratum 23), and R_eff(0) (erratum 25)"
  task_err_ratio:
    unit: ""
    note: "e_rx(tau_x)/e_rx(0), e_ry(tau_y)/e_ry(0): exp(-1) by eq. (19); no number in the seed"
  max_err_matched:
    unit: "m"
    note: "the seed claims perfect reproduction from a matched start, without a number"
  e0_task:
    unit: "m"
    note: "R^T(0) e0 in the rotating frame; the seed does not print it (its eq. (16) uses R e: erratum 22)"
