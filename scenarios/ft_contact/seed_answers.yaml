# The printed answers of this exercise's seed, value by value (the report shows them beside
# summary.json's values). The format, the seeds and the errata the values cite: docs/seed-answers.yaml.
exercise: "A force/torque sensor at the proximal end of a 1 m link with a 0.2 m square section reads f_s = (1, 2, 1) N and mu_s = (-1.1, 0.55, 0) N m from one contact on the link's upper face; find the contact force and the contact point."
values:
  f_s:
    unit: "N"
    printed: [1, 2, 1]
    where: "problem statement (data) and eq. (12): f_c = f_s"
  mu_s:
    unit: "N m"
    printed: [-1.1, 0.55, 0]
    where: "problem statement (data)"
  r_min_norm:
    unit: "m"
    note: "|r_min| = 0.5021 is not printed; r_min itself is eq. (10)"
  p_c_est:
    unit: "m"
    printed: [0.05, 0.1, 0.6]
    where: "eq. (13)"
    note: "on the upper face, as the exercise states; that the force pulls there (a contact can only push) is erratum 28"
  p_c_err:
    unit: "m"
    note: "distance of the estimate from the applied contact point; no seed counterpart"
  r_min:
    unit: "m"
    printed: [-0.0917, -0.1833, 0.4583]
    where: "eq. (10)"
  lambda_c:
    unit: "m/N"
    printed: 0.1417
    where: "lambda_c, after eq. (11)"
  face:
    unit: "-"
    note: "the face the estimate lies on (+y: y = D/2, the upper side the exercise names)"
  faces_crossed:
    unit: "-"
    note: "where the line of action crosses the link; the seed intersects it with the upper face only"
  tare_force:
    unit: "N"
    note: "the link's weight removed by the tare; the seed ignores gravity"
  tare_torque:
    unit: "N m"
    note: "moment of the weight about the sensor, removed by the tare"
  noise:
    unit: "N, N m"
    note: "standard deviation of the simulated sensor noise (0 by default)"
  readings:
    unit: ""
    note: "number of sensor readings evaluated"
  p_c_err_rms:
    unit: "m"
    note: "with noise: RMS over the readings of the distance from the recovered to the true contact point"
  p_c_spread_rms:
    unit: "m"
    note: "with noise: RMS spread of the per-reading estimates about their mean"
  p_c_spread_rms_predicted:
    unit: "m"
    note: "with noise: the first-order prediction sigma ||dp/dw||_F of that spread"
  readings_without_estimate:
    unit: ""
    note: "with noise: readings whose line of action misses the face (no contact point)"
