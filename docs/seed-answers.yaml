# seed-answers.yaml: the printed answers of the seeds' worked solutions (../shared/seeds/), value by value,
# beside which the HTML report shows each scenario's summary.json "values", and the errata that explain where
# a printed answer is wrong. docs/seed-errata.md is the prose with the evidence; a test checks that the two agree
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
scenarios:
  rp_task_frame_fl:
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
  mass_pulley_pid:
    exercise: "A mass B driven by a force F on a frictionless table pulls, over a pulley and a rigid cable, a hanging mass M; derive the dynamic model and show that a PID on the position theta stabilizes theta = theta_d for suitable gains (Routh conditions), and say whether the stabilization is exponential."
    values:
      theta_final:
        unit: "m"
        note: "the seed states theta_ss = theta_d symbolically (theta_d = 0.5 m is the scenario's default, not the seed's); theta(20 s) still carries 1.8e-6 m of the closed-form transient"
      F_final:
        unit: "N"
        note: "the seed states F_inf = -M g0 symbolically (-9.81 N with the scenario's B, M, g0)"
      routh_margin:
        unit: "N/m"
        note: "K_P - (B + M) K_I / K_D, the Routh table's row 1; the seed gives it symbolically (its row 3 reads K_F for K_P: erratum 7)"
      stable:
        unit: "-"
        note: "the seed's conclusion is conditional (stable iff K_I > 0, K_D > 0, K_P > (B + M) K_I / K_D, then exponentially); it prints no verdict for particular gains"
      poles:
        unit: "1/s"
        note: "(re, im) pairs of the roots of (B + M) s^3 + K_D s^2 + K_P s + K_I; not printed in the seed (masses and gains are symbolic there)"
      poles_identified:
        unit: "1/s"
        note: "(re, im) pairs identified from the logged error (Prony); no seed counterpart"
      envelope_rate:
        unit: "1/s"
        note: "growth rate of the error envelope, the evidence for 'stable'; no seed counterpart"
      F_integral_final:
        unit: "N"
        note: "K_I z at the end; the seed's F_inf = K_I int e = -M g0 is symbolic"
      theta_max_dev:
        unit: "m"
        note: "simulation check against the closed-form response; no seed counterpart"
      min_cable_tension:
        unit: "N"
        note: "smallest cable tension over the run (negative: a real cable would go slack); no seed counterpart"
      theta_steady:
        unit: "m"
        note: "the set point theta_d the steady state is compared with (scenario default)"
  mass_pulley_ilc:
    exercise: "For the same mass-pulley system, show that a PD law plus a feedforward updated from one trial's steady state to the next (v_i = v_(i-1) + K_P (theta_d - theta_i)) makes theta converge exactly to theta_d in a finite number of iterations, and derive the model with an elastic cable."
    values:
      theta_iter:
        unit: "m"
        note: "the seed argues theta_1 = theta_d + (v_0 + M g0)/K_P and theta_2 = theta_d symbolically; with finite 5 s trials theta_2 is 3.2e-9 m short (erratum 11)"
      v_iter:
        unit: "N"
        note: "the seed's v_1 = -M g0 is symbolic (-9.81 N here); the simulated v_i tend to the feedforward that makes a trial end at theta_d (erratum 11)"
      iterations_to_converge:
        unit: ""
        printed: 2
        where: "end of the ILC argument: \"convergence occurs in just two iterations\""
        note: "counted with converge_tol = 1e-5 m; the exact claim theta_2 = theta_d holds only for trials that reach their steady state (erratum 11)"
      theta_iter_ideal:
        unit: "m"
        note: "closed form with every trial at its steady state, the seed's assumption; its theta_1 = theta_d + M g0 / K_P is symbolic in the seed"
      iterations_ideal:
        unit: ""
        printed: 2
        where: "end of the ILC argument: \"convergence occurs in just two iterations\""
        note: "the seed's idealization: every trial ends at its steady state"
      seed_claim_two_iterations:
        unit: "-"
        note: "whether the simulated trials confirm the seed's claim (within converge_tol); a verdict, not a printed figure"
      min_cable_tension:
        unit: "N"
        note: "smallest cable tension over the run (negative: a real cable would go slack); no seed counterpart"
  polar2r_adaptive:
    exercise: "A polar 2R robot whose own dynamics is known carries an unknown payload; design an adaptive tracking controller (Slotine-Li) with the minimum number of estimated coefficients (four, linear in the payload's mass and inertias) and prove global asymptotic tracking with a Lyapunov function."
    values:
      e_final:
        unit: "rad"
        note: "the seed proves e -> 0 (Barbalat); it prints no number"
      rho_true:
        unit: "kg m^2, kg m^2, kg m^2, kg"
        note: "eq. (45) gives rho = (Ipx, Ipy + m_p a2^2 - Ipx, Ipz + m_p a2^2, m_p) symbolically; the payload data are the scenario's defaults"
      rho_hat_final:
        unit: "kg m^2, kg m^2, kg m^2, kg"
        note: "estimates after 30 s; the seed only remarks they may converge under persistent excitation"
      pi_hat_final:
        unit: "kg m^2, kg m^2, kg m^2, kg"
        note: "(Ipx, Ipy, Ipz, m_p) recovered by T^-1 of eq. (46); symbolic in the seed"
      lyapunov_max_increase:
        unit: "J"
        note: "largest step increase of V of eq. (51) over the run; the seed proves V' <= 0 (its eq. (52) has the wrong sign of the last term: erratum 12)"
      pi_true:
        unit: "kg m^2, kg m^2, kg m^2, kg"
        note: "the payload's true parameters (scenario defaults)"
      lyapunov_identity_dev:
        unit: "J"
        note: "simulation check of V(t) - V(0) = -int (e'^T K_D e' + e^T K_P K_D^-1 K_P e); no seed counterpart"
      tracking_error_reduction:
        unit: ""
        note: "late over early peak tracking error; no seed counterpart"
  planar3r_joint_range:
    exercise: "A planar 3R robot with equal links L must keep its end effector at the origin while a joint-velocity law in the Jacobian's null space minimizes the joint-range function H(q); show it converges to a configuration q_bar where grad H is not zero but q' = 0, and give q_bar, H(q_bar) and grad H(q_bar)."
    values:
      q_final:
        unit: "rad"
        printed: [0, 2.094395, 2.094395]
        where: "conclusion: \"the final reached configuration ... q_bar = (0, 2pi/3, 2pi/3)\""
        note: "printed as (0, 2pi/3, 2pi/3), given here to 6 decimals; the run ends at q1 = 3.0e-7 rad (exponential approach, 10 s); the print is right for the right-arm class of the default start only (erratum 15)"
      H_final:
        unit: ""
        printed: 0.0658
        where: "H(q_bar) after the conclusion"
      gradH_final:
        unit: "1/rad"
        printed: [0, 0.0314, 0.0314]
        where: "grad H(q_bar) at the end of the solution"
      max_ee_drift:
        unit: "m"
        note: "the task constraint p = 0 held; no seed counterpart"
      min_limit_margin:
        unit: "rad"
        note: "closest approach to a joint limit; the seed argues the limits are respected, prints no number"
      arm_class:
        unit: "-"
        note: "class of the start (right: q2 = q3 = 2pi/3); the seed treats the right-arm class and claims the left one is analogous (erratum 15)"
      q_bar:
        unit: "rad"
        printed: [0, 2.094395, 2.094395]
        where: "conclusion: q_bar = (0, 2pi/3, 2pi/3)"
        note: "printed as (0, 2pi/3, 2pi/3), given here to 6 decimals; right-arm class only (erratum 15)"
      H_bar:
        unit: ""
        printed: 0.0658
        where: "H(q_bar) after the conclusion"
        note: "16/243 = 0.065844"
      gradH_bar:
        unit: "1/rad"
        printed: [0, 0.0314, 0.0314]
        where: "grad H(q_bar) at the end of the solution"
        note: "8/(81 pi) = 0.031438"
      proj_gradH_final:
        unit: "1/rad"
        note: "|P grad H| at the end, i.e. q'/alpha; the seed says q' = 0 at q_bar without a number"
  planar3r_task_frame:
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
  planar2r_circle:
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
  rp_min_time:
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
  spatial4r_kinematics:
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
  nao_left_arm:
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
  energy_decay:
    exercise: "For a rigid robot with dynamics M q'' + C q' + g = tau, define a torque that makes the kinetic energy decay as T' = -alpha T (the seed's answer: tau = g - (alpha/2) M q')."
    values:
      T0:
        unit: "J"
        note: "the seed is symbolic; the 3R, its start and alpha are the scenario's defaults"
      T_final:
        unit: "J"
        note: "T(3 s); the seed's law gives T(0) exp(-alpha t), without numbers"
      max_rel_dev:
        unit: ""
        note: "largest relative deviation of MuJoCo's energy from T(0) exp(-alpha t); no seed counterpart"
  task_priority_energy:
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
  elastic_joint_energy:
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
  ft_contact:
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
