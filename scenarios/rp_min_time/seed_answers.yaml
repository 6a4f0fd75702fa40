# The printed answers of this exercise's seed, value by value (the report shows them beside
# summary.json's values). The format, the seeds and the errata the values cite: docs/seed-answers.yaml.
exercise: "A planar RP robot with joint velocity and acceleration bounds must move rest-to-rest from (4, 3) m to (-1, 1) m in minimum time with coordinated joint profiles; give the minimum time and the joint profiles, show the path is not a straight line and no singularity is crossed, and discuss the manipulability along the motion."
values:
  T:
    unit: "s"
    printed: 3.0923
    where: "T = max{T_1, T_2}"
  T_joint:
    unit: "s"
    printed: [1.5230, 3.0923]
    where: "T_1 (joint 1, bang-coast-bang) and T_2 = 2 T_a,2 (joint 2, bang-bang)"
  scale:
    unit: ""
    printed: [2.0304, null]
    where: "k = T / T_1"
    note: "the seed prints k = 2.0304 for joint 1 only; joint 2 sets T and is not scaled (null: not printed)"
  V1_bar:
    unit: "rad/s"
    printed: 0.9850
    where: "V1_bar = V_max,1 / k"
  A1_bar:
    unit: "rad/s^2"
    printed: 0.7277
    where: "A1_bar = A_max,1 / k^2"
  p_mid:
    unit: "m"
    note: "the plant's tip at the logged row nearest T/2 (t_mid = 1.546 s, T/2 = 1.546132 s); the seed's p_m = (0.2273, 3.1990) is f((q_i + q_f)/2), compared under p_mid_cf"
  max_line_deviation:
    unit: "m"
    note: "largest distance from the segment; the seed only proves the path is not the segment"
  manip_min:
    unit: "m"
    printed: 1.414214
    where: "manipulability: \"from the initial value q_i,2 = 5 to the final value q_f,2 = sqrt(2)\""
    note: "printed as sqrt(2), given here to 6 decimals"
  manip_max:
    unit: "m"
    printed: 5
    where: "manipulability: \"from the initial value q_i,2 = 5 ...\""
  p_final:
    unit: "m"
    printed: [-1, 1]
    where: "problem statement: p_f = (-1 1)^T"
    note: "the data: the planned motion ends at p_f"
  profile:
    unit: "-"
    printed: ["bang-coast-bang", "bang-bang"]
    where: "cruise tests of joints 1 and 2"
    note: "the test of joint 2 uses V_max,2 = 3 instead of 2.5 (erratum 16); the conclusion is unchanged"
  T_measured:
    unit: "s"
    note: "motion end measured on the logged velocities (grid of 1 ms plus the tracking tail); the seed's T = 3.0923 s is compared under T"
  V_bar:
    unit: "rad/s, m/s"
    printed: [0.9850, 2.3192]
    tol: 0.0015
    where: "V1_bar = V_max,1 / k and V2_bar = |dq_2| / T_a,2"
    note: "the formulas' values; the plant's logged peaks are V_bar_measured, compared with them by the check V_bar within A_bar dt = 1.5e-3: joint 2 peaks at t = T_a,2 = 1.546133 s, between two 1 ms rows, so its logged peak 2.3190 is 1.5 m/s^2 x 1.3e-4 s below the exact 2.3192 (no erratum: the seed is right)"
  A_bar:
    unit: "rad/s^2, m/s^2"
    printed: [0.7277, null]
    where: "A1_bar = A_max,1 / k^2"
    note: "joint 2 runs bang-bang at A_max,2 = 1.5 m/s^2 (the data), not printed as a result (null)"
  t_mid:
    unit: "s"
    note: "the logged row nearest T/2 = T_a,2 = 1.5461 s (printed as T_a,2)"
  p_mid_cf:
    unit: "m"
    printed: [0.2273, 3.1990]
    where: "p_m = f(q_m), q_m = (q_i + q_f)/2"
  line_residual_mid:
    unit: "m^2"
    printed: -8.5405
    where: "2 * 0.2273 - 5 * 3.1990 + 7 = -8.5405"
    note: "(Pf - Pi) x (p_m - Pi), which for the seed's data is 2 px - 5 py + 7"
