# The Manchester contact benchmark pair (shared/refdata/profiles/README.md): new S1002 wheels on
# new UIC60 rails, the 1:40 inclination built into the rail file, gauge 1435 mm measured 14 mm
# below the rail top, flange-back distance 1360 mm, r0 = 460 mm.
#   vdsim contact configs/contact/manchester_s1002_uic60.yaml -o s1002_uic60.dat
description: S1002 on UIC60 (inclination in the rail file), Manchester contact benchmark
wheel: profiles/mbench_S1002_v3.prw
rail: profiles/mbench_UIC60_v3.prr
inclination: none              # built into the rail profile
gauge: "1435 mm"
gauge_depth: "14 mm"
flange_back: "1360 mm"
flange_back_at: "-70 mm"       # S1002: the taping line (s = 0) is 70 mm from the back face
rolling_radius: "460 mm"
axle_load: "100 kN"            # a 10 t axle; Hertz patches and load sharing only
shifts: {max: "10 mm", step: "0.01 mm"}
