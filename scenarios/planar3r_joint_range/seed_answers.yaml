# The printed answers of this exercise's seed, value by value (the report shows them beside
# summary.json's values). The format, the seeds and the errata the values cite: docs/seed-answers.yaml.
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
