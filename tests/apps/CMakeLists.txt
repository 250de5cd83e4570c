# End-to-end tests of the fe2dem command: examples run, restart is exact, bad input fails
# clearly (non-zero exit and a message naming the cause).
set(FE2DEM $<TARGET_FILE:fe2dem>)
set(EX ${PROJECT_SOURCE_DIR}/examples/rve)
set(HERE ${CMAKE_CURRENT_SOURCE_DIR})
set(ERR ${HERE}/expect_error.sh)

add_test(NAME cli.rve.print_parameters COMMAND ${FE2DEM} rve --print-parameters)
set_tests_properties(cli.rve.print_parameters PROPERTIES
  PASS_REGULAR_EXPRESSION "Time step fraction.*Servo damping")

foreach(example two_particle_collision wall_impact)
  add_test(NAME cli.rve.example.${example}
           COMMAND ${FE2DEM} rve ${EX}/${example}.prm --output ${CMAKE_CURRENT_BINARY_DIR}/${example})
endforeach()
add_test(NAME cli.rve.example.random_packing_short
         COMMAND ${FE2DEM} rve ${EX}/random_packing.prm --set "Simulation/Number of steps=2000"
                 --output ${CMAKE_CURRENT_BINARY_DIR}/random_packing)

add_test(NAME cli.rve.restart_continues_exactly
         COMMAND ${HERE}/restart_continues.sh ${FE2DEM} ${EX}/random_packing.prm
                 ${CMAKE_CURRENT_BINARY_DIR}/restart)

add_test(NAME cli.rve.error.unknown_parameter
         COMMAND ${ERR} "Time stepp" ${FE2DEM} rve ${EX}/random_packing.prm
                 --set "Simulation/Time stepp=1")
add_test(NAME cli.rve.error.out_of_range
         COMMAND ${ERR} "Time step fraction" ${FE2DEM} rve ${EX}/random_packing.prm
                 --set "Simulation/Time step fraction=0.5")
add_test(NAME cli.rve.error.unstable_time_step
         COMMAND ${ERR} "tc/10" ${FE2DEM} rve ${EX}/random_packing.prm
                 --set "Simulation/Time step=1e-10")
add_test(NAME cli.rve.error.overlapping_particles
         COMMAND ${ERR} "particles 0 and 1 overlap.*Allow initial overlaps" ${FE2DEM} rve
                 ${EX}/two_particle_collision.prm --set "Particles/File=${HERE}/overlapping.csv")
add_test(NAME cli.rve.error.corrupt_restart
         COMMAND ${ERR} "not_a_state.bin" ${FE2DEM} rve ${EX}/random_packing.prm
                 --set "Simulation/Restart file=${HERE}/not_a_state.bin")
add_test(NAME cli.rve.error.missing_particle_file
         COMMAND ${ERR} "no_such.csv" ${FE2DEM} rve ${EX}/two_particle_collision.prm
                 --set "Particles/File=no_such.csv")
add_test(NAME cli.unknown_subcommand COMMAND ${ERR} "unknown subcommand" ${FE2DEM} frobnicate)
add_test(NAME cli.rve.error.runaway_particle_keeps_last_good_state
         COMMAND ${HERE}/diverged_keeps_last_good.sh ${FE2DEM} ${EX}/two_particle_collision.prm
                 ${HERE}/runaway.csv ${CMAKE_CURRENT_BINARY_DIR}/runaway)

# The self-healing study's protocol through the CLI (examples/paper): chain, branch, bad input.
set(PAPER ${PROJECT_SOURCE_DIR}/examples/paper)
add_test(NAME cli.rve.protocol.prepare_load_heal
         COMMAND ${HERE}/protocol_runs.sh ${FE2DEM} ${PAPER} ${CMAKE_CURRENT_BINARY_DIR}/protocol)
add_test(NAME cli.rve.protocol.error.resume_needs_uniaxial_only
         COMMAND ${ERR} "Resume = true continues a saved uniaxial stage: set Stages = uniaxial"
                 ${FE2DEM} rve ${PAPER}/prepare.prm --set "Protocol/Uniaxial/Resume=true")
add_test(NAME cli.rve.protocol.error.lateral_stress
         COMMAND ${ERR} "Lateral stress > 0" ${FE2DEM} rve ${PAPER}/chain.prm
                 --set "Protocol/Uniaxial/Lateral stress=0")
add_test(NAME cli.rve.protocol.error.missing_prepared_sample
         COMMAND ${ERR} "no_such_sample.h5" ${FE2DEM} rve ${PAPER}/uniaxial.prm
                 --set "Simulation/Restart file=no_such_sample.h5")
