# seed-answers.yaml: the seeds' worked solutions (../shared/seeds/) and the errata that explain where a printed
# answer is wrong; each exercise's printed answers, value by value, sit in its folder,
# scenarios/<name>/seed_answers.yaml (the exercise in one sentence, then values:), and the report shows them
# beside the scenario's summary.json "values". The report reads one document: this file, then a section
# "scenarios:" with each exercise's file under its name, in the catalog's order (report/seed_answers.h,
# assembleSeedAnswers). docs/seed-errata.md is the prose with the evidence; a test checks that the two agree
# (every numbered erratum there appears here with the same id and the same table cells).
#
# printed: what the seed prints, transcribed, in the layout of the summary's value (matrices as the summary
#   stores them: say so in the note). A symbolic print (2pi/3, sqrt(2), 6/sqrt(40)) is given to 6 decimals and
#   the note says so; a component the seed does not print is null. No printed key: the seed prints no answer.
# erratum: only where the printed answer is wrong, the id of docs/seed-errata.md that explains it.
# tol: agreement within this absolute tolerance instead of the printed decimals' rounding (a value the run
#   samples on its dt grid); the note says why.
# unit: of the value ('' dimensionless, '-' yes/no or text; components comma separated where they differ).
seeds:
  "000": "Robotics 2, 2022-09-09"
  "002": "Robotics 1, 2017-02-03"
  "003": "Robotics 2, 2026-07-17"
  "004": "Robotics 1, 2019-02-05"
errata:
  - id: 1
    seed: "000 ex. 2"
    scenarios: [rp_task_frame_fl]
    where: "text before eq. (10)"
    says: "\"initial values e_t(0) = 1.8, e_n(0) = 2.4\""
    correct: "e_t(0) = -1.8, e_n(0) = -2.4"
  - id: 2
    seed: "000 ex. 2"
    scenarios: [rp_task_frame_fl]
    where: "comments on Fig. 4 and Fig. 5"
    says: "\"after T = 5 [s]\", \"by the end of the desired motion (T = 5 [s])\""
    correct: "T = 2 s"
  - id: 3
    seed: "000 ex. 2"
    scenarios: [rp_task_frame_fl]
    where: "footnote 1"
    says: "\"(s^2 + 4 s + 16) e_n(s) = (s + 4)^2 e_n(s)\""
    correct: "s^2 + 8 s + 16"
  - id: 4
    seed: "000 ex. 2"
    scenarios: [rp_task_frame_fl]
    where: "problem statement"
    says: "\"the Cartesian trajectory error e = p_d p\""
    correct: "e = p_d - p"
  - id: 5
    seed: "002 ex. 1"
    scenarios: [nao_left_arm]
    where: "matrix ^T A_0"
    says: "ShoulderOffsetY = 0.98 [m]"
    correct: "0.098 m"
  - id: 6
    seed: "000 ex. 3"
    scenarios: [mass_pulley_pid, mass_pulley_ilc]
    where: "dynamic model"
    says: "\"(B + M) theta^ - M g0 = F\""
    correct: "(B + M) theta'' - M g0 = F"
  - id: 7
    seed: "000 ex. 3"
    scenarios: [mass_pulley_pid, mass_pulley_ilc]
    where: "Routh table, first row"
    says: "\"B + M, K_F\""
    correct: "B + M, K_P"
  - id: 8
    seed: "000 ex. 3"
    scenarios: [mass_pulley_pid, mass_pulley_ilc]
    where: "PD law with iterative feedforward (statement and eq. (12))"
    says: "\"F = K_P (theta_d - theta) - K_D theta + v_{i-1}\""
    correct: "... - K_D theta' + v_{i-1}"
  - id: 9
    seed: "000 ex. 3"
    scenarios: [mass_pulley_pid, mass_pulley_ilc]
    where: "end of the ILC argument"
    says: "\"the desired closed-loop equilibrium state (q_d, 0)\""
    correct: "(theta_d, 0)"
  - id: 10
    seed: "000 ex. 3"
    scenarios: [mass_pulley_pid, mass_pulley_ilc]
    where: "elastic model, first equation"
    says: "\"B theta + K (theta - q) = F\""
    correct: "B theta'' + K (theta - q) = F"
  - id: 11
    seed: "000 ex. 3"
    scenarios: [mass_pulley_pid, mass_pulley_ilc]
    where: "\"convergence occurs in just two iterations\""
    says: "theta_2 = theta_d exactly"
    correct: "only when every trial ends at its steady state: with finite trials the convergence is geometric, theta_i -> theta_d exactly, and v_i tends to the feedforward that makes a trial *end* at theta_d, not to -M g0"
  - id: 12
    seed: "003 ex. 3"
    scenarios: [polar2r_adaptive]
    where: "eq. (52), last term"
    says: "\"- rho~^T Gamma^-1 d/dt(rho~)\""
    correct: "+ rho~^T Gamma^-1 d/dt(rho~) = - rho~^T Gamma^-1 d/dt(rho_hat)"
  - id: 13
    seed: "003 ex. 3"
    scenarios: [polar2r_adaptive]
    where: "after the V' computation"
    says: "\"skew-symmetry of dM~/dt - 2C\""
    correct: "of M' - 2C"
  - id: 14
    seed: "000 ex. 1"
    scenarios: [planar3r_joint_range]
    where: "J#(q1) on the right-arm class"
    says: "row 2 = (2 sqrt(3) / (3L)) (cos(q1 + pi/3), sin(q1 + pi/3))"
    correct: "row 2 = -(2 sqrt(3) / (3L)) (cos(q1 + pi/3), sin(q1 + pi/3))"
  - id: 15
    seed: "000 ex. 1"
    scenarios: [planar3r_joint_range]
    where: "conclusion"
    says: "\"the final reached configuration is in any case q_bar = (0, 2pi/3, 2pi/3)\""
    correct: "(0, 2pi/3, 2pi/3) for the right-arm class, (0, -2pi/3, -2pi/3) for the left-arm class"
  - id: 16
    seed: "002 ex. 2"
    scenarios: [rp_min_time]
    where: "cruise test of joint 2"
    says: "V_max,2^2 / A_max,2 = 9/1.5 = 6"
    correct: "2.5^2 / 1.5 = 4.1667"
  - id: 17
    seed: "002 ex. 2"
    scenarios: [rp_min_time]
    where: "manipulability"
    says: "\"w will decrease linearly (no need to plot this!)\""
    correct: "w(t) = q2(t) falls along two parabolic arcs"
  - id: 18
    seed: "002 ex. 2"
    scenarios: [rp_min_time]
    where: "eq. (1)"
    says: "v^T (J J^T)^{-1} v = 1 with the matrix ((q2^2 s1^2 + c1^2, (1 - q2^2) s1 c1), ...)"
    correct: "that matrix is J J^T, not (J J^T)^{-1}"
  - id: 19
    seed: "004 ex. 1-2"
    scenarios: [spatial4r_kinematics]
    where: "footnote 1"
    says: "q3^- = -1.374 rad"
    correct: "-1.3734 rad (rounds to -1.373)"
  - id: 20
    seed: "004 ex. 1-2"
    scenarios: [spatial4r_kinematics]
    where: "footnote 1"
    says: "\"the algebraic substitution q3 = tan(x/2)\""
    correct: "x = tan(q3/2)"
  - id: 21
    seed: "004 ex. 1-2"
    scenarios: [spatial4r_kinematics]
    where: "^3A_4 and ^2A_3"
    says: "^3A_4 printed with five rows (a row repeated); the rotation block of ^2A_3 labelled ^0R_3"
    correct: "four rows; ^2R_3"
  - id: 22
    seed: "004 ex. 3"
    scenarios: [planar2r_circle]
    where: "eq. (16)"
    says: "^Re = R(t) e with R = (x_r y_r)"
    correct: "^Re = R^T(t) e"
  - id: 23
    seed: "004 ex. 3"
    scenarios: [planar2r_circle]
    where: "eq. (20)"
    says: "q' = J^-1 (p'_d + (S(omega) + R^T K R) e), S = ((0, omega), (-omega, 0)), omega = v/R"
    correct: "q' = J^-1 (p'_d + (R K R^T - Omega) e), Omega = R' R^T = ((0, v/R), (-v/R, 0)) for the clockwise motion (the printed S itself)"
  - id: 24
    seed: "004 ex. 3"
    scenarios: [planar2r_circle]
    where: "eq. (22)"
    says: "q'^up(0) = (7.6055, -12.2087), q'^down(0) = (-10.7179, -6.6039) rad/s"
    correct: "(-2.7411, -4.4002) and (-7.1413, +4.4002) rad/s"
  - id: 25
    seed: "004 ex. 3"
    scenarios: [planar2r_circle]
    where: "R_eff(0)"
    says: "((20, 20), (-20, 10))"
    correct: "diag(20, 10)"
  - id: 26
    seed: "004 ex. 3"
    scenarios: [planar2r_circle]
    where: "eq. (23)"
    says: "q'(0) = (20.2224, -22.4186) rad/s"
    correct: "(-72.1769, 122.8179) rad/s"
  - id: 27
    seed: "003 ex. 1"
    scenarios: [ft_contact]
    where: "after eq. (8)"
    says: "\"the third equation is the sum of the first and of the second multiplied by 2\""
    correct: "the third is minus that sum: row 1 + 2 row 2 + row 3 = 0"
  - id: 28
    seed: "003 ex. 1"
    scenarios: [ft_contact]
    where: "\"coherent with the physics\" (after eq. 13)"
    says: "the contact point on the upper side y = D/2 is coherent because its x, z lie within the face"
    correct: "the force f_c = (1, 2, 1) N *pulls* on that face (f . n_out = f_y = 2 N > 0); a contact can only push"
  - id: 29
    seed: "003 ex. 2c"
    scenarios: [elastic_joint_energy]
    where: "the exercise's statement, before (5)"
    says: "\"as long as theta != 0\""
    correct: "as long as theta' != 0"
  - id: 30
    seed: "003 ex. 2c"
    scenarios: [elastic_joint_energy]
    where: "after (33)"
    says: "\"with T~_tot given by (32)\""
    correct: "Tdot_tot"
