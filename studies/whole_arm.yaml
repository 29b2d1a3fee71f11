# Beyond the source: the whole arm designed (issue 10, docs/output.md).
#
# The three drives of the thesis study with their links as round aluminium 7075-T6 tubes
# (outer diameter and wall the decision variables: mass, centre of mass and inertia follow
# from the tube and the parts mounted on it, hsarm_core.members), the two-link with a
# counterweight behind the elbow allowed (and the five- and six-bar's forearm too: a tube
# coupler alone cannot balance the wrist and payload). Designed on the whole arm (design.whole_arm):
# the thesis arm's wrist bodies and tool, a payload of 0-1 kg at the tool, the rotors of
# the source's motors reflected through the joints' gears. Minimised: the motor-side
# inertia of the whole arm and the moving mass; bounded: the whole arm's worst decoupling
# and the first natural frequency of the arm with joints 2-6 flexible and joint 1, the
# base, held rigid (constraints.natural_frequency_modes: without_base): every drive at its
# softest slope K1 in series with the tubes' bending and the coupler paths, the wrist
# bodies, tool and the 1 kg payload on (design.arm_frequency, the same model as 'all').
# Drives of joints 1-3: CSG-32-100, not the source's CSF-25-100. With the CSF-25 (K1
# 31,000 N m/rad) no tube within the bounds below (up to 80 x 6 mm upper arm and forearm,
# 60 x 5 mm crank and couplers) lets even joints 2-3 alone (natural_frequency_modes:
# joints_2_3) reach 25 Hz: the solver stops at about 16 Hz with every tube at its upper
# bound. The requirement is the study's, the bounds are arm-tube sizes, so the drive is
# what changes: the CSG-32 (K1 67,000 N m/rad) is the next size a designer would take.
# Joint 5: see hardware below (the size-8 gear caps the wrist-pitch mode at 22.4 Hz).
# WHY WITHOUT THE BASE: with these parts no design meets 25 Hz on all modes (modes: all).
# The base mode binds: the inertia about the base axis of the turret, the wrist, the
# joint-4 motor and gear and the payload, at the outstretched arm, is already ~2.83 kg m^2
# with every tube at its lower bound and no counterweight, so the base's own frequency
# (joints 2-6 locked: an upper bound of the arm's) is 24.5 Hz at best (24.48 / 24.48 /
# 24.46 Hz, two-link / five-bar / six-bar), and whole-arm decoupling needs a counterweight
# that lowers it further (with modes: all the solver stops at 24.1-24.3 Hz, nothing
# feasible; tests/test_whole_arm_study.py). The CSG-32 has the largest K1 of the
# catalogue (hsarm catalog), so no catalogue drive on joint 1 helps: the base's mode is
# set by the turret and the base drive, and the design variables can only lower it (every
# mass adds m r^2 about the base axis). So the bound is on the modes the design can
# raise, and summary.json keeps the all-mode verdict:
# stiffness.first_natural_frequency_hz stays every joint's, stiffness.requirement says
# all_modes_met false, binding_joint 1, and the base K1 needed (Rayleigh's quotient:
# 71,100 / 72,000 / 72,100 N m/rad for the designs of this run, against 67,000; a size-40
# gear, not in the catalogue, no sourced data). The 25 Hz is not lowered.
# Geometry (lengths) is the source's. The forearm carries the joint-4 motor and gear
# (catalogue masses, hsarm catalog), the upper arm the elbow bearings (an estimate).
name: whole_arm
description: >-
  The two-link, five-bar and six-bar drives with tube links, designed for decoupled
  inertia of the whole arm (wrist, tool, 0-1 kg payload, rotors) with a first natural
  frequency of at least 25 Hz with joints 2-6 flexible (the base mode, which the base
  drive sets and which misses 25 Hz, reported apart).
arm: thesis
seed: 20261214

mechanisms:
  two_link:
    fixed:
      l2: {value: 0.30, unit: m}
      l3: {value: 0.376, unit: m}
    members:
      "2":
        section: round
        material: aluminium_7075_t6
        variables:
          outer_diameter: {lower: 30, upper: 80, initial: 50, unit: mm}
          wall: {lower: 1.5, upper: 6, initial: 3, unit: mm}
        mounted:
          - {name: elbow_bearings, mass_kg: 0.3, position_m: 0.30}
      "3":
        section: round
        material: aluminium_7075_t6
        variables:
          outer_diameter: {lower: 30, upper: 80, initial: 50, unit: mm}
          wall: {lower: 1.5, upper: 6, initial: 3, unit: mm}
        mounted:
          - {name: j4_motor_electrocraft_s_240, mass_kg: 1.1, position_m: 0.05}
          - {name: j4_gear_hd_csf_14_100, mass_kg: 0.52, position_m: 0.08}
    counterweights:
      - {link: "3", max_mass_kg: 8.0, max_distance_m: 0.25}
  five_bar:
    fixed:
      l2: {value: 0.30, unit: m}
      l3: {value: 0.22, unit: m}
      l4: {value: 0.30, unit: m}
      l5: {value: 0.376, unit: m}
    members:
      "2":
        section: round
        material: aluminium_7075_t6
        variables:
          outer_diameter: {lower: 30, upper: 80, initial: 50, unit: mm}
          wall: {lower: 1.5, upper: 6, initial: 3, unit: mm}
        mounted:
          - {name: elbow_bearings, mass_kg: 0.3, position_m: 0.30}
      "3":
        section: round
        material: aluminium_7075_t6
        variables:
          outer_diameter: {lower: 15, upper: 60, initial: 30, unit: mm}
          wall: {lower: 1, upper: 5, initial: 2, unit: mm}
      "4":
        section: round
        material: aluminium_7075_t6
        variables:
          outer_diameter: {lower: 15, upper: 60, initial: 30, unit: mm}
          wall: {lower: 1, upper: 5, initial: 2, unit: mm}
      "5":
        section: round
        material: aluminium_7075_t6
        variables:
          outer_diameter: {lower: 30, upper: 80, initial: 50, unit: mm}
          wall: {lower: 1.5, upper: 6, initial: 3, unit: mm}
        mounted:
          - {name: j4_motor_electrocraft_s_240, mass_kg: 1.1, position_m: 0.05}
          - {name: j4_gear_hd_csf_14_100, mass_kg: 0.52, position_m: 0.08}
    counterweights:
      - {link: "5", max_mass_kg: 8.0, max_distance_m: 0.25}
  six_bar:
    fixed:
      l2: {value: 0.30, unit: m}
      l3: {value: 0.22, unit: m}
      l4: {value: 0.30, unit: m}
      l5: {value: 0.376, unit: m}
      l6: {value: 0.30, unit: m}
      l6p: {value: 0.22, unit: m}
    members:
      "2":
        section: round
        material: aluminium_7075_t6
        variables:
          outer_diameter: {lower: 30, upper: 80, initial: 50, unit: mm}
          wall: {lower: 1.5, upper: 6, initial: 3, unit: mm}
        mounted:
          - {name: elbow_bearings, mass_kg: 0.3, position_m: 0.30}
      "3":
        section: round
        material: aluminium_7075_t6
        variables:
          outer_diameter: {lower: 15, upper: 60, initial: 30, unit: mm}
          wall: {lower: 1, upper: 5, initial: 2, unit: mm}
      "4":
        section: round
        material: aluminium_7075_t6
        variables:
          outer_diameter: {lower: 15, upper: 60, initial: 30, unit: mm}
          wall: {lower: 1, upper: 5, initial: 2, unit: mm}
      "5":
        section: round
        material: aluminium_7075_t6
        variables:
          outer_diameter: {lower: 30, upper: 80, initial: 50, unit: mm}
          wall: {lower: 1.5, upper: 6, initial: 3, unit: mm}
        mounted:
          - {name: j4_motor_electrocraft_s_240, mass_kg: 1.1, position_m: 0.05}
          - {name: j4_gear_hd_csf_14_100, mass_kg: 0.52, position_m: 0.08}
      "6":
        section: round
        material: aluminium_7075_t6
        variables:
          outer_diameter: {lower: 15, upper: 60, initial: 30, unit: mm}
          wall: {lower: 1, upper: 5, initial: 2, unit: mm}
    counterweights:
      - {link: "5", max_mass_kg: 8.0, max_distance_m: 0.25}

workspace:
  theta1_deg: [0]
  theta2_deg: {from: -17.5, to: 127.5, n: 13}
  theta3_deg: {from: -75, to: 75, n: 13}

objectives:
  - {name: whole_arm_decoupling_mean, weight: 1.0, scale: 0.01}
  - {name: whole_arm_reflected_inertia, weight: 1.0, scale: 1.0e-3}
  - {name: moving_mass, weight: 1.0, scale: 10.0}

constraints:
  decoupling_view: whole_arm
  decoupling_tolerance: 0.1
  natural_frequency_min_hz: 25.0
  natural_frequency_modes: without_base
  parallelogram_closure: true
  reach: {radius_min_m: 0.125, radius_max_m: 0.666}

whole_arm:
  payload_range_kg: [0.0, 1.0]
  n_payloads: 3

# The front of the worst whole-arm decoupling against the moving mass, from the lightest
# five-bar (no decoupling) to the mass of the study's five-bar: the other objectives free,
# the decoupling bound left out (the report marks the study's design, the source's partial
# decoupling and no decoupling).
pareto:
  - {mechanism: five_bar, x: moving_mass, y: whole_arm_decoupling_max, n_points: 6, hold: none, decoupling_bound: none, x_to: optimum}

solver: {n_starts: 8, max_iter: 300}
selection: {rule: source}

hardware:
  servo_period_ms: 1.0
  joints:
    - &big {motor: kollmorgen_goldline_b_102_a_21, harmonic_drive: hd_csg_32_100, sensor: thesis_resolver, amplifier: kollmorgen_servostar_sr03000}
    - *big
    - *big
    - {motor: electrocraft_s_240, harmonic_drive: hd_csf_14_100, sensor: renco_encoder_1000_lines, amplifier: copley_4122p}
    # Joint 5 (wrist pitch): the CSF-14-100 of joint 4, not the source's size-8 gear. With the
    # size 8 (K1 880 N m/rad, an estimate) the wrist-pitch mode under the 1 kg payload is
    # 22.4 Hz with every other joint rigid, whatever the tubes, so no design reaches 25 Hz
    # (run it with hd_size_8_100 to see). The CSF-14 (K1 4,700 N m/rad) is the next size in
    # the catalogue. The wrist bodies' masses stay the thesis arm's (the larger gear's extra
    # mass is not added: left out). Joint 6 keeps the size 8 (its mode is above 130 Hz).
    - {motor: electrocraft_e_372, harmonic_drive: hd_csf_14_100, sensor: renco_encoder_1000_lines, amplifier: copley_4122p}
    - {motor: electrocraft_e_372, harmonic_drive: hd_size_8_100, sensor: renco_encoder_1000_lines, amplifier: copley_4122p}

executor: local
report: {html: false, pdf: false}
