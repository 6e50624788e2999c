# The GoogleTest suite: unit tests run on 1 rank, parallel tests under mpirun on 2 (or more) ranks.
find_package(GTest REQUIRED)

add_library(sph_test_main STATIC mpi_test_main.cpp)
target_link_libraries(sph_test_main PUBLIC sphlib GTest::gtest)
target_link_libraries(sph_test_main PRIVATE sph_warnings)

set(SPH_MPIEXEC ${MPIEXEC_EXECUTABLE})
set(SPH_MPI_FLAGS --oversubscribe)

# sph_add_test(NAME source RANKS n [n ...]): one ctest entry per rank count.
function(sph_add_test name source)
  cmake_parse_arguments(ARG "" "" "RANKS" ${ARGN})
  if(NOT ARG_RANKS)
    set(ARG_RANKS 1)
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE sph_test_main sph_warnings)
  target_compile_definitions(${name} PRIVATE SPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                             SPH_BINARY="$<TARGET_FILE:sph>")
  add_dependencies(${name} sph)
  foreach(ranks IN LISTS ARG_RANKS)
    add_test(NAME ${name}_np${ranks}
             COMMAND ${SPH_MPIEXEC} ${SPH_MPI_FLAGS} -n ${ranks} $<TARGET_FILE:${name}>)
    set_tests_properties(${name}_np${ranks} PROPERTIES
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1"
      PROCESSORS ${ranks} TIMEOUT 600)
  endforeach()
endfunction()

sph_add_test(test_kernels test_kernels.cpp RANKS 1)
sph_add_test(test_riemann test_riemann.cpp RANKS 1)
sph_add_test(test_snapshot test_snapshot.cpp RANKS 1 2)
sph_add_test(test_snapshot_format test_snapshot_format.cpp RANKS 1 2)
sph_add_test(test_bad_snapshots test_bad_snapshots.cpp RANKS 1)
sph_add_test(test_scene test_scene.cpp RANKS 1 2)
sph_add_test(test_scene_input test_scene_input.cpp RANKS 1)
sph_add_test(test_neighbours test_neighbours.cpp RANKS 1)
sph_add_test(test_parallel test_parallel.cpp RANKS 2 3 4)
sph_add_test(test_neighbour_exchange test_neighbour_exchange.cpp RANKS 2 3 4)
sph_add_test(test_mpi_calls test_mpi_calls.cpp RANKS 2 3 4)
sph_add_test(test_timestep test_timestep.cpp RANKS 1)
sph_add_test(test_sod test_sod.cpp RANKS 1 2)
sph_add_test(test_cli test_cli.cpp RANKS 1)
sph_add_test(test_restart test_restart.cpp RANKS 1 2)
sph_add_test(test_failures test_failures.cpp RANKS 1 2)
sph_add_test(test_physics_terms test_physics_terms.cpp RANKS 1)
sph_add_test(test_decomposition test_decomposition.cpp RANKS 1)
sph_add_test(test_steady_state test_steady_state.cpp RANKS 1 2)
sph_add_test(test_implicit_viscosity test_implicit_viscosity.cpp RANKS 1 2)
sph_add_test(test_exact_sum test_exact_sum.cpp RANKS 1 2)
sph_add_test(test_stokes test_stokes.cpp RANKS 1 2)
sph_add_test(test_stokes_sphere test_stokes_sphere.cpp RANKS 2)
sph_add_test(test_conductivity test_conductivity.cpp RANKS 1 2)
sph_add_test(test_eos test_eos.cpp RANKS 1)
sph_add_test(test_initial_conditions_file test_initial_conditions_file.cpp RANKS 1 2)
sph_add_test(test_geometry_checks test_geometry_checks.cpp RANKS 1)
sph_add_test(test_watchdog test_watchdog.cpp RANKS 1 2)
sph_add_test(test_strong_shocks test_strong_shocks.cpp RANKS 1 2)
sph_add_test(test_sedov test_sedov.cpp RANKS 1 2)
sph_add_test(test_compatible_energy test_compatible_energy.cpp RANKS 1 2)

# hostile_corpus_commands: the hostile command lines of tools/hostile_corpus.sh (non-regular,
# missing and oversized scene files; bad --output, --set, --restart, --wall-time and initial-condition
# files) on 1 and 2 ranks, three at a time (so a refusal may take 10 s here, 5 s when run alone):
# each must exit 2 with an `sph: error:` line, none may crash, hang or be accepted. The scenes of
# tests/bad_scenes are test_scene's (in process, on 1 and 2 ranks); `bash tools/hostile_corpus.sh`
# runs them through the binary as well.
add_test(NAME hostile_corpus_commands
         COMMAND bash ${CMAKE_SOURCE_DIR}/tools/hostile_corpus.sh --sph $<TARGET_FILE:sph> --commands-only
                 --jobs 3 --timeout 20 --slow 10)
set_tests_properties(hostile_corpus_commands PROPERTIES TIMEOUT 300)

# The Python package python/sph, found through PYTHONPATH (no pip install needed); each test exits 77
# (skipped) without numpy/h5py. python_cavity_reference: the cavity reference solution;
# python_riemann: the exact Riemann solver against Toro; python_kernel_density: the Python kernels
# recompute the solver's summation density from its snapshots to 1e-12 (runs build/sph on small scenes).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(SPH_PYTHON_ENV "PYTHONPATH=${CMAKE_SOURCE_DIR}/python")
  add_test(NAME python_cavity_reference
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/python/tests/test_cavity_reference.py)
  add_test(NAME python_riemann
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/python/tests/test_riemann.py)
  add_test(NAME python_kernel_density
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/python/tests/test_kernel_density.py $<TARGET_FILE:sph>)
  # python_ic_file: a scene whose initial conditions are a file written by h5py runs (build/sph).
  add_test(NAME python_ic_file
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/python/tests/test_ic_file.py $<TARGET_FILE:sph>)
  # python_sedov: the exact Sedov-Taylor solution against published constants, the Euler equations,
  # the Rankine-Hugoniot jump and the blast energy.
  add_test(NAME python_sedov
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/python/tests/test_sedov.py)
  set_tests_properties(python_sedov PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 ENVIRONMENT "${SPH_PYTHON_ENV}")
  # python_smoothed_profile: the kernel convolution of the exact Sedov density (the peak measure's
  # bias, sph.compare_sedov) against kernel sums over particles laid out with that density.
  add_test(NAME python_smoothed_profile
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/python/tests/test_smoothed_profile.py)
  set_tests_properties(python_smoothed_profile PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 ENVIRONMENT "${SPH_PYTHON_ENV}")
  # python_compare_snapshots: the before/after tool matches particles by id and never reports
  # "identical" for a path with nothing to compare.
  add_test(NAME python_compare_snapshots
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/python/tests/test_compare_snapshots.py)
  set_tests_properties(python_compare_snapshots PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120
    ENVIRONMENT "${SPH_PYTHON_ENV}")
  # python_glass: sph.glass arrangements (2D/3D, periodic, reflective, tiled) have a uniform density as
  # the solver measures it (below 0.5 % and 1/20 of a Poisson arrangement's), no close pairs, no
  # lattice imprint, and are reproducible from their seed (runs build/sph).
  add_test(NAME python_glass
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/python/tests/test_glass.py $<TARGET_FILE:sph>)
  set_tests_properties(python_glass PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
    ENVIRONMENT "${SPH_PYTHON_ENV};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  set_tests_properties(python_cavity_reference python_riemann python_kernel_density python_ic_file PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 300 ENVIRONMENT "${SPH_PYTHON_ENV}")
  set_tests_properties(python_kernel_density python_ic_file PROPERTIES
    ENVIRONMENT "${SPH_PYTHON_ENV};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()

# python_trade: the trade atlas tool (sph.trade) on a 2-point grid of the seed Sod tube (one point
# refused as unstable), its CSV's command rerun, its Pareto front by wall or CPU time, its CPU seconds
# against a stand-in solver's own clock; exits 77 without PyYAML/matplotlib.
if(Python3_Interpreter_FOUND)
  add_test(NAME python_trade
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/python/tests/test_trade.py $<TARGET_FILE:sph>)
  set_tests_properties(python_trade PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${CMAKE_SOURCE_DIR}/python;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()

# python_stokes_reference: the finite-element Stokes reference of the sinking blob (Taylor-Hood
# against an exact solution, against a stream-function solve); exits 77 (skipped) without scikit-fem.
if(Python3_Interpreter_FOUND)
  add_test(NAME python_stokes_reference
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/python/tests/test_stokes_reference.py)
  set_tests_properties(python_stokes_reference PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_SOURCE_DIR}/python")
endif()

# python_blob_track_reference: the quasi-steady FE track of the sinking blob (the track integral against
# closed forms, the circle mean, the FE sinking speed converged); exits 77 (skipped) without scikit-fem.
if(Python3_Interpreter_FOUND)
  add_test(NAME python_blob_track_reference
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/python/tests/test_blob_track_reference.py)
  set_tests_properties(python_blob_track_reference PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_SOURCE_DIR}/python")
endif()

# python_stokes_sphere_reference: the 3D finite-element Stokes reference of the sinking sphere (Taylor-Hood
# on tetrahedra with the set-up's symmetry against an exact solution of the same symmetry); exits 77
# (skipped) without scikit-fem or sympy.
if(Python3_Interpreter_FOUND)
  add_test(NAME python_stokes_sphere_reference
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/python/tests/test_stokes_sphere_reference.py)
  set_tests_properties(python_stokes_sphere_reference PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_SOURCE_DIR}/python")
endif()

# python_ecosystem: swiftsimio and yt open the solver's 1D, 2D and 3D snapshots unchanged (densities
# with their units and values, a yt particle plot and a 3D SlicePlot); exits 77 (skipped, saying
# why) without swiftsimio or yt (bash tools/install_deps.sh --python installs them).
if(Python3_Interpreter_FOUND)
  add_test(NAME python_ecosystem
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/python/tests/test_ecosystem.py $<TARGET_FILE:sph>)
  set_tests_properties(python_ecosystem PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_SOURCE_DIR}/python;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()

# python_paraview: the run's snapshots.xmf (one temporal collection, the snapshots' times) and a PNG
# rendered headless by python/sph/render_paraview.py (pvbatch, under xvfb-run -a without a DISPLAY);
# exits 77 (skipped, saying why) without pvbatch or xvfb-run (Debian: apt-get install paraview xvfb).
if(Python3_Interpreter_FOUND)
  add_test(NAME python_paraview
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/python/tests/test_paraview.py $<TARGET_FILE:sph>)
  set_tests_properties(python_paraview PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_SOURCE_DIR}/python;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()
