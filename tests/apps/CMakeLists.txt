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

add_test(NAME cli.rve.example.two_phase_short
         COMMAND ${FE2DEM} rve ${EX}/two_phase.prm --set "Simulation/Number of steps=2000"
                 --output ${CMAKE_CURRENT_BINARY_DIR}/two_phase)

add_test(NAME cli.rve.threads_give_the_same_result
         COMMAND ${HERE}/threads_same_result.sh ${FE2DEM} ${EX}/random_packing.prm
                 ${CMAKE_CURRENT_BINARY_DIR}/threads)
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
add_test(NAME cli.rve.error.adhesive_linear_wall
         COMMAND ${ERR} "wall z-: adhesion kc > 0 needs the plastic normal law" ${FE2DEM} rve
                 ${EX}/random_packing.prm --set "Wall contact/k1=5e6" --set "Walls/z-/Adhesion=1e6")
add_test(NAME cli.rve.time_step_of_particle_pairs
         COMMAND ${HERE}/time_step_contacts.sh ${FE2DEM} ${EX}/random_packing.prm
                 ${CMAKE_CURRENT_BINARY_DIR}/time_step_contacts)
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

# Physically impossible scenes: refused before any step, naming the parameter or the particle,
# and leaving no output folder behind.
set(REFUSED ${CMAKE_CURRENT_BINARY_DIR}/refused)
function(fe2dem_refused_scene name regex)
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -E env EXPECT_NO_OUTPUT=${REFUSED}/${name} ${ERR} "${regex}"
                   ${FE2DEM} ${ARGN} --output ${REFUSED}/${name})
endfunction()
set(SHORT --set "Simulation/Number of steps=10")
fe2dem_refused_scene(cli.rve.error.plasticity_depth_outside_the_law
  "particle contact: the plasticity depth phi_f = 1 must satisfy 0 <= phi_f < 1"
  rve ${EX}/random_packing.prm ${SHORT} --set "Contact/phi_f=1")
fe2dem_refused_scene(cli.rve.error.wall_law_checked_too
  "wall x-: the loading stiffness k1 must satisfy 0 < k1 <= k2"
  rve ${EX}/random_packing.prm ${SHORT} --set "Wall contact/k1=1e7")
fe2dem_refused_scene(cli.rve.error.over_critical_viscosity
  "normal viscosity gamma = 1 kg/s damps the contact of the two smallest particles over-critically.*below"
  rve ${EX}/random_packing.prm ${SHORT} --set "Contact/gamma=1")
fe2dem_refused_scene(cli.rve.error.zero_density_of_a_particle_file
  "Particles/Density: material 0 has density 0"
  rve ${EX}/two_particle_collision.prm --set "Particles/Density=0")
fe2dem_refused_scene(cli.rve.error.zero_density_of_a_second_material
  "Particles/Density: material 1 has density 0"
  rve ${EX}/random_packing.prm ${SHORT} --set "Particles/Density=2000, 0"
  --set "Particles/Generate/Material fractions=1, 1")
fe2dem_refused_scene(cli.rve.error.species_pair_of_an_unknown_material
  "Contact/Own laws for pairs: '2' is not a material of the scene \\(0 to 1"
  rve ${EX}/two_phase.prm ${SHORT} --set "Contact/Own laws for pairs=0-1, 1-1, 1-2")
fe2dem_refused_scene(cli.rve.error.species_pair_named_twice
  "Contact/Own laws for pairs names the pair of materials 1 and 0 twice"
  rve ${EX}/two_phase.prm ${SHORT} --set "Contact/Own laws for pairs=0-1, 1-1, 1-0")
fe2dem_refused_scene(cli.rve.error.species_with_plastic_and_linear_pairs
  "particle contact: the pairs of materials mix plastic normal laws"
  rve ${EX}/two_phase.prm ${SHORT} --set "Contact 1-1/phi_f=0" --set "Contact 1-1/kc=0")
fe2dem_refused_scene(cli.rve.error.species_law_checked_naming_its_pair
  "particle contact, materials 1-1: adhesion kc > 0 needs the plastic normal law"
  rve ${EX}/two_phase.prm ${SHORT} --set "Contact 1-1/phi_f=0")
fe2dem_refused_scene(cli.rve.error.particle_overlaps_a_wall
  "particle 0 overlaps wall z- by 4e-06 m \\(80 % of its radius\\).*Allow initial overlaps"
  rve ${EX}/wall_impact.prm --set "Particles/File=${HERE}/wall_overlap.csv")
fe2dem_refused_scene(cli.rve.error.particle_outside_its_box
  "particle 0 .* lies outside the Box \\(z from 0 to 4e-05 m\\)"
  rve ${EX}/wall_impact.prm --set "Particles/File=${HERE}/outside_box.csv")
fe2dem_refused_scene(cli.rve.error.box_smaller_than_a_particle
  "the Box is 4e-06 m wide in z, less than the diameter 1e-05 m of particle 0"
  rve ${EX}/wall_impact.prm --set "Box/Upper corner=2e-5, 2e-5, 4e-6")
fe2dem_refused_scene(cli.rve.error.radius_truncation_zero
  "'Radius truncation' must be > 0"
  rve ${EX}/random_packing.prm ${SHORT} --set "Particles/Generate/Radius truncation=0")
fe2dem_refused_scene(cli.rve.error.radii_reaching_zero
  "smallest radius allowed, mean - truncation std = -3e-06 m, must be > 0"
  rve ${EX}/random_packing.prm ${SHORT} --set "Particles/Generate/Radius standard deviation=0.8")
fe2dem_refused_scene(cli.rve.protocol.error.loading_before_sintering
  "Protocol/Stages: uniaxial needs a sintered .*sample, but would start from a fresh packing"
  rve ${PROJECT_SOURCE_DIR}/examples/paper/chain.prm --set "Protocol/Stages=uniaxial, sinter")
fe2dem_refused_scene(cli.rve.protocol.error.relaxing_before_sintering
  "Protocol/Stages: relax needs a sintered sample, but would start from a fresh packing"
  rve ${PROJECT_SOURCE_DIR}/examples/paper/chain.prm --set "Protocol/Stages=relax")
fe2dem_refused_scene(cli.rve.protocol.error.sintering_a_relaxed_sample
  "Protocol/Stages: sinter needs a fresh packing, but would start from the state after stage 'relax'"
  rve ${PROJECT_SOURCE_DIR}/examples/paper/chain.prm --set "Protocol/Stages=sinter, relax, sinter")
fe2dem_refused_scene(cli.curves.error.path_without_its_section
  "Paths/Names lists 'undescribed', but no .subsection Path undescribed. sets its Kind"
  curves ${PROJECT_SOURCE_DIR}/examples/curves/paths.prm --set "Paths/Names=compression, undescribed")

# The self-healing study's protocol through the CLI (examples/paper): chain, branch, bad input.
set(PAPER ${PROJECT_SOURCE_DIR}/examples/paper)
add_test(NAME cli.rve.protocol.prepare_load_heal
         COMMAND ${HERE}/protocol_runs.sh ${FE2DEM} ${PAPER} ${CMAKE_CURRENT_BINARY_DIR}/protocol)
set_tests_properties(cli.rve.protocol.prepare_load_heal PROPERTIES FIXTURES_SETUP protocol_chain)
add_test(NAME cli.rve.error.damaged_or_foreign_state_refused
         COMMAND ${HERE}/damaged_or_foreign_state_refused.sh ${FE2DEM} ${PAPER}
                 ${CMAKE_CURRENT_BINARY_DIR}/protocol
                 ${CMAKE_CURRENT_BINARY_DIR}/curves/one/samples
                 ${CMAKE_CURRENT_BINARY_DIR}/foreign_state)
set_tests_properties(cli.rve.error.damaged_or_foreign_state_refused PROPERTIES
  FIXTURES_REQUIRED "protocol_chain;curves_one")
add_test(NAME cli.rve.protocol.error.resume_needs_uniaxial_only
         COMMAND ${ERR} "Resume = true continues a saved uniaxial stage: set Stages = uniaxial"
                 ${FE2DEM} rve ${PAPER}/prepare.prm --set "Protocol/Uniaxial/Resume=true")
add_test(NAME cli.rve.protocol.error.lateral_stress
         COMMAND ${ERR} "Lateral stress > 0" ${FE2DEM} rve ${PAPER}/chain.prm
                 --set "Protocol/Uniaxial/Lateral stress=0")
add_test(NAME cli.rve.protocol.healing_agent_quick
         COMMAND ${HERE}/healing_agent_orders.sh ${FE2DEM} ${CMAKE_CURRENT_BINARY_DIR}/healing_agent)
add_test(NAME cli.rve.protocol.error.healing_material_not_in_the_scene
         COMMAND ${ERR} "Protocol/Uniaxial/Healing/Material = 1: the scene has 1 materials"
                 ${FE2DEM} rve ${PAPER}/chain.prm --set "Protocol/Uniaxial/Healing/Trigger=strain"
                 --set "Protocol/Uniaxial/Healing/Material=1")
add_test(NAME cli.rve.protocol.error.healing_material_not_a_number
         COMMAND ${ERR} "Healing/Material: 'agent' is neither 'any' nor a material index"
                 ${FE2DEM} rve ${PAPER}/chain.prm --set "Protocol/Uniaxial/Healing/Material=agent")
add_test(NAME cli.rve.protocol.error.plane_strain_along_the_loading_axis
         COMMAND ${ERR} "Plane strain axis = z is the loading axis" ${FE2DEM} rve
                 ${PAPER}/chain.prm --set "Protocol/Uniaxial/Plane strain axis=z")
fe2dem_refused_scene(cli.rve.error.material_region_without_a_density
  "Particles/Material regions: material 1, but Particles/Density gives 1 materials"
  rve ${EX}/random_packing.prm ${SHORT} --set "Particles/Material regions=1: 0, 0, 0, 1, 1, 0.5")
fe2dem_refused_scene(cli.rve.error.material_region_malformed
  "Particles/Material regions: material region '1: 0, 0, 0, 1, 1'.*six numbers needed"
  rve ${EX}/random_packing.prm ${SHORT} --set "Particles/Density=2000, 2000"
  --set "Particles/Generate/Material fractions=1, 0" --set "Particles/Material regions=1: 0, 0, 0, 1, 1")
fe2dem_refused_scene(cli.rve.protocol.error.material_regions_on_a_resumed_loading
  "Particles/Material regions with Protocol/Uniaxial/Resume = true.*remove the regions"
  rve ${PAPER}/uniaxial.prm --set "Protocol/Uniaxial/Resume=true"
  --set "Particles/Material regions=0: 0, 0, 0, 1, 1, 0.5")
add_test(NAME cli.rve.protocol.error.missing_prepared_sample
         COMMAND ${ERR} "no_such_sample.h5" ${FE2DEM} rve ${PAPER}/uniaxial.prm
                 --set "Simulation/Restart file=no_such_sample.h5")

# Homogenised curves (examples/curves): a tiny run of every path kind on two seeds, its output
# layout, the sample cache, 1 and 2 MPI ranks giving the same numbers, bad input.
set(CURVES ${PROJECT_SOURCE_DIR}/examples/curves/paths.prm)
set(CURVES_TINY --set "Sample/Particle counts=120" --set "Simulation/Progress=false")
set(CURVES_OUT ${CMAKE_CURRENT_BINARY_DIR}/curves)
add_test(NAME cli.curves.print_parameters COMMAND ${FE2DEM} curves --print-parameters)
set_tests_properties(cli.curves.print_parameters PROPERTIES
  PASS_REGULAR_EXPRESSION "subsection Path compression.*Healing strains.*subsection Sample")
add_test(NAME cli.curves.print_parameters_of_a_file COMMAND ${FE2DEM} curves ${CURVES} --print-parameters)
set_tests_properties(cli.curves.print_parameters_of_a_file PROPERTIES
  PASS_REGULAR_EXPRESSION "subsection Path cyclic.*subsection Path isotropic.*subsection Path shear")
# the runs prepare their samples afresh (Cache = false), the second one shared by two ranks
add_test(NAME cli.curves.run_one_rank
         COMMAND ${FE2DEM} curves ${CURVES} ${CURVES_TINY} --set "Sample/Cache=false"
                 --output ${CURVES_OUT}/one)
set_tests_properties(cli.curves.run_one_rank PROPERTIES FIXTURES_SETUP curves_one)
fe2dem_add_mpi_test(cli.curves.run_two_ranks 2
                    ${FE2DEM} curves ${CURVES} ${CURVES_TINY} --set "Sample/Cache=false"
                    --output ${CURVES_OUT}/two)
set_tests_properties(cli.curves.run_two_ranks PROPERTIES FIXTURES_SETUP curves_two)
add_test(NAME cli.curves.outputs_and_cache
         COMMAND ${HERE}/curves_outputs.sh ${FE2DEM} ${CURVES} ${CURVES_OUT}/one ${CURVES_TINY})
set_tests_properties(cli.curves.outputs_and_cache PROPERTIES FIXTURES_REQUIRED curves_one)
add_test(NAME cli.curves.two_ranks_match_one
         COMMAND ${HERE}/compare_curves.py ${CURVES_OUT}/one ${CURVES_OUT}/two)
set_tests_properties(cli.curves.two_ranks_match_one PROPERTIES FIXTURES_REQUIRED "curves_one;curves_two")
add_test(NAME cli.curves.error.unknown_path_kind
         COMMAND ${ERR} "<frobnicate> does not match.*Selection uniaxial stress" ${FE2DEM} curves
                 ${CURVES} --set "Path compression/Kind=frobnicate")
add_test(NAME cli.curves.error.missing_sample_file
         COMMAND ${ERR} "no_such_sample.h5' does not exist" ${FE2DEM} curves ${CURVES}
                 --set "Sample/Source=file" --set "Sample/Files=no_such_sample.h5")
add_test(NAME cli.curves.error.corrupt_sample_file
         COMMAND ${ERR} "not_a_state.bin.*must name prepared periodic samples" ${FE2DEM} curves
                 ${CURVES} --set "Sample/Source=file" --set "Sample/Files=${HERE}/not_a_state.bin"
                 --output ${CURVES_OUT}/corrupt)
add_test(NAME cli.curves.error.healing_never_reached
         COMMAND ${ERR} "healing strain 0.5.* is never reached" ${FE2DEM} curves ${CURVES}
                 --set "Path tension/Healing strains=0.5")
# a sample prepared above tc/50 says so, as fe2dem rve does
add_test(NAME cli.curves.time_step_warning_of_a_prepared_sample
         COMMAND ${FE2DEM} curves ${CURVES} ${CURVES_TINY} --set "Sample/Seeds=1"
                 --set "Paths/Names=compression" --set "Path compression/Increments=1"
                 --set "Simulation/Time step fraction=0.05" --set "Sample/Cache=false"
                 --output ${CURVES_OUT}/coarse_dt)
set_tests_properties(cli.curves.time_step_warning_of_a_prepared_sample PROPERTIES
  PASS_REGULAR_EXPRESSION "preparing 120 spheres \\(seed 1\\): warning: time step .* = tc/20")
# the paper-sized study parses completely (every path planned) before its samples are looked for
add_test(NAME cli.curves.example.paper_paths_parses
         COMMAND ${ERR} "no_such_sample.h5' does not exist" ${FE2DEM} curves
                 ${PROJECT_SOURCE_DIR}/examples/curves/paper_paths.prm
                 --set "Sample/Source=file" --set "Sample/Files=no_such_sample.h5")
add_test(NAME cli.curves.error.unknown_parameter
         COMMAND ${ERR} "Tangentt" ${FE2DEM} curves ${CURVES} --set "Path shear/Tangentt=none")

# FE^2 (fe2dem macro with Material/Model = rve, examples/fe2): the bar equals fe2dem curves on
# the same sample; a run killed mid-step restarts exactly; bad RVE input is refused, nothing
# written.
set(FE2 ${PROJECT_SOURCE_DIR}/examples/fe2)
set(FE2_OUT ${CMAKE_CURRENT_BINARY_DIR}/fe2)
add_test(NAME cli.fe2.print_parameters COMMAND ${FE2DEM} macro --print-parameters)
set_tests_properties(cli.fe2.print_parameters PROPERTIES
  PASS_REGULAR_EXPRESSION "rve: FE.2: a periodic DEM sample.*subsection RVE.*Steps per increment")
add_test(NAME cli.fe2.bar_equals_curves
         COMMAND ${HERE}/fe2_bar_matches_curves.sh ${FE2DEM} ${PROJECT_SOURCE_DIR} ${FE2_OUT}/bar)
add_test(NAME cli.macro.damaged_or_foreign_checkpoint_refused
         COMMAND ${HERE}/macro_damaged_checkpoint.sh ${FE2DEM}
                 ${PROJECT_SOURCE_DIR}/examples/macro/notched_bar.prm ${FE2_OUT}/damaged_checkpoint)
add_test(NAME cli.fe2.secant_update_same_curve_fewer_iterations
         COMMAND ${HERE}/fe2_secant_update.sh ${FE2DEM} ${PROJECT_SOURCE_DIR} ${FE2_OUT}/secant)
add_test(NAME cli.fe2.killed_run_restarts_exactly
         COMMAND ${HERE}/fe2_kill_restart.sh ${FE2DEM} ${PROJECT_SOURCE_DIR} ${FE2_OUT}/kill)
# scripts/calibrate_damage.py recovers the damage law's parameters from a curve it made
add_test(NAME cli.macro.calibrate_damage_recovers_known_parameters
         COMMAND ${HERE}/calibrate_damage_recovers.sh ${FE2DEM} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/calibrate)
# SIGKILL at random moments of real runs of each command; each killed run resumes from what it
# left to the uninterrupted run's results, byte for byte
foreach(command rve curves macro)
  set(kill_test cli.${command}.killed_at_random_moments)
  if(command STREQUAL macro)
    set(kill_test cli.fe2.killed_at_random_moments)
  endif()
  add_test(NAME ${kill_test}
           COMMAND ${HERE}/kill_at_random_moments.sh ${command} ${FE2DEM} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/killed/${command})
endforeach()
# the main job of scripts/demo
add_test(NAME cli.fe2.example.notched_quick
         COMMAND ${CMAKE_COMMAND} -E env FE2DEM=${FE2DEM} FE2_OUTPUT=${FE2_OUT}/examples
                 ${FE2}/run.sh --quick notched)
set_tests_properties(cli.fe2.example.notched_quick PROPERTIES FIXTURES_SETUP fe2_notched_quick)
# the adaptive FE² example (frozen points against full FE², with its plot); after the notched
# example, whose 64-sphere samples it shares
add_test(NAME cli.fe2.example.cyclic_quick
         COMMAND ${CMAKE_COMMAND} -E env FE2DEM=${FE2DEM} FE2_OUTPUT=${FE2_OUT}/examples
                 ${FE2}/run.sh --quick cyclic)
set_tests_properties(cli.fe2.example.cyclic_quick PROPERTIES FIXTURES_REQUIRED fe2_notched_quick)
# scripts/plot_fields.py decodes deal.II's compressed VTU: the last step's fields of the notched bar
add_test(NAME cli.fe2.plot_fields
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/plot_fields.py
                 ${FE2_OUT}/examples/notched_quick/no_healing/solution_0004.pvtu
                 --fields damage kc coordination --output ${FE2_OUT}/notched_fields.png)
set_tests_properties(cli.fe2.plot_fields PROPERTIES FIXTURES_REQUIRED fe2_notched_quick
                     PASS_REGULAR_EXPRESSION "wrote .*notched_fields.png")
# the two share the sample cache (output/fe2/samples under their folders): one at a time
set_tests_properties(cli.fe2.bar_equals_curves cli.fe2.killed_run_restarts_exactly
  cli.fe2.secant_update_same_curve_fewer_iterations PROPERTIES
  RESOURCE_LOCK fe2_samples)
add_test(NAME cli.fe2.error.not_a_sample_file
         COMMAND ${CMAKE_COMMAND} -E env EXPECT_NO_OUTPUT=${FE2_OUT}/refused ${ERR}
                 "not_a_state.bin' cannot be used: .*prepared periodic material point"
                 ${FE2DEM} macro ${FE2}/bar.prm --output ${FE2_OUT}/refused
                 --set "Material/RVE/Sample/Source=file"
                 --set "Material/RVE/Sample/Files=${HERE}/not_a_state.bin")
add_test(NAME cli.fe2.error.zero_steps_per_increment
         COMMAND ${CMAKE_COMMAND} -E env EXPECT_NO_OUTPUT=${FE2_OUT}/refused ${ERR}
                 "Material/RVE/Steps per increment = 0" ${FE2DEM} macro ${FE2}/bar.prm
                 --output ${FE2_OUT}/refused --set "Material/RVE/Steps per increment=0")
add_test(NAME cli.fe2.error.unknown_tangent
         COMMAND ${CMAKE_COMMAND} -E env EXPECT_NO_OUTPUT=${FE2_OUT}/refused ${ERR}
                 "magic.*contact network.perturbation.consistent.elastic" ${FE2DEM} macro ${FE2}/bar.prm
                 --output ${FE2_OUT}/refused --set "Material/RVE/Tangent=magic")
add_test(NAME cli.fe2.error.unstable_healing_adhesion
         COMMAND ${CMAKE_COMMAND} -E env EXPECT_NO_OUTPUT=${FE2_OUT}/refused ${ERR}
                 "Material/RVE/Healing/Adhesion = .*unstable" ${FE2DEM} macro ${FE2}/bar.prm
                 --output ${FE2_OUT}/refused --set "Material/RVE/Healing/Trigger=time"
                 --set "Material/RVE/Healing/Adhesion=1e13")
# a job whose boundary names no boundary of its mesh is refused before its RVEs are prepared
fe2dem_refused_scene(cli.fe2.error.unknown_boundary_refused_before_any_sample
  "Boundary conditions: boundary id 9"
  macro ${FE2}/bar.prm --set "Boundary conditions/Pressure=9: 1e7"
  --set "Material/RVE/Sample/Cache folder=${REFUSED}/cli.fe2.error.unknown_boundary_refused_before_any_sample/samples")
fe2dem_refused_scene(cli.macro.error.malformed_command_line "unexpected argument '--frobnicate'"
  macro ${FE2}/bar.prm --frobnicate)
set_tests_properties(cli.macro.error.malformed_command_line PROPERTIES
  PASS_REGULAR_EXPRESSION "exit 2 with the expected message")
set_tests_properties(cli.fe2.error.not_a_sample_file cli.fe2.error.zero_steps_per_increment
  cli.fe2.error.unknown_tangent cli.fe2.error.unstable_healing_adhesion PROPERTIES
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} RESOURCE_LOCK fe2_samples)

# The component study's continuum level (examples/component/study.sh --quick --levels
# continuum) against its stored numbers (docs/component.md).
add_test(NAME cli.component.quick_continuum_regression
         COMMAND ${HERE}/component_quick_regression.sh ${FE2DEM}
                 ${CMAKE_CURRENT_BINARY_DIR}/component_quick)
add_test(NAME cli.component.quick_continuum_regression_beam
         COMMAND ${HERE}/component_quick_regression.sh ${FE2DEM}
                 ${CMAKE_CURRENT_BINARY_DIR}/component_beam_quick beam)

# A component-study run killed mid-step continues under --resume from its checkpoint, with the
# uninterrupted curve and DEM work.
add_test(NAME cli.component.killed_run_resumes
         COMMAND ${HERE}/component_resume.sh ${FE2DEM} ${CMAKE_CURRENT_BINARY_DIR}/component_resume)

# Every macro job of the examples reads, meshes and names existing boundaries (fe2dem macro
# --check: no samples, no solve), full variants included, which the quick runs do not cover.
foreach(job macro/notched_bar macro/notched_bar_past_peak macro/lame_cylinder fe2/bar
            fe2/biaxial fe2/notched_bar fe2/notched_cyclic component/notched_bar component/fe2
            component/notched_beam component/fe2_beam)
  string(REPLACE "/" "." name ${job})
  add_test(NAME cli.examples.valid_job.${name}
           COMMAND ${FE2DEM} macro ${PROJECT_SOURCE_DIR}/examples/${job}.prm --check)
  set_tests_properties(cli.examples.valid_job.${name} PROPERTIES
                       PASS_REGULAR_EXPRESSION "a valid job")
endforeach()
fe2dem_refused_scene(cli.macro.error.notch_off_the_cells
  "the notches must be centred on whole cells"
  macro ${FE2}/notched_bar.prm --check --set "Mesh/Length=1")

# `include` lines resolve relative to the file that contains them (apps/prm_includes.h).
set(INC ${HERE}/includes)
fe2dem_refused_scene(cli.prm.error.include_of_a_missing_file
  "includes/missing.prm, line 2: include 'no_such_file.prm': there is no file .*includes/no_such_file.prm"
  macro ${INC}/missing.prm --check)
fe2dem_refused_scene(cli.prm.error.include_of_itself
  "includes/self.prm, line 2: include 'self.prm' includes itself" macro ${INC}/self.prm --check)
fe2dem_refused_scene(cli.prm.error.names_the_included_file_and_line
  "Line <3> of file <.*includes/unknown_entry.prm>: No entry with name <Polynomial degre>"
  macro ${INC}/nested/job.prm --check)
