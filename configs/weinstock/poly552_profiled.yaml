# The damped POLY552 vehicle (poly552_damped.yaml) on real wheel and rail profiles: instead of
# the cards' cone (α = 0.4) and profiled-wheel kg, the rolling-radius difference, contact angles
# and roll come from a contact-geometry table of a new wheel on 1:40 inclined rail (DYTSI's
# RSGEO table, every 10th row: dytsi_rsgeo_1in40_0.1mm.dat, provenance in its header). Its
# equivalent conicity is low at the centre (≈ 0.03) and rises towards the flange (≈ 0.09 at 6–7
# mm, flange contact from ≈ 7.9 mm, where the contact angle passes 0.3 rad), so a large motion
# sees a much more conical wheel than a small one. JV creep saturation (μ = 0.3) and a flange dead
# band after 7.9 mm (1e7 N/m) complete the wheel/rail interface; a wheelset 15 mm off centre has
# left the table and is taken as derailed.
#
# The result: the linearised vehicle starts to hunt at 61.31 m/s (a low-speed body-mode window,
# 19.8–25.9 m/s, closes again), but a flanging limit cycle grown above it survives far below —
# a subcritical (hard) onset:
#   vdsim hunting configs/weinstock/poly552_profiled.yaml --speeds "30:70:2.5"
description: POLY552 damped vehicle on a wheel/rail contact table (1:40), JV creep and flanges, 70 m/s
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
    geometry: {type: table, file: dytsi_rsgeo_1in40_0.1mm.dat, format: dytsi}
    flange: {clearance: "7.9 mm", stiffness: "1e7 N/m", flange_angle: "70 deg"}
    derailment_displacement: "15 mm"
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
  file: poly552_profiled.h5
