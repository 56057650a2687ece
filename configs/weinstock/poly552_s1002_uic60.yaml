# The damped POLY552 vehicle (poly552_damped.yaml) on the Manchester benchmark profiles, S1002
# wheels on UIC60 rails with the 1:40 inclination built into the rail file, gauge 1435 mm at
# 14 mm below the top, flange-back 1360 mm (shared/refdata/profiles/README.md). The contact
# geometry (Δr, contact angles, roll, contact positions, Hertz patches) is computed from the
# profiles when the config is read (`geometry: {type: profiles}`), with the vehicle's rolling
# radius (1.75 ft) at the wheel's taping line, over ±6.2 mm: the tread and the flange root,
# whose rising contact angle is the flange restoring force (beyond 6.25 mm the flange face takes
# over through a fold of the rigid kinematics, where a table cannot follow). JV creep (μ = 0.3);
# a wheelset 6.1 mm off centre has climbed onto the flange face and is taken as derailed. The
# linear critical speed (equivalent conicity and kg at the centred state):
#   vdsim critical-speed configs/weinstock/poly552_s1002_uic60.yaml --linear --speeds "5:120 m/s"
description: POLY552 damped vehicle on S1002/UIC60 (1:40) computed from the profiles
model:
  type: two_axle_vehicle
  parameters:
    conicity: 0.4                              # ALPHA (the table replaces it in the contact)
    spring_half_spacing: "3.25 ft"             # B
    wheelset_yaw_inertia: "360 slug*ft^2"      # C
    body_cg_height: "4 ft"                     # E
    lateral_creep_coefficient: "3e6 lb"        # FL (lb is force here)
    longitudinal_creep_coefficient: "3e6 lb"   # FT
    semi_wheelbase_factor: 2                   # H: semi-wheelbase h*l = 5 ft
    body_roll_inertia: "4e3 slug*ft^2"         # I
    body_yaw_inertia: "12e3 slug*ft^2"         # J
    gravitational_yaw_stiffness: "1787 lb*ft/rad"  # KA
    gravitational_stiffness: "9.49e4 lb/ft"    # KG (the table's own stiffness is used)
    contact_half_distance: "2.5 ft"            # L
    body_mass: "400 slug"                      # M
    wheelset_mass: "90 slug"                   # MS
    rolling_radius: "1.75 ft"                  # RO
    longitudinal_damping: "102.6 lb*s/ft"      # C1 (per spring)
    lateral_damping: "141.4 lb*s/ft"           # C2
    vertical_damping: "252.7 lb*s/ft"          # C3
    longitudinal_stiffness: "5e3 lb/ft"        # K1
    lateral_stiffness: "5e3 lb/ft"             # K2
    vertical_stiffness: "5e4 lb/ft"            # K3
  wheel_rail:
    friction_coefficient: 0.3
    creep: {law: johnson_vermeulen}
    axle_load: "41.5 kN"                       # (M/2 + MS) g: the static load of one axle
    geometry:
      type: profiles                           # computed once at load (README: contact from profiles)
      wheel: ../contact/profiles/mbench_S1002_v3.prw
      rail: ../contact/profiles/mbench_UIC60_v3.prr
      inclination: none                        # 1:40 built into the rail file
      gauge: "1435 mm"
      gauge_depth: "14 mm"
      flange_back: "1360 mm"
      flange_back_at: "-70 mm"
      shifts: {max: "6.2 mm", step: "0.02 mm"}   # to the flange root: beyond, the face folds
    derailment_displacement: "6.1 mm"
speed: "70 m/s"
initial_state:
  ws1.y: "5 mm"             # a disturbance of the leading wheelset
simulation:
  duration: "20 s"
  output_interval: "0.01 s"
integrator:
  method: bdf
  rtol: 1e-6
  max_steps: 200000
output:
  file: poly552_s1002_uic60.h5
