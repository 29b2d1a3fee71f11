# The source's study (docs/source.md §2-§7): the three drives for joints 2 and 3 compared on
# decoupled, configuration-invariant inertia and mean power dissipation; the five-bar
# chosen; the built arm validated at 240 deg/s with the source's motors and harmonic drives.
#
# Decision variables: every link's mass (0.7 .. 1.3 times the source's, docs/source.md §5.2)
# and the centre-of-mass offsets of the links that balance the drive (coupler, forearm,
# the six-bar's link 6); the geometry (every length) is the source's. Inertias scale with
# mass (I = m rho^2, rho from the source's values). The forearm's centre of mass stays at
# least 5 cm forward of the elbow: it carries the wrist (the source's assumption).
name: thesis
description: >-
  Reproduction of "Design of a High-Speed Manipulator Arm": two-link, five-bar and six-bar
  drives for joints 2-3 optimised on the same objectives and constraints, ranked by the
  source's rule (decoupled and invariant first, then power, then simplicity), and the
  chosen design validated in closed loop at 240 deg/s with a 1 kg payload.
arm: thesis
seed: 20261213

mechanisms:
  two_link:
    inertia_scales_with_mass: true
    variables:
      m2: {lower: 1.596, upper: 2.964, initial: 2.28, unit: kg}
      m3: {lower: 4.6543, upper: 8.6437, initial: 6.649, unit: kg}
      g3: {lower: 0.0, upper: 0.376, initial: 0.0529, unit: m}
    fixed:
      l2: {value: 0.30, unit: m}
      g2: {value: 0.1878, unit: m}
      I2: {value: 0.0276, unit: kg m^2}
      l3: {value: 0.376, unit: m}
      I3: {value: 0.2256, unit: kg m^2}
  five_bar:
    inertia_scales_with_mass: true
    variables:
      m2: {lower: 1.596, upper: 2.964, initial: 2.28, unit: kg}
      m3: {lower: 1.288, upper: 2.392, initial: 1.84, unit: kg}
      m4: {lower: 1.4742, upper: 2.7378, initial: 2.106, unit: kg}
      g4: {lower: 0.0, upper: 0.30, initial: 0.162, unit: m}
      m5: {lower: 4.6543, upper: 8.6437, initial: 6.649, unit: kg}
      g5: {lower: 0.0, upper: 0.376, initial: 0.0529, unit: m}
    fixed:
      l2: {value: 0.30, unit: m}
      g2: {value: 0.1878, unit: m}
      I2: {value: 0.0276, unit: kg m^2}
      l3: {value: 0.22, unit: m}
      g3: {value: 0.1437, unit: m}
      I3: {value: 0.0137, unit: kg m^2}
      l4: {value: 0.30, unit: m}
      I4: {value: 0.0285, unit: kg m^2}
      l5: {value: 0.376, unit: m}
      I5: {value: 0.2256, unit: kg m^2}
  six_bar:
    # Link 6 (illegible in the source) is read as a second coupler like link 4,
    # pivoted at l6p = l3 along the crank (docs/source.md §3(c)).
    inertia_scales_with_mass: true
    variables:
      m2: {lower: 1.596, upper: 2.964, initial: 2.28, unit: kg}
      m3: {lower: 1.288, upper: 2.392, initial: 1.84, unit: kg}
      m4: {lower: 1.4742, upper: 2.7378, initial: 2.106, unit: kg}
      g4: {lower: 0.0, upper: 0.30, initial: 0.162, unit: m}
      m5: {lower: 4.6543, upper: 8.6437, initial: 6.649, unit: kg}
      g5: {lower: 0.0, upper: 0.376, initial: 0.0529, unit: m}
      m6: {lower: 1.4742, upper: 2.7378, initial: 2.106, unit: kg}
      g6: {lower: 0.0, upper: 0.30, initial: 0.162, unit: m}
    fixed:
      l2: {value: 0.30, unit: m}
      g2: {value: 0.1878, unit: m}
      I2: {value: 0.0276, unit: kg m^2}
      l3: {value: 0.22, unit: m}
      g3: {value: 0.1437, unit: m}
      I3: {value: 0.0137, unit: kg m^2}
      l4: {value: 0.30, unit: m}
      I4: {value: 0.0285, unit: kg m^2}
      l5: {value: 0.376, unit: m}
      I5: {value: 0.2256, unit: kg m^2}
      l6: {value: 0.30, unit: m}
      I6: {value: 0.0285, unit: kg m^2}
      l6p: {value: 0.22, unit: m}

# The thesis arm's joint ranges (Table 6.1), 13 x 13 points; theta3 is DH (relative).
workspace:
  theta1_deg: [0]
  theta2_deg: {from: -17.5, to: 127.5, n: 13}
  theta3_deg: {from: -75, to: 75, n: 13}

objectives:
  - {name: reflected_inertia, weight: 1.0, scale: 1.0}
  - {name: moving_mass, weight: 1.0, scale: 10.0}

constraints:
  decoupling_tolerance: 0.0      # exactly decoupled (2.2.4)
  forearm_com_min_m: 0.05        # the forearm carries the wrist: its centre of mass forward
  parallelogram_closure: true
  reach: {radius_min_m: 0.125, radius_max_m: 0.666}   # 12.5 cm minimum (Fig. 4.7), l2 + l5 - 1 cm

solver: {n_starts: 8}
selection: {rule: source}

# docs/source.md §7: Kollmorgen Goldline + CSF-25-100 + resolver + SERVOSTAR on joints 1-3,
# Electro-Craft S-240 + HDUC-14 on joint 4, E-372 + size-8 1:100 on joints 5-6.
hardware:
  servo_period_ms: 1.0
  joints:
    - {motor: kollmorgen_goldline_b_102_a_21, harmonic_drive: hd_csf_25_100, sensor: thesis_resolver, amplifier: kollmorgen_servostar_sr03000}
    - {motor: kollmorgen_goldline_b_102_a_21, harmonic_drive: hd_csf_25_100, sensor: thesis_resolver, amplifier: kollmorgen_servostar_sr03000}
    - {motor: kollmorgen_goldline_b_102_a_21, harmonic_drive: hd_csf_25_100, sensor: thesis_resolver, amplifier: kollmorgen_servostar_sr03000}
    - {motor: electrocraft_s_240, harmonic_drive: hd_csf_14_100, sensor: renco_encoder_1000_lines, amplifier: copley_4122p}
    - {motor: electrocraft_e_372, harmonic_drive: hd_size_8_100, sensor: renco_encoder_1000_lines, amplifier: copley_4122p}
    - {motor: electrocraft_e_372, harmonic_drive: hd_size_8_100, sensor: renco_encoder_1000_lines, amplifier: copley_4122p}

# The source's validation (docs/source.md §6): minimum-time cubic moves at the Table 6.1
# limits (motors 1-3 at 240 deg/s, the wrist at its limits) and a move to the test point
# [0.3585, 0.3940, -0.0610] m, 1 kg payload, each repeated 30 times with the models' noise
# for the end-point repeatability of each move (hsarm_core.validate.thesis_moves). Accuracy
# and repeatability (accuracy_mm, repeatability_mm) come from the ISO 9283 pose test on the
# largest test cube about the test point, every error source on, 30 cycles at 100 % and
# 50 % speed, with the error budget and the kinematic calibration (hsarm_core.validate.accuracy).
validation:
  payload_kg: 1.0
  repetitions: 30
  moves: thesis
  controller: {law: pid}
  noise: {quantization: true, friction_variation: 0.1, start_offset_counts: 2, calibration_error_mm: 0.0}
  accuracy: {method: iso9283}
  duty_cycle: {dwell_s: 0.0, ambient_c: 40}

executor: local
report: {html: true, pdf: true}
