# vdsim contact spec with a misspelt key (gauge_dept) and a wheel CSV with a NaN on line 4.
wheel: contact_bad_wheel.csv
rail: ../../../../shared/refdata/profiles/mbench_UIC60_v3.prr
gauge_dept: "14 mm"
axle_load: "100 kN"
rolling_radius: "460 mm"
