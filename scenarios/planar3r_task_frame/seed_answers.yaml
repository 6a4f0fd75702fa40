# The printed answers of this exercise's seed, value by value (the report shows them beside
# summary.json's values). The format, the seeds and the errata the values cite: docs/seed-answers.yaml.
exercise: "A planar 3R robot with 2 m links, commanded by joint velocities, must track a straight line from (4, 2) to (-2, 4) m in T = 4 s with errors decaying exponentially along and across the path (the normal one three times faster, the error norm down to 1/10 by T/2); give the gains, a start with exact tracking and the command q'(0) from q0 = (-pi/2, 0, pi/2)."
values:
  qd0:
    unit: "rad/s"
    printed: [0, 3.4539, 6.9078]
    where: "q'(0), the last display of the solution"
  k_t:
    unit: "1/s"
    printed: 1.1513
    where: "eq. (9)"
  k_n:
    unit: "1/s"
    printed: 3.4539
    where: "eq. (9)"
  err_ratio_half:
    unit: ""
    note: "||e(T/2)|| / ||e(0)|| from q0; the seed only requires <= 1/10 (the design bound); from q0 the error is purely normal, so it is 1e-3"
  max_err_matched:
    unit: "m"
    note: "the seed states e(t) = 0 for a matched start, without a number"
  R:
    unit: ""
    printed: [-0.948683, 0.316228, -0.316228, -0.948683]
    where: "eq. (10)"
    note: "^0R_t stored column by column; printed as (-6/sqrt(40), -2/sqrt(40); 2/sqrt(40), -6/sqrt(40)) row by row, given here to 6 decimals"
  e0_task:
    unit: "m"
    note: "R^T e(0) = (0, -6.3246) is not printed; the seed prints only the base-frame error p_i - f(q0) = (2, 6)"
  e0_task_mixed:
    unit: "m"
    note: "initial task error of the scenario's own extra start (tangential and normal); not in the seed"
  q0_matched:
    unit: "rad"
    note: "a matched start found by Newton; the seed gives another of the infinitely many, q_0,e = (0, 0, pi/2), so no comparison applies"
