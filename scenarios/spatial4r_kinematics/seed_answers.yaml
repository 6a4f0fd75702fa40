# The printed answers of this exercise's seed, value by value (the report shows them beside
# summary.json's values). The format, the seeds and the errata the values cite: docs/seed-answers.yaml.
exercise: "For a 4R spatial arm (a Franka-like DH chain) assign DH frames and derive the direct kinematics, the stretched-upward position and a tool-point position at q = 0; derive the geometric Jacobian and find where its linear and angular blocks lose rank; at q = 0 give a joint velocity realizing v_b = (1, 0, 1) m/s, of minimum norm, and its null space."
values:
  p_stretch:
    unit: "m"
    note: "printed symbolically: p_s = (-a3, 0, d1 + a2 + d4); the lengths are the scenario's defaults, not the seed's"
  tcp_q0:
    unit: "m"
    note: "printed symbolically: (a2 + a3, -0.1, d1 - d4 - 0.2)"
  JL_q0:
    unit: "m/rad"
    note: "J_L(0) row by row; eq. (7) prints it symbolically: ((0, -d4, -d4, 0), (a2 + a3, 0, 0, 0), (0, -(a2 + a3), -a3, 0))"
  qd_b:
    unit: "rad/s"
    note: "eq. (9) prints it symbolically: (0, a3/(a2 d4) - 1/a2, 1/a2 - (a2 + a3)/(a2 d4), 0)"
  v_achieved:
    unit: "m/s"
    printed: [1, 0, 1]
    where: "ex. 2d: v_b = (1 0 1)^T, realizable since J_L,0 has full rank (after eq. (7))"
    note: "the data v_b, which the solution says is realized exactly"
  q3_singular:
    unit: "rad"
    printed: [1.768, -1.374]
    where: "footnote 1 (a3 = 0.1, d4 = 0.5)"
    erratum: 19
  dh_vs_model_max_err:
    unit: "m"
    note: "DH chain and closed forms vs MuJoCo (max |entry| over random q); no seed counterpart"
  null_space_q0:
    unit: ""
    printed: [0, 0, 0, 1]
    where: "eq. (8): q'_a = rho (0 0 0 1)^T"
    note: "unit basis vector of N(J_L(0))"
  vb_line_deviation:
    unit: "m"
    note: "how far O4 strays from the straight line while v_b is commanded; not in the seed"
  vb_regular_until:
    unit: "s"
    note: "how long J_L stays regular along the v_b motion; not in the seed"
  nullspace_ee_drift:
    unit: "m"
    note: "end-effector motion during the null-space motion; the seed only says it is zero"
  nullspace_q4_travel:
    unit: "rad"
    note: "joint-4 travel of the null-space motion (rho = 4 rad/s); the seed's rho is arbitrary"
