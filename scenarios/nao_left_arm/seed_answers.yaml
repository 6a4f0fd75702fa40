# The printed answers of this exercise's seed, value by value (the report shows them beside
# summary.json's values). The format, the seeds and the errata the values cite: docs/seed-answers.yaml.
exercise: "Assign Denavit-Hartenberg frames to the 4-dof left arm of the NAO humanoid, give the homogeneous matrix from the torso frame to DH frame 0 using the technical sheet, complete the DH table, and give the joint angles with the arm stretched forward horizontally."
values:
  dh_table:
    unit: "a: m, alpha: rad, d: m, theta_offset: rad"
    note: "the seed's DH table is in a figure, not in its text (see models/README.md)"
  T_torso_0:
    unit: "m"
    printed: [1, 0, 0, 0, 0, 0, 1, 0.98, 0, -1, 0, 0.10, 0, 0, 0, 1]
    where: "matrix ^T A_0 (solution of ex. 1)"
    erratum: 5
    note: "row by row; rotation entries dimensionless, the translation entries in m"
  q_stretch:
    unit: "rad"
    printed: [0, 1.570796, 0, -1.570796]
    where: "text after Fig. 5: q = (0 pi/2 0 -pi/2)"
    note: "printed as (0, pi/2, 0, -pi/2), given here to 6 decimals"
  hand_stretch:
    unit: "m"
    note: "not printed; the sheet's lengths give (UpperArm + LowerArm, ShoulderOffsetY + ElbowOffsetY, ShoulderOffsetZ)"
  dh_vs_model_max_err:
    unit: "m"
    note: "DH chain vs MuJoCo's model; no seed counterpart"
  q_stretch_nao:
    unit: "rad"
    note: "the stretched pose in NAO joint angles (all 0); not in the seed"
  q_final:
    unit: "rad"
    note: "end of the scenario's motion (LElbowRoll held at -0.035 inside its limit); not in the seed"
  hand_final:
    unit: "m"
    note: "hand base at the end of the motion; not in the seed"
  hand_gap_to_stretch:
    unit: "m"
    note: "distance of hand_final from the stretched hand; not in the seed"
  min_limit_margin:
    unit: "rad"
    note: "closest approach to a datasheet joint limit; not in the seed"
