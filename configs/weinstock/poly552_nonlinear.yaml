# The damped POLY552 vehicle (poly552_damped.yaml) made nonlinear at the wheel/rail contact:
# Johnson-Vermeulen creep saturating at mu*N (mu = 0.3, N = the per-wheel load 20.75 kN, half the
# static axle load (M/2 + m) g = 41.5 kN), conical wheels with the card's kg, and flange contact after the
# 13/32 in lateral play of Weinstock's example (13/16 in total clearance) on a 1e7 N/m flange and
# rail stiffness. A wheelset more than clearance + 20 mm from the rails has derailed: the run stops.
# Linearised at the centred state (flanges out of contact) it is exactly the linear vehicle, whose
# critical speed is 94.5 ft/s. The cards' large gravitational stiffness (9.49e4 lb/ft, 32 times a
# cone's 2αW/l) keeps the wheelsets centred: flanging cycles exist down to 95 ft/s and none below
# (non-flanging cycles exist between 94.49 and ≈ 94.9 ft/s),
# so the branch meets zero amplitude at the linear critical speed (a supercritical, soft onset):
#   vdsim hunting configs/weinstock/poly552_nonlinear.yaml --speeds "50:120:5 ft/s"
# poly552_profiled.yaml puts the same vehicle on real wheel/rail profiles: a hard onset.
description: POLY552 damped vehicle with JV creep and flanges, 110 ft/s from a disturbance
model:
  type: two_axle_vehicle
  parameters:
    conicity: 0.4                              # ALPHA
    spring_half_spacing: "3.25 ft"             # B
    wheelset_yaw_inertia: "360 slug*ft^2"      # C
    body_cg_height: "4 ft"                     # E
    lateral_creep_coefficient: "3e6 lb"        # FL (lb is force here)
    longitudinal_creep_coefficient: "3e6 lb"   # FT
    semi_wheelbase_factor: 2                   # H: semi-wheelbase h*l = 5 ft
    body_roll_inertia: "4e3 slug*ft^2"         # I
    body_yaw_inertia: "12e3 slug*ft^2"         # J
    gravitational_yaw_stiffness: "1787 lb*ft/rad"  # KA
    gravitational_stiffness: "9.49e4 lb/ft"    # KG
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
    geometry: {type: conical}          # the card's conicity and kg
    flange: {clearance: "0.40625 in", stiffness: "1e7 N/m", flange_angle: "70 deg"}
speed: "110 ft/s"
initial_state:
  ws1.y: "5 mm"             # a disturbance of the leading wheelset
simulation:
  duration: "20 s"
  output_interval: "0.01 s"
integrator:
  method: bdf
  rtol: 1e-6
  max_steps: 100000
output:
  file: poly552_nonlinear.h5
