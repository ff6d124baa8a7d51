find_package(Catch2 2.13 REQUIRED)
# The tests may include any folder (the layers' own targets see only theirs: cmake/WhipLayers.cmake).
include_directories(${PROJECT_SOURCE_DIR})
include(Catch)

file(GLOB WHIP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(whip_tests main.cpp ${WHIP_TEST_SOURCES})
target_link_libraries(whip_tests PRIVATE whip::studies whip_baseline Catch2::Catch2)
whip_set_warnings(whip_tests)
target_compile_definitions(whip_tests PRIVATE WHIP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
# Under the sanitizers, Catch2 v2's registry teardown trips ASan's
# alloc-dealloc-mismatch check after every test has passed (scripts/test-sanitizers.sh).
if(WHIP_SANITIZE)
  set(WHIP_CATCH_ENV ENVIRONMENT "ASAN_OPTIONS=alloc_dealloc_mismatch=0:detect_leaks=1:halt_on_error=1")
endif()
catch_discover_tests(whip_tests PROPERTIES ${WHIP_CATCH_ENV})

# The layout rules (issue 12): a thin apps/cli, no CLI flag in a library
# message, dependencies one way; and the checker's own self-test.
add_test(NAME layout_rules COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_layout.py ${PROJECT_SOURCE_DIR})
# The speed smoke check (issue 35 item 3): the controlled step's ratio to the
# 6-D baseline ABA, in one process, against the figure in data/bench/step_ratio.json.
if(WHIP_SANITIZE)
  # An instrumented build's ratio is no speed figure: the Release suite runs it.
  message(STATUS "step_speed_ratio (label bench) not registered: WHIP_SANITIZE is on")
else()
  add_test(NAME step_speed_ratio COMMAND $<TARGET_FILE:whip_step_ratio> check ${PROJECT_SOURCE_DIR}/data/bench/step_ratio.json)
  set_tests_properties(step_speed_ratio PROPERTIES LABELS bench TIMEOUT 600)
endif()
add_test(NAME layout_rules_selftest COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_layout.py --self-test)

# Command-line behaviour of the spatial task (exit codes, one-line errors).
if(TARGET whip)
  # The golden-output record (issue 12): every documented example command gives
  # the same JSON, to every printed digit, except the timing keys.
  if(WHIP_HAVE_MUJOCO)
    set(WHIP_GOLDEN_MUJOCO 1)
  else()
    set(WHIP_GOLDEN_MUJOCO 0)
  endif()
  add_test(NAME golden_outputs
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/golden/check_golden.py $<TARGET_FILE:whip>
                   --mujoco ${WHIP_GOLDEN_MUJOCO})
  set_tests_properties(golden_outputs PROPERTIES TIMEOUT 600)
  add_test(NAME cli_spatial_task COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_spatial_task.sh $<TARGET_FILE:whip>)
  add_test(NAME cli_direction COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_direction.sh $<TARGET_FILE:whip>)
  add_test(NAME cli_ball_shoulder COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_ball_shoulder.sh $<TARGET_FILE:whip>)
  # The sweep runner (issue 18): threads 1, 2, 3 give one table; kill -9 and resume; bad specs.
  add_test(NAME cli_sweep COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_sweep.sh $<TARGET_FILE:whip>
                                  ${PROJECT_SOURCE_DIR}/data/sweeps/small_landscape.json)
  if(WHIP_HAVE_MPI)
    add_test(NAME cli_sweep_mpi COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_sweep_mpi.sh $<TARGET_FILE:whip>
                                        ${PROJECT_SOURCE_DIR}/data/sweeps/small_landscape.json ${WHIP_MPIEXEC})
    set_tests_properties(cli_sweep_mpi PROPERTIES LABELS mpi)
  endif()
  add_test(NAME cli_contacts COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_contacts.sh $<TARGET_FILE:whip>)  # issue 39
  # The tapered-whip study (issue 19): a tip-speed sweep over the taper and its h/2 check script.
  add_test(NAME cli_taper COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_taper.sh $<TARGET_FILE:whip>
                                  ${PROJECT_SOURCE_DIR}/scripts/check-tip-speed.py)
  # Every command that writes, on a device that fails writes (issue 13): exit 4, no truncated result.
  add_test(NAME cli_full_disk COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_full_disk.sh $<TARGET_FILE:whip>
                                      ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli_full_disk PROPERTIES TIMEOUT 600)
  # optimize --resume, --force and the folder lock (issue 23).
  add_test(NAME cli_optimize_resume COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_optimize_resume.sh $<TARGET_FILE:whip>)
  # The acceptance run: 600 evaluations of the fitted planar task, kill -9 at ~30 %, resumed (label slow).
  add_test(NAME cli_optimize_resume_600 COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_optimize_resume.sh $<TARGET_FILE:whip> 600)
  set_tests_properties(cli_optimize_resume_600 PROPERTIES TIMEOUT 900 LABELS slow)
  # Bad input everywhere (issue 23): >= 60 cases, exit code, one error line naming the value, no output left.
  add_test(NAME cli_bad_input COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_input.py $<TARGET_FILE:whip>)
  set_tests_properties(cli_bad_input PROPERTIES TIMEOUT 600)
  # One CLI vocabulary (issue 22): --help, --json, --quiet on every command; shared options alike everywhere.
  add_test(NAME cli_vocabulary COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_vocabulary.py $<TARGET_FILE:whip>)
  set_tests_properties(cli_vocabulary PROPERTIES TIMEOUT 300)
  # SIGINT / SIGTERM stop optimize, landscape and sweep cleanly (issue 23).
  add_test(NAME cli_interrupt COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_interrupt.sh $<TARGET_FILE:whip>
                                      ${PROJECT_SOURCE_DIR}/data/sweeps/small_landscape.json)
  set_tests_properties(cli_interrupt PROPERTIES TIMEOUT 600)
  add_test(NAME cli_landscape_resume COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_landscape_resume.sh $<TARGET_FILE:whip>)
  set_tests_properties(cli_landscape_resume PROPERTIES TIMEOUT 600)
  # energy --resume (issue 33): kill -9 after half the runs, resume: the files of an uninterrupted study.
  add_test(NAME cli_energy_resume COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_energy_resume.sh $<TARGET_FILE:whip>)
  set_tests_properties(cli_energy_resume PROPERTIES TIMEOUT 600)
  # Every option of every command with "", nan, inf, -1, 1e308, 4.9e-324, abc, bad lists and bad paths (issue 33).
  if(WHIP_SANITIZE)  # every 7th case: each run is ~20x slower under the sanitizers
    set(_probe_args --stride 7)
  endif()
  add_test(NAME cli_option_probe COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_option_probe.py $<TARGET_FILE:whip>
                                         ${_probe_args})
  set_tests_properties(cli_option_probe PROPERTIES TIMEOUT 1800)
  # Determinism (issue 23): same bytes across two runs and 1, 2, 3 threads, timings apart.
  add_test(NAME cli_determinism COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_determinism.sh $<TARGET_FILE:whip>)
  set_tests_properties(cli_determinism PROPERTIES TIMEOUT 600)
  if(WHIP_SANITIZE)
    # Under the sanitizers (scripts/test-sanitizers.sh skips label slow) each of these scripts, which run
    # hundreds of simulations, took 4 to 8 minutes on 2 cores (load 5); the Release run covers them.
    set_tests_properties(golden_outputs cli_optimize_resume cli_sweep cli_interrupt cli_landscape_resume cli_determinism
                         PROPERTIES LABELS slow)
    # The resume test at a reduced size runs under the sanitizers (issue 33): kill -9 at about 30 % of 40
    # evaluations, resume, grow --evals, other settings refused. cli_energy_resume runs at its full size.
    add_test(NAME cli_optimize_resume_small COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_optimize_resume.sh $<TARGET_FILE:whip> 40)
    set_tests_properties(cli_optimize_resume_small PROPERTIES TIMEOUT 900)
    # OpenMPI unloads its dlopen'ed components at MPI_Finalize, so LeakSanitizer cannot name their frames
    # ("<unknown module>") and no suppression by library can match them: the ranks run without the leak
    # check (the address and undefined-behaviour checks stay on).
    if(WHIP_HAVE_MPI)
      set_tests_properties(cli_sweep_mpi PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:halt_on_error=1")
    endif()
  endif()
  if(NOT WHIP_SANITIZE)  # a 2 GB address-space limit; ASan's shadow memory does not fit in one
    add_test(NAME cli_thread_limit COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_thread_limit.sh $<TARGET_FILE:whip>)
  endif()
  # A signal while simulate or evaluate writes its result (issue 33): no NAME.part-PID left.
  add_test(NAME cli_signal_temporaries COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_signal_temporaries.sh $<TARGET_FILE:whip>)
  set_tests_properties(cli_signal_temporaries PROPERTIES TIMEOUT 300)
  # CVODE at every breakpoint (issue 31): D on a grid with 0.5245, 0.6 and 0.7, three t0, simulate at 300 Hz.
  add_test(NAME cli_cvode_breakpoints COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_cvode_breakpoints.sh $<TARGET_FILE:whip>)
  set_tests_properties(cli_cvode_breakpoints PROPERTIES TIMEOUT 900)
  add_test(NAME cli_movement COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_movement.sh $<TARGET_FILE:whip>)
  # The results table (docs/results.md) reproduces from data/movements/best_known.json to 1e-9 m.
  add_test(NAME cli_results_reproduce COMMAND whip results --check --tolerance 1e-9)
  # Issue 34: --accuracy converged within 0.05 mm of CVODE (rtol 1e-10) on every best-known entry, both run here.
  add_test(NAME cli_converged COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_converged.py $<TARGET_FILE:whip>
                                      ${PROJECT_SOURCE_DIR}/data/movements/best_known.json)
  set_tests_properties(cli_converged PROPERTIES TIMEOUT 900)
  # The equal-budget comparison (docs/results.md) reproduces from data/movements/equal_budget.json to 1e-9 m,
  # and its scripts (results-runs.sh: same search per family, resume; results-equal-budget.py) on a tiny budget.
  add_test(NAME cli_results_equal_budget COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/results-equal-budget.py
                                                 --check --whip $<TARGET_FILE:whip>)
  add_test(NAME cli_results_runs COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_results_runs.sh ${PROJECT_SOURCE_DIR}
                                         ${PROJECT_BINARY_DIR})
  # The plot scripts of docs/results.md's figures on a trajectory CSV (python3-matplotlib).
  add_test(NAME plot_submovements COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/plot_submovements.sh $<TARGET_FILE:whip>
                                          ${PROJECT_SOURCE_DIR})
  # MJCF import and `whip animate` (python3-matplotlib, python3-pil; ffmpeg optional).
  add_test(NAME cli_mjcf_animate
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_mjcf_animate.sh $<TARGET_FILE:whip> ${CMAKE_CURRENT_SOURCE_DIR}/data)
  # "did you mean", conversion errors naming the type, errors pointing at the command's --help, old aliases.
  add_test(NAME cli_suggestions COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_suggestions.py $<TARGET_FILE:whip>)
  # The browser viewer (`whip animate --out FILE.html`) in headless Chromium: the page's time and tip at t*
  # against the CSV, through JavaScript (Debian chromium, libjs-three: a missing one fails the configure).
  # Its twin loads a copy whose embedded samples were shifted by one step, and must fail.
  find_program(WHIP_CHROMIUM NAMES chromium chromium-browser)
  find_file(WHIP_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH)
  if(NOT WHIP_CHROMIUM OR NOT WHIP_THREE_JS)
    message(FATAL_ERROR "the viewer tests need Debian chromium and libjs-three (chromium: '${WHIP_CHROMIUM}', "
                        "three.min.js: '${WHIP_THREE_JS}'): run scripts/install-deps.sh")
  endif()
  add_test(NAME viewer_chromium COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/viewer_chromium.py
                                        $<TARGET_FILE:whip> ${WHIP_CHROMIUM})
  add_test(NAME viewer_chromium_shifted COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/viewer_chromium.py
                                                $<TARGET_FILE:whip> ${WHIP_CHROMIUM} --shift)
  set_tests_properties(viewer_chromium viewer_chromium_shifted PROPERTIES LABELS browser TIMEOUT 300)
  set_tests_properties(viewer_chromium_shifted PROPERTIES WILL_FAIL TRUE)
  # The authors' targets T4-T6, --params authors, --objective hit and whip sensitivity (issue 38).
  add_test(NAME cli_authors COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_authors.py $<TARGET_FILE:whip>
                                    ${CMAKE_CURRENT_SOURCE_DIR}/data)
  set_tests_properties(cli_authors PROPERTIES TIMEOUT 600)
endif()

# The installable package (issue 20): cmake --install to a temporary prefix,
# then examples/ configured with find_package(whip CONFIG REQUIRED), built and run.
# Under the sanitizers the example links the sanitizer runtimes, and the
# installed module's import is left to python_module (which preloads them).
if(TARGET whip_python AND NOT WHIP_SANITIZE)
  set(WHIP_INSTALL_TEST_PYTHON ${WHIP_PYTHON_EXECUTABLE} ${WHIP_PYTHON_INSTALL_DIR})
else()
  set(WHIP_INSTALL_TEST_PYTHON - -)
endif()
if(WHIP_SANITIZE)
  set(WHIP_INSTALL_TEST_LDFLAGS -fsanitize=address,undefined)
else()
  set(WHIP_INSTALL_TEST_LDFLAGS "")
endif()
add_test(NAME install_example
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install_example.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${WHIP_INSTALL_TEST_PYTHON} "${WHIP_INSTALL_TEST_LDFLAGS}")
set_tests_properties(install_example PROPERTIES TIMEOUT 600 LABELS install)

# The Python module's pytest suite (label python): from the build tree, against the C++ CLI.
if(TARGET whip_python)
  add_test(NAME python_module
           COMMAND ${WHIP_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set(WHIP_PYTEST_ENV "PYTHONPATH=${PROJECT_BINARY_DIR}/python;WHIP_EXE=$<TARGET_FILE:whip>")
  if(WHIP_SANITIZE)  # an instrumented module loads into python only after the sanitizer runtimes
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE _asan OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE _ubsan OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND WHIP_PYTEST_ENV "LD_PRELOAD=${_asan}:${_ubsan}" "ASAN_OPTIONS=detect_leaks=0:alloc_dealloc_mismatch=0")
  endif()
  set_tests_properties(python_module PROPERTIES LABELS python TIMEOUT 600 ENVIRONMENT "${WHIP_PYTEST_ENV}")
  # Not under the sanitizers (the kernel would preload them into every process of
  # Jupyter, and the 600 evaluations would take ten times as long); python_module is.
  if(NOT WHIP_SANITIZE)
    # The notebook, executed (Debian python3-nbconvert, python3-ipykernel): the main job, its plots, the checks it ends with.
    execute_process(COMMAND ${WHIP_PYTHON_EXECUTABLE} -c "import nbconvert, ipykernel" RESULT_VARIABLE _missing
                    OUTPUT_QUIET ERROR_QUIET)
    if(_missing)
      message(FATAL_ERROR "${WHIP_PYTHON_EXECUTABLE} cannot import nbconvert and ipykernel (Debian python3-nbconvert "
                          "python3-ipykernel), which the notebook's test needs; or pass -DWHIP_BUILD_PYTHON=OFF")
    endif()
    add_test(NAME python_notebook
             COMMAND ${WHIP_PYTHON_EXECUTABLE} -m nbconvert --to notebook --execute --ExecutePreprocessor.timeout=1800
                     --output-dir ${CMAKE_CURRENT_BINARY_DIR}/notebooks ${PROJECT_SOURCE_DIR}/examples/notebooks/whip_task.ipynb)
    set_tests_properties(python_notebook PROPERTIES LABELS python TIMEOUT 1800 ENVIRONMENT "${WHIP_PYTEST_ENV}")
    # `pip install --no-build-isolation .` in a fresh venv, then the installed package and console command (label
    # slow): build-pip/ beside build/, so that ccache serves the objects build/ compiled.
    add_test(NAME python_pip_install
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/python/pip_install.sh ${PROJECT_SOURCE_DIR} ${WHIP_PYTHON_EXECUTABLE})
    set_tests_properties(python_pip_install PROPERTIES LABELS "python;slow" TIMEOUT 3600)
  endif()
endif()

# The exit-code table and result provenance (with the cross-check's verdicts in MuJoCo builds).
if(TARGET whip)
  if(WHIP_HAVE_MUJOCO)
    add_test(NAME cli_exit_codes COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_exit_codes.sh $<TARGET_FILE:whip> mujoco)
    set_tests_properties(cli_exit_codes PROPERTIES LABELS mujoco)
    # Issue 34: --engine mujoco on the authors' N15 file, contacts on, at the thesis's medium optimum.
    add_test(NAME cli_mujoco_engine COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_mujoco_engine.sh $<TARGET_FILE:whip>
                                            ${CMAKE_CURRENT_SOURCE_DIR}/data)
    set_tests_properties(cli_mujoco_engine PROPERTIES LABELS mujoco)
  else()
    add_test(NAME cli_exit_codes COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_exit_codes.sh $<TARGET_FILE:whip>)
  endif()
  # Issue 34, item 4: the robust objective through the CLI (threads, resume, refusals).
  add_test(NAME cli_robust COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_robust.sh $<TARGET_FILE:whip>)
endif()

# The MuJoCo cross-check (label `mujoco`), when the bridge is built.
if(WHIP_HAVE_MUJOCO)
  file(GLOB WHIP_MUJOCO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mujoco/test_*.cpp)
  add_executable(whip_mujoco_tests main.cpp ${WHIP_MUJOCO_TEST_SOURCES})
  target_link_libraries(whip_mujoco_tests PRIVATE whip_mujoco Catch2::Catch2)
  whip_set_warnings(whip_mujoco_tests)
  target_compile_definitions(whip_mujoco_tests PRIVATE WHIP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  catch_discover_tests(whip_mujoco_tests PROPERTIES LABELS mujoco ${WHIP_CATCH_ENV})
  # Its exit code is the verdict (qacc and M <= 1e-9, tip at 1 s <= 1e-6 m): 0 met, 5 NOT met;
  # the script checks the exit code and the bounds in its JSON.
  add_test(NAME cli_crosscheck_task COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_crosscheck_task.sh $<TARGET_FILE:whip>)
  set_tests_properties(cli_crosscheck_task PROPERTIES LABELS mujoco)
  # The planar-wrist arm (docs/wrist.md): the thesis's fitted movement with the wrist held straight, and a
  # movement that swings the wrist (short whip), the whole task (T = 3 s) under both engines.
  add_test(NAME cli_crosscheck_wrist
           COMMAND whip crosscheck --task planar --arm planar-wrist --whip fitted --states 100 --repeats 1 --timing-steps 200 --json)
  add_test(NAME cli_crosscheck_wrist_moving
           COMMAND whip crosscheck --task planar --arm planar-wrist --whip short --params=-1.4,1.3,-0.8,1.4,0.1,0.9,0.6
                   --states 100 --repeats 1 --timing-steps 200 --json)
  set_tests_properties(cli_crosscheck_wrist cli_crosscheck_wrist_moving PROPERTIES LABELS mujoco)
  # The ball shoulder (issue 37): qacc and M within 1e-9 at 100 random states, the tip within 1e-9 m after a
  # 1 s controlled run of table 8.2's T1 movement.
  add_test(NAME cli_crosscheck_ball
           COMMAND whip crosscheck --task spatial --shoulder ball --target-index 1 --duration 1 --tip-tolerance 1e-9
                   --states 100 --repeats 1 --timing-steps 200 --json)
  set_tests_properties(cli_crosscheck_ball PROPERTIES LABELS mujoco)
else()
  # Without the bridge `whip crosscheck` says so on one line and exits 2.
  add_test(NAME cli_crosscheck_not_built
           COMMAND sh -c "\"$0\" crosscheck --task planar 2>&1 | grep -q 'MuJoCo support is not built' && { \"$0\" crosscheck --task planar 2>/dev/null; test $? -eq 2; }"
                   $<TARGET_FILE:whip>)
endif()

# The fuzz targets' seed corpora, replayed in every build (tests/fuzz). The
# libFuzzer build itself is scripts/fuzz.sh (clang, -DWHIP_BUILD_FUZZER=ON).
set(_corpus_model_json corpus)
set(_corpus_model_mjcf corpus_mjcf)
set(_corpus_sweep_spec corpus_sweep)
set(_corpus_evaluations_csv corpus_evaluations)
set(_corpus_trajectory_csv corpus_trajectory)
foreach(_target ${WHIP_FUZZ_TARGETS})
  add_executable(whip_fuzz_replay_${_target} fuzz/fuzz_replay.cpp fuzz/fuzz_${_target}.cpp)
  target_link_libraries(whip_fuzz_replay_${_target} PRIVATE whip::studies)
  whip_set_warnings(whip_fuzz_replay_${_target})
  add_test(NAME fuzz_corpus_replay_${_target}
           COMMAND whip_fuzz_replay_${_target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/${_corpus_${_target}})
endforeach()

# The layers are build rules (issue 32): a file of dynamics/ that includes an optimize/ header does not compile
# against the dynamics target's include folder (layer_violation, WILL_FAIL); the same file without that include
# compiles (layer_allowed), so the failure is the include. Neither links a project target: building them never
# rebuilds the libraries under test.
foreach(_probe violation allowed)
  add_library(whip_layer_${_probe} OBJECT EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/layout/upward_include.cpp)
  set_target_properties(whip_layer_${_probe} PROPERTIES INCLUDE_DIRECTORIES ${PROJECT_BINARY_DIR}/layers/dynamics)
  target_link_libraries(whip_layer_${_probe} PRIVATE Eigen3::Eigen)
  add_test(NAME layer_${_probe} COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target whip_layer_${_probe})
endforeach()
target_compile_definitions(whip_layer_allowed PRIVATE WHIP_LAYER_ALLOWED=1)
set_tests_properties(layer_violation PROPERTIES WILL_FAIL TRUE)
