# `vdsim contact` end to end (issue 12), included from tests/CMakeLists.txt after cli_tests.cmake.
vdsim_cli_test(cli.contact_manchester RC 0
  MATCH "tan\\(gamma_e\\) at 3 mm = 0\\.18" "flange contact \\(angle > 0.3 rad\\) starts at y = 5\\.0"
        "two-point contact from 4\\.[45]"
  FILE ${cli_out}/s1002_uic60.dat
  COMMAND $<TARGET_FILE:vdsim> contact ${cfg}/contact/manchester_s1002_uic60.yaml
          --set "shifts={max: 8 mm, step: 0.05 mm}" -o ${cli_out}/s1002_uic60.dat --force)
vdsim_cli_test(cli.contact_bad_input RC 2
  MATCH "contact_bad_key.yaml:4:1: gauge_dept: unknown key" "contact_bad_wheel.csv:4"
  COMMAND $<TARGET_FILE:vdsim> contact ${bad}/contact_bad_key.yaml)
vdsim_cli_test(cli.check_poly552_s1002 RC 0 MATCH "ok — two_axle_vehicle"
  COMMAND $<TARGET_FILE:vdsim> check ${cfg}/weinstock/poly552_s1002_uic60.yaml)
