# Coupled tests (label coupled): OpenFOAM cases run end to end with
# percolationFoam, each checked against a result derived outside the code.
# They need the solver built by ./Allwmake (platforms/bin/percolationFoam)
# and fail with that message when it is missing. Each runs in its own folder
# under the build tree.
#   ctest -L coupled

function(coupledTest name script)
    add_test(NAME ${name}
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${CMAKE_CURRENT_BINARY_DIR}/${name})
    set_tests_properties(${name} PROPERTIES LABELS coupled TIMEOUT 600)
endfunction()

coupledTest(sphere_dropped_on_plane_rests_at_hertz_static_overlap dropOnPlane/run.sh)
coupledTest(restarted_drop_continues_exactly dropOnPlaneRestart/run.sh)
coupledTest(sphere_thrown_in_box_stays_inside_and_rests_on_its_floor dropInBox/run.sh)
coupledTest(input_errors_name_file_line_and_keyword inputErrors/run.sh)
coupledTest(percolation_conserves_fines_and_none_exits_before_free_fall percolation/run.sh)
coupledTest(restarted_percolation_continues_its_statistics percolationRestart/run.sh)
coupledTest(percolation_input_errors_name_file_and_keyword percolationInputErrors/run.sh)
coupledTest(trajectories_are_output_only_and_reproduce_the_samples percolationTrajectories/run.sh)
coupledTest(fixed_bed_pressure_drop_follows_ergun fixedBedErgun/run.sh)
coupledTest(single_sphere_settles_at_the_drag_law_terminal_velocity settlingSphere/run.sh)

# The DEM-only run the gas-off mode is compared with (demLib alone)
add_executable(demOnlyRun gasOffMatchesDem/demOnlyRun.cpp)
target_link_libraries(demOnlyRun PRIVATE demLib)
target_compile_options(demOnlyRun PRIVATE -Wall -Wextra)
add_test(NAME gas_off_reproduces_the_dem_only_run
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gasOffMatchesDem/run.sh
            ${CMAKE_CURRENT_BINARY_DIR}/gas_off_reproduces_the_dem_only_run $<TARGET_FILE:demOnlyRun>)
set_tests_properties(gas_off_reproduces_the_dem_only_run PROPERTIES LABELS coupled TIMEOUT 600)
coupledTest(restarted_gas_run_continues_to_round_off gasRestart/run.sh)
coupledTest(damaged_checkpoint_restarts_from_the_previous_write damagedCheckpointRestart/run.sh)
coupledTest(signal_stops_the_run_with_its_state_written signalStop/run.sh)
coupledTest(outputs_open_in_vtk_readers readers/run.sh)
coupledTest(fed_spheres_hold_up_rate_times_height_over_terminal_velocity feedHoldUp/run.sh)
set_tests_properties(outputs_open_in_vtk_readers PROPERTIES SKIP_RETURN_CODE 77)

# Parallel runs (label parallel): decomposePar, mpirun -np N percolationFoam
# -parallel, reconstructPar, as etc/RunFunctions runs them (Open MPI with
# --oversubscribe beyond the cores; as root with its allow-run-as-root
# settings), each against the serial run of the same case
function(parallelTest name script)
    add_test(NAME ${name}
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${CMAKE_CURRENT_BINARY_DIR}/${name})
    set_tests_properties(${name} PROPERTIES LABELS parallel TIMEOUT 600 PROCESSORS 2)
endfunction()
parallelTest(parallel_gas_off_run_is_the_serial_run_bit_for_bit parallel/gasOffRanks.sh)
parallelTest(parallel_fixed_bed_gas_matches_serial_to_solver_tolerance parallel/fixedBedRanks.sh)
parallelTest(parallel_settling_sphere_crosses_the_processor_boundary_at_its_serial_velocity parallel/settlingSphereRanks.sh)
parallelTest(parallel_stop_and_errors_reach_every_rank parallel/stopRanks.sh)
parallelTest(parallel_dem_divided_among_ranks_follows_the_serial_run parallel/gasOffDomains.sh)
parallelTest(parallel_feed_with_the_dem_divided_keeps_every_particle parallel/feedDomains.sh)
parallelTest(parallel_counter_current_statistics_agree_with_serial parallel/counterCurrentRanks.sh)

# The picture of the bed (utilities/renderBed; VTK's Python module, offscreen
# through xvfb-run): no solver run, so label unit
add_test(NAME bed_picture_is_a_png_of_the_requested_size
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bedPicture/run.sh ${CMAKE_CURRENT_BINARY_DIR}/bed_picture_is_a_png_of_the_requested_size)
set_tests_properties(bed_picture_is_a_png_of_the_requested_size PROPERTIES LABELS unit TIMEOUT 120 SKIP_RETURN_CODE 77)

# The regime map's terminal velocity (cases/holdUp/regimeMap.sh) against the
# Stokes and Newton limits and the force balance: no solver run, so label unit
add_test(NAME hold_up_regime_map_terminal_velocity_meets_the_stokes_and_newton_limits
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/holdUpRegimeMap/terminalVelocity.sh)
set_tests_properties(hold_up_regime_map_terminal_velocity_meets_the_stokes_and_newton_limits PROPERTIES LABELS unit TIMEOUT 60)

# Models of the solver and of the preparation against values computed from
# the input alone (small cases, a few seconds each)
coupledTest(voidfraction_of_a_cell_is_one_minus_its_spheres_volume stillGasSpheres/voidFraction.sh)
coupledTest(pressure_gradient_force_in_still_gas_is_the_buoyancy stillGasSpheres/buoyancy.sh)
coupledTest(trimmed_bed_keeps_the_spheres_whose_centre_is_not_above_the_cut preparedBed/trim.sh)
coupledTest(fines_are_released_inside_their_region_above_the_bed preparedBed/release.sh)
coupledTest(fines_released_without_a_bed_exit_at_the_free_fall_time noBedFreeFall/run.sh)
coupledTest(sphere_bouncing_in_a_closed_box_follows_the_billiard_with_hertz_contacts boxBilliard/run.sh)

# Fuzzed input (label coupled): constant/demProperties and constant/particles
# of the small cases mutated many times (seeded), each run with -checkOnly or
# for two outer steps under a timeout: a named error or a correct run, never a
# crash, a hang or a silent acceptance; and the inputs with which it found
# bugs, one test each
coupledTest(fuzzed_input_ends_in_a_named_error_or_a_correct_run fuzzInput/run.sh)
set_tests_properties(fuzzed_input_ends_in_a_named_error_or_a_correct_run PROPERTIES TIMEOUT 300)
coupledTest(inputs_found_by_the_fuzzer_end_in_named_errors fuzzInput/regressions.sh)

# The counter-current figure (cases/counterCurrent/plot.gp) from a table of
# Allrun's layout: no solver run, so label unit
add_test(NAME counter_current_plot_draws_the_table
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/counterCurrentPlot/run.sh ${CMAKE_CURRENT_BINARY_DIR}/counter_current_plot_draws_the_table)
set_tests_properties(counter_current_plot_draws_the_table PROPERTIES LABELS unit TIMEOUT 120 SKIP_RETURN_CODE 77)
